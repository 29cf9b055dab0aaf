#!/bin/sh
# size_report_windows.sh PACKED RAW FULL LIMIT OBJECT... — where the Windows
# release's bytes go, raw and after packing, and its size gate: exits 1 (and
# the build fails) when PACKED is over LIMIT bytes.
#
# RAW is the stripped exe UPX packed, FULL the same link before strip (its
# symbols and line tables), the OBJECTs the release was linked from. Each
# byte of RAW goes to one module and kind as in the Linux report
# (size_modules.sh); a PE's own parts are "(imports)" (.idata) and
# "(format)" (headers, unwind tables, alignment to 512-byte file sectors).
# Packed cost: UPX's LZMA is priced with pack_windows.sh --price (within a
# few percent: the same algorithm, other settings); the "(upx)" row is what UPX adds
# around its compressed stream (its loader, headers and imports), the packed
# size less the stream's length as UPX's own header records it.
set -eu
here=$(dirname "$0")
. "$here/size_report_start.sh"
raw=$binary
objdump=x86_64-w64-mingw32-objdump

packed_bytes=$(wc -c <"$packed")
raw_bytes=$(wc -c <"$raw")
# UPX's pack header: "UPX!", version, format, method, level, two checksums,
# the unpacked and the packed length (little-endian 32-bit words).
header=$(grep -boa 'UPX!' "$packed" | head -n 1 | cut -d: -f1)
[ -n "$header" ] || { echo "size_report_windows.sh: $packed has no UPX header" >&2; exit 2; }
stream_bytes=$(od -An -tu4 -j $((header + 20)) -N 4 "$packed" | tr -d ' ')
upx_bytes=$((packed_bytes - stream_bytes))

# Sections with bytes in the file (not .bss): name, address, offset, size.
"$objdump" -h "$raw" | awk '$2 ~ /^\./ && $6 != "00000000" { print $2, $4, $6, $3 }' >"$work/sections"
# Data symbols with sizes: COFF records none, so each runs to the next
# symbol's address (or its section's end).
nm -n --defined-only "$full" | awk -v sections="$work/sections" '
function hex(s,    n, i) {
    n = 0; s = tolower(s)
    for (i = 1; i <= length(s); i++) n = n * 16 + index("0123456789abcdef", substr(s, i, 1)) - 1
    return n
}
BEGIN { while ((getline line < sections) > 0) { split(line, f, " "); ends[++n] = hex(f[2]) + hex(f[4]) } }
NF == 3 {
    a = hex($1)
    if (have && a > last) printf("%s %x %s %s\n", last_text, a - last, last_type, last_name)
    have = $2 ~ /^[rRdD]$/; last = a; last_text = $1; last_type = $2; last_name = $3
}
END {
    for (s = 1; s <= n; s++) if (have && last < ends[s] && (end == "" || ends[s] < end)) end = ends[s]
    if (have && end != "") printf("%s %x %s %s\n", last_text, end - last, last_type, last_name)
}' >"$work/data"
size_tables x86_64-w64-mingw32-gcc-nm "$objdump" "$raw" "rdata|data" "$@"

echo "== windows release size report"
printf '  %-34s %8d bytes\n' "packed (build/missing-mesh.exe)" "$packed_bytes"
printf '  %-34s %8d bytes\n' "  UPX loader, headers, imports" "$upx_bytes"
printf '  %-34s %8d bytes\n' "  UPX's LZMA stream" "$stream_bytes"
printf '  %-34s %8d bytes\n' "raw exe (stripped)" "$raw_bytes"
printf '  %-34s %8d bytes  (%d%% of the limit used)\n' "limit" "$limit" "$((packed_bytes * 100 / limit))"
sh "$here/size_modules.sh" "$work" "$raw" "(upx)" "$upx_bytes" "sh $here/pack_windows.sh --price"

if [ "$packed_bytes" -gt "$limit" ]; then
    echo "size gate: $packed is $packed_bytes bytes, over the $limit-byte limit" >&2
    rm -f "$packed"
    exit 1
fi
echo "size gate: ok, $((limit - packed_bytes)) bytes to spare"
