#!/bin/sh
# size_report.sh PACKED ELF MAP LIMIT — where the release's bytes go, and the
# size gate: exits 1 (and the build fails) when PACKED is over LIMIT bytes.
#
# Raw bytes come from the linker map: every input section that survived
# --gc-sections, attributed to the module (object file) it came from and to a
# kind: code, shaders (gfx/shaders.o), text (story narration), data.
set -eu
packed=$1
elf=$2
map=$3
limit=$4

packed_bytes=$(wc -c <"$packed")
elf_bytes=$(wc -c <"$elf")
stub_lines=$(sed -n '/^exit 1$/=' "$packed" | head -n 1)
stub_bytes=$(head -n "$stub_lines" "$packed" | wc -c)

echo "== release size report"
printf '  %-34s %8d bytes\n' "packed (build/missing-mesh)" "$packed_bytes"
printf '  %-34s %8d bytes\n' "  shell stub" "$stub_bytes"
printf '  %-34s %8d bytes\n' "  LZMA payload" "$((packed_bytes - stub_bytes))"
printf '  %-34s %8d bytes\n' "raw ELF (stripped)" "$elf_bytes"
printf '  %-34s %8d bytes  (%d%% of the limit used)\n' "limit" "$limit" "$((packed_bytes * 100 / limit))"

awk '
/^Linker script and memory map/ { on = 1; next }
!on { next }
/^ \.[A-Za-z_]/ {
    name = $1
    if (NF >= 4) { size = $3; object = $4 }
    else if ((getline line) > 0) { split(line, f, " "); size = f[2]; object = f[3] }
    else next
    if (object == "" || size !~ /^0x/) next
    bytes = strtonum_hex(size)
    if (bytes == 0 || name ~ /^\.(bss|tbss|comment|note)/) next
    if (name ~ /^\.(text|init|fini)/) section_kind = "code"
    else if (name ~ /^\.(rodata|data)/) section_kind = "data"
    else next
    module = object
    sub(/.*\(/, "", module); sub(/\)$/, "", module)
    sub(/.*\//, "", module)
    if (object ~ /crt|libc_nonshared|gcc/) module = "(C runtime start-up)"
    kind = section_kind
    if (module == "shaders.o") kind = "shaders"
    else if (module ~ /narration|_text/ && section_kind == "data") kind = "text"
    total[kind] += bytes
    per_module[module " " kind] += bytes
}
function strtonum_hex(s,    n, i, c) {
    n = 0; s = tolower(substr(s, 3))
    for (i = 1; i <= length(s); i++) { c = index("0123456789abcdef", substr(s, i, 1)) - 1; n = n * 16 + c }
    return n
}
END {
    print "  by kind (raw bytes before compression):"
    split("code shaders text data", kinds, " ")
    for (k = 1; k <= 4; k++) { printf("    %-10s %8d\n", kinds[k], total[kinds[k]]); sum += total[kinds[k]] }
    printf("    %-10s %8d  (ELF headers, dynamic imports, alignment)\n", "format", elf_bytes - sum)
    print "  by module:"
    for (key in per_module) printf("    %-32s %8d\n", key, per_module[key]) | "sort -k3 -n -r"
}' elf_bytes="$elf_bytes" "$map"

if [ "$packed_bytes" -gt "$limit" ]; then
    echo "size gate: $packed is $packed_bytes bytes, over the $limit-byte limit" >&2
    rm -f "$packed"
    exit 1
fi
echo "size gate: ok, $((limit - packed_bytes)) bytes to spare"
