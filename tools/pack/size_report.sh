#!/bin/sh
# size_report.sh PACKED ELF FULL LIMIT OBJECT... — where the release's bytes go, raw and
# after packing, and the size gate: exits 1 (and the build fails) when PACKED
# is over LIMIT bytes.
#
# ELF is the stripped release, FULL the same link before strip (its symbols
# and line tables say which source line each instruction comes from), the
# OBJECTs the release was linked from (which public tables each defines).
# Every byte of ELF is given to one module (a source file under src/, without
# its extension; inlined code counts where it was written) and one kind
# (code, shaders, text, data):
#   instructions   by the file of their source line;
#   public tables  by the object that defines them;
#   other tables, strings, float constants  by the first instruction that
#                  refers to them, up to the next thing referred to;
#   the rest       (headers, dynamic imports, alignment) to "(format)",
#                  the C runtime's start-up code to "(crt)".
# Packed cost: the bytes are regrouped by module in the order they first
# appear and compressed exactly as pack.sh does (the "(stub)" row is the
# shell stub and the unpacker), a module at a time; a
# module's cost is how much its bytes add to what comes before it. The costs
# add up to the compressed regrouped ELF, within a few percent of the real
# payload.
# The packer's two programs are the build's: ELF's folder holds cm_unpack,
# the folder beside it (tools/) cm_pack.
set -eu
here=$(dirname "$0")
. "$here/size_report_start.sh"
elf=$binary
cm_pack="$(dirname "$elf")/../tools/cm_pack"
unpacker="$(dirname "$elf")/cm_unpack"

packed_bytes=$(wc -c <"$packed")
elf_bytes=$(wc -c <"$elf")
# The stub and the unpacker are whatever precedes the payload, which
# pack.sh makes the same way every time.
stub_bytes=$((packed_bytes - $(sh "$here/pack.sh" --compress "$cm_pack" "$elf" | wc -c)))
unpacker_bytes=$(wc -c <"$unpacker")

# Sections that hold the program's own bytes: name, address, offset, size.
# ELF has no section table left (drop_sections.sh); FULL has the same loaded
# layout.
readelf -SW "$full" | sed -n 's/^ *\[ *[0-9]*\] *//p' |
    awk '$2 == "PROGBITS" && $7 ~ /A/ && $1 ~ /^\.(text|init|fini|rodata|data)/ { print $1, $3, $4, $5 }' \
        >"$work/sections"
nm -S --defined-only -n "$full" | awk 'NF == 4 && $3 ~ /^[rRdD]$/' >"$work/data"
size_tables gcc-nm objdump "$elf" "rodata|data" "$@"

echo "== release size report"
printf '  %-34s %8d bytes\n' "packed (build/missing-mesh)" "$packed_bytes"
printf '  %-34s %8d bytes\n' "  shell stub" "$((stub_bytes - unpacker_bytes))"
printf '  %-34s %8d bytes\n' "  unpacker" "$unpacker_bytes"
printf '  %-34s %8d bytes\n' "  compressed program" "$((packed_bytes - stub_bytes))"
printf '  %-34s %8d bytes\n' "raw ELF (stripped)" "$elf_bytes"
printf '  %-34s %8d bytes  (%d%% of the limit used)\n' "limit" "$limit" "$((packed_bytes * 100 / limit))"
sh "$here/size_modules.sh" "$work" "$elf" "(stub)" "$stub_bytes" "$cm_pack"

if [ "$packed_bytes" -gt "$limit" ]; then
    echo "size gate: $packed is $packed_bytes bytes, over the $limit-byte limit" >&2
    rm -f "$packed"
    exit 1
fi
echo "size gate: ok, $((limit - packed_bytes)) bytes to spare"
