#!/bin/sh
# pack_windows.sh RAW.exe PACKED.exe — packs the Windows release with UPX
# (LZMA, the smallest setting it has); the packed exe unpacks itself in
# memory, so it needs nothing beside it.
set -eu
rm -f "$2"
upx -q -q --ultra-brute --lzma -o "$2" "$1" >/dev/null
