#!/bin/sh
# pack.sh ELF OUT — makes the self-unpacking release: stub.sh (comments
# stripped) followed by ELF compressed as a raw LZMA stream, which lzcat or
# xz reads given the same filter options (the stub's @XZ_FORMAT@).
set -eu
elf=$1
out=$2
here=$(dirname "$0")
tmp="$out.tmp"
# Measured on the release ELF (size report, issue 12): the x86 branch filter
# turns relative call targets into absolute ones that repeat (-950 bytes); a
# raw stream carries no header, and its options cost fewer bytes in the stub
# than the .xz container's; lc=4 (literal context from the whole previous
# byte) with lp=pb=0 suits code mixed with tables. Preset 9e is the slowest.
lzma=lc=4,lp=0,pb=0
# The decoder needs no preset: any dictionary larger than the ELF will do.
format="--format=raw --x86 --lzma1=$lzma"
grep -q '@XZ_FORMAT@' "$here/stub.sh" || { echo "pack.sh: stub.sh has no @XZ_FORMAT@" >&2; exit 1; }
# Keep the #! line, drop comment lines and leading blanks.
sed -e '1!{/^[[:space:]]*#/d;}' -e 's/^[[:space:]]*//' "$here/stub.sh" >"$tmp.stub"
skip=$(($(wc -l <"$tmp.stub") + 1))
sed -e "s/@SKIP@/$skip/" -e "s/@XZ_FORMAT@/$format/" "$tmp.stub" >"$tmp"
rm -f "$tmp.stub"
xz --format=raw --x86 --lzma1=preset=9e,$lzma -c "$elf" >>"$tmp"
chmod 755 "$tmp"
mv "$tmp" "$out"
