#!/bin/sh
# pack.sh ELF OUT — makes the self-unpacking release: stub.sh (comments
# stripped) followed by ELF compressed as raw .lzma, which lzcat reads.
set -eu
elf=$1
out=$2
here=$(dirname "$0")
tmp="$out.tmp"
# Keep the #! line, drop comment lines and leading blanks.
sed -e '1!{/^[[:space:]]*#/d;}' -e 's/^[[:space:]]*//' "$here/stub.sh" >"$tmp.stub"
skip=$(($(wc -l <"$tmp.stub") + 1))
sed "s/@SKIP@/$skip/" "$tmp.stub" >"$tmp"
rm -f "$tmp.stub"
# lc/lp/pb tuned for x86 code; preset 9e is the slowest and smallest.
xz --format=lzma --lzma1=preset=9e,lc=1,lp=0,pb=0 -c "$elf" >>"$tmp"
chmod 755 "$tmp"
mv "$tmp" "$out"
