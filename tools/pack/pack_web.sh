#!/bin/sh
# pack_web.sh JS WASM PAGE DIR DATA — the web release as served: DIR/index.html
# (PAGE with its data file's name filled in) and DIR/DATA, one gzip stream
# (zopfli: a few per cent smaller than gzip -9) of the JavaScript's length
# as 4 little-endian bytes, the JavaScript, and the WebAssembly. The page
# unpacks it itself (DecompressionStream), so any static server will do.
# The JavaScript is Emscripten's runtime with its whitespace minified;
# terser's compression and local names take it from 10,528 bytes gzipped to
# 7,214 (issue 12; Emscripten's own --closure needs a Closure Compiler
# Debian does not package). Top-level names, which the page calls, stay.
set -eu
js=$1
wasm=$2
page=$3
dir=$4
data=$5
mkdir -p "$dir"
raw="$dir/$data.raw"
small="$dir/$data.js"
# Debian's terser finds its modules only through NODE_PATH, as emcc does.
NODE_PATH=/usr/share/nodejs terser --compress passes=2 --mangle -o "$small" "$js"
js=$small
length=$(wc -c <"$js")
printf "$(printf '\\%03o\\%03o\\%03o\\%03o' $((length & 255)) $((length >> 8 & 255)) \
    $((length >> 16 & 255)) $((length >> 24 & 255)))" >"$raw"
cat "$js" "$wasm" >>"$raw"
zopfli --gzip --i15 -c "$raw" >"$dir/$data.part"
mv "$dir/$data.part" "$dir/$data"
rm -f "$raw" "$small"
# The page's own script (the lines between <script> and </script>) goes
# through terser too: its comments and blanks are bytes served (-1,100).
sed -n '/^<script>$/,/^<\/script>$/p' "$page" | sed '1d;$d' >"$dir/page.js"
NODE_PATH=/usr/share/nodejs terser --compress --mangle -o "$dir/page.min.js" "$dir/page.js"
{
    sed '/^<script>$/,$d' "$page"
    echo '<script>'
    cat "$dir/page.min.js"
    echo '</script>'
    sed '1,/^<\/script>$/d' "$page"
} | sed "s/DATA_FILE/$data/" >"$dir/index.html.part"
rm -f "$dir/page.js" "$dir/page.min.js"
mv "$dir/index.html.part" "$dir/index.html"
