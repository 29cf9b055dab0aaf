#!/bin/sh
# drop_sections.sh ELF — removes the section header table and everything
# after the last loaded byte from a 64-bit little-endian ELF executable, in
# place. The loader reads only the program headers; the section table and its
# names (1.3 KB, 300 bytes packed) serve debuggers and linkers. Debian has no
# packaged tool for this (sstrip was in elfkickers, which it no longer ships).
set -eu
elf=$1
field() { od -An -v -t u"$2" -j "$1" -N "$2" "$elf" | tr -d ' '; }
if [ "$(od -An -v -tx1 -N 4 "$elf" | tr -d ' ')" != 7f454c46 ]; then
    echo "drop_sections.sh: $elf is not an ELF file" >&2
    exit 1
fi
if [ "$(field 4 1)" != 2 ] || [ "$(field 5 1)" != 1 ]; then
    echo "drop_sections.sh: $elf is not a 64-bit little-endian ELF file" >&2
    exit 1
fi
phoff=$(field 32 8)
phentsize=$(field 54 2)
phnum=$(field 56 2)
# The end of the file's last loaded byte: the largest p_offset + p_filesz.
end=$((phoff + phentsize * phnum))
i=0
while [ "$i" -lt "$phnum" ]; do
    header=$((phoff + i * phentsize))
    offset=$(field $((header + 8)) 8)
    filesz=$(field $((header + 32)) 8)
    [ $((offset + filesz)) -gt "$end" ] && end=$((offset + filesz))
    i=$((i + 1))
done
# e_shoff, then e_shentsize, e_shnum and e_shstrndx.
dd if=/dev/zero of="$elf" bs=1 seek=40 count=8 conv=notrunc 2>/dev/null
dd if=/dev/zero of="$elf" bs=1 seek=58 count=6 conv=notrunc 2>/dev/null
truncate -s "$end" "$elf"
