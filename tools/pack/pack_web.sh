#!/bin/sh
# pack_web.sh JS WASM PAGE DIR DATA — the web release as served: DIR/index.html
# (PAGE with its data file's name filled in) and DIR/DATA, one gzip stream
# (zopfli: a few per cent smaller than gzip -9) of the JavaScript's length
# as 4 little-endian bytes, the JavaScript, and the WebAssembly. The page
# unpacks it itself (DecompressionStream), so any static server will do.
set -eu
js=$1
wasm=$2
page=$3
dir=$4
data=$5
mkdir -p "$dir"
raw="$dir/$data.raw"
length=$(wc -c <"$js")
printf "$(printf '\\%03o\\%03o\\%03o\\%03o' $((length & 255)) $((length >> 8 & 255)) \
    $((length >> 16 & 255)) $((length >> 24 & 255)))" >"$raw"
cat "$js" "$wasm" >>"$raw"
zopfli --gzip --i15 -c "$raw" >"$dir/$data.part"
mv "$dir/$data.part" "$dir/$data"
rm -f "$raw"
sed "s/DATA_FILE/$data/" "$page" >"$dir/index.html.part"
mv "$dir/index.html.part" "$dir/index.html"
