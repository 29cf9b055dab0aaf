#!/bin/sh
# size_report_windows.sh PACKED RAW LIMIT — the Windows release's size and
# its gate: exits 1 (and `make windows` fails) when PACKED is over LIMIT.
set -eu
packed_bytes=$(wc -c <"$1")
raw_bytes=$(wc -c <"$2")
limit=$3
echo "== windows release size report"
printf '  %-34s %8d bytes\n' "packed (build/missing-mesh.exe)" "$packed_bytes"
printf '  %-34s %8d bytes\n' "raw exe (stripped)" "$raw_bytes"
printf '  %-34s %8d bytes  (%d%% of the limit used)\n' "limit" "$limit" "$((packed_bytes * 100 / limit))"
if [ "$packed_bytes" -gt "$limit" ]; then
    echo "size_report_windows.sh: $1 is $packed_bytes bytes, over the limit of $limit" >&2
    exit 1
fi
