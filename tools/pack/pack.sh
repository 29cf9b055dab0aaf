#!/bin/sh
# pack.sh ELF OUT — makes the self-unpacking release: stub.sh (comments
# stripped) followed by ELF compressed as a raw LZMA stream, which lzcat or
# xz reads given the same filter options (the stub's @XZ_FORMAT@).
# pack.sh --compress FILE — writes FILE's stream alone to stdout, the same
# way (size_report.sh measures with it).
set -eu
# Measured on the release ELF (size report, issue 12): the x86 branch filter
# turns relative call targets into absolute ones that repeat (-940 bytes); a
# raw stream carries no header, and its options cost fewer bytes in the stub
# than the .xz container's; lc=4 (literal context from the whole previous
# byte) with lp=pb=0 suits code mixed with tables. Preset 9e is the slowest.
lzma=lc=4,pb=0
# The decoder needs no preset (any dictionary larger than the ELF will do)
# and lp is 0 by default; the stub carries these options, so short spellings.
format="-Fraw --x86 --lzma1=$lzma"
# A 1 MiB dictionary, larger than the ELF, compresses as well as preset 9e's 64 MiB
# and needs a hundredth of the memory.
# The match finder and the length at which it stops looking for a longer
# match, measured over bt2/bt3/bt4 and nice 48..273 on the release ELF: the
# two-byte hash with 128 finds a few better matches (-70 against bt3 with
# preset 9e's 273; the best pair moves by tens of bytes as the code changes).
compress() { xz -Fraw --x86 --lzma1=preset=9e,$lzma,dict=1MiB,mf=bt2,nice=128 -c "$1"; }
if [ "$1" = --compress ]; then
    compress "$2"
    exit
fi
elf=$1
out=$2
here=$(dirname "$0")
tmp="$out.tmp"
grep -q '@XZ_FORMAT@' "$here/stub.sh" || { echo "pack.sh: stub.sh has no @XZ_FORMAT@" >&2; exit 1; }
# Keep the #! line, drop comment lines and leading blanks.
sed -e '1!{/^[[:space:]]*#/d;}' -e 's/^[[:space:]]*//' "$here/stub.sh" >"$tmp.stub"
skip=$(($(wc -l <"$tmp.stub") + 1))
sed -e "s/@SKIP@/$skip/" -e "s/@XZ_FORMAT@/$format/" "$tmp.stub" >"$tmp"
rm -f "$tmp.stub"
compress "$elf" >>"$tmp"
chmod 755 "$tmp"
mv "$tmp" "$out"
