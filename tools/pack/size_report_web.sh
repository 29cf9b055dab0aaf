#!/bin/sh
# size_report_web.sh DIR BUDGET — the web release's size gate: every file a
# browser fetches from DIR, their total, and exit 1 (the build fails) when
# the total is over the budget file's "web" number.
set -eu
dir=$1
limit=$(awk '$1 == "web" { print $2 }' "$2")
[ -n "$limit" ] || { echo "size_report_web.sh: no 'web' line in $2" >&2; exit 2; }
total=0
echo "== web release size report (bytes as served)"
for file in "$dir"/*; do
    bytes=$(wc -c <"$file")
    total=$((total + bytes))
    printf '  %-34s %8d bytes\n' "$file" "$bytes"
done
printf '  %-34s %8d bytes  (%d%% of the %d-byte budget)\n' "total" "$total" "$((total * 100 / limit))" "$limit"
if [ "$total" -gt "$limit" ]; then
    echo "web release is $((total - limit)) bytes over its budget of $limit" >&2
    exit 1
fi
