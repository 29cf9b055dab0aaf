#!/bin/sh
# pack.sh CM_PACK UNPACKER ELF OUT — makes the self-unpacking release:
# stub.sh (comments stripped), then UNPACKER (cm_unpack, a program of its
# own), then ELF compressed by CM_PACK (cm_pack, the context-mixing model of
# tools/pack/cm/). The stub copies the unpacker and the stream behind it to
# a file, runs it on itself, and the unpacker writes the program.
# pack.sh --compress CM_PACK FILE — writes FILE's stream alone to stdout, the
# same way (size_report.sh measures with it).
#
# Measured on the release ELF (issue 12): the model's stream is 5,157 bytes
# smaller than xz's best raw LZMA with the x86 filter (45,756 -> 40,599);
# the unpacker (2,658 bytes) costs half of that back, and the stub no
# longer needs xz.
set -eu
if [ "$1" = --compress ]; then
    exec "$2" "$3"
fi
cm_pack=$1
unpacker=$2
elf=$3
out=$4
here=$(dirname "$0")
tmp="$out.tmp"
grep -q '@SKIP@' "$here/stub.sh" || { echo "pack.sh: stub.sh has no @SKIP@" >&2; exit 1; }
# Keep the #! line, drop comment lines and leading blanks.
sed -e '1!{/^[[:space:]]*#/d;}' -e 's/^[[:space:]]*//' "$here/stub.sh" >"$tmp.stub"
# @SKIP@ is the unpacker's first byte, counted from 1 as `tail -c +N` does;
# the number's own digits are part of the stub, so try lengths until one fits.
bytes=$(($(wc -c <"$tmp.stub") - 6))
skip=$((bytes + 1))
while [ $((bytes + ${#skip} + 1)) -ne "$skip" ]; do
    skip=$((bytes + ${#skip} + 1))
done
sed -e "s/@SKIP@/$skip/" "$tmp.stub" >"$tmp"
rm -f "$tmp.stub"
cat "$unpacker" >>"$tmp"
"$cm_pack" "$elf" >>"$tmp"
chmod 755 "$tmp"
mv "$tmp" "$out"
