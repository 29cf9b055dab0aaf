#!/bin/sh
# pack_windows.sh RAW.exe PACKED.exe — packs the Windows release with UPX
# (LZMA, the smallest setting it has); the packed exe unpacks itself in
# memory, so it needs nothing beside it.
# pack_windows.sh --price FILE — writes FILE as a raw LZMA stream with the
# x86 branch filter to stdout, the way the size report prices each module
# of UPX's stream (the same algorithm; UPX's own settings differ, and its
# stream comes out within a few percent).
set -eu
if [ "$1" = --price ]; then
    exec xz -Fraw --x86 --lzma1=preset=9e,lc=4,pb=0,dict=1MiB,mf=bt2,nice=128 -c "$2"
fi
rm -f "$2"
upx -q -q --ultra-brute --lzma -o "$2" "$1" >/dev/null
