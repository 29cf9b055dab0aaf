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
# appear and compressed exactly as pack.sh does, a module at a time; a
# module's cost is how much its bytes add to what comes before it. The costs
# add up to the compressed regrouped ELF, within a few percent of the real
# payload.
set -eu
packed=$1
elf=$2
full=$3
limit=$4
shift 4
here=$(dirname "$0")
work=$(mktemp -d)
trap 'rm -rf "$work"' 0

packed_bytes=$(wc -c <"$packed")
elf_bytes=$(wc -c <"$elf")
# The stub is whatever precedes the payload, which pack.sh makes the same
# way every time.
stub_bytes=$((packed_bytes - $(sh "$here/pack.sh" --compress "$elf" | wc -c)))

# Sections that hold the program's own bytes: name, address, offset, size.
# ELF has no section table left (drop_sections.sh); FULL has the same loaded
# layout.
readelf -SW "$full" | sed -n 's/^ *\[ *[0-9]*\] *//p' |
    awk '$2 == "PROGBITS" && $7 ~ /A/ && $1 ~ /^\.(text|init|fini|rodata|data)/ { print $1, $3, $4, $5 }' \
        >"$work/sections"
nm -S --defined-only -n "$full" | awk 'NF == 4 && $3 ~ /^[rRdD]$/' >"$work/data"
# Public data (shader sources, story tables) by the object that defines it.
for object in "$@"; do
    module=${object#*/src/}
    gcc-nm --defined-only "$object" 2>/dev/null | awk -v m="${module%.o}" 'NF == 3 && $2 ~ /^[rRdD]$/ { print m, $3 }'
done >"$work/public"
objdump -d -l --no-show-raw-insn "$full" >"$work/code"
# Every aligned 8-byte word of the tables, as pointers into them may be: the
# x86-64 release is linked at a fixed address, so a table of strings holds
# their addresses as they are.
awk '$1 ~ /^\.(rodata|data)/ { print $2, $3, $4 }' "$work/sections" | while read -r address offset size; do
    od -An -v -tx8 -w8 -j $((0x$offset)) -N $((0x$size / 8 * 8)) "$elf" | awk -v a="$address" '{ print a, NR - 1, $1 }'
done >"$work/words"

# One line per run of bytes: file offset, length, module, kind.
awk -v elf_bytes="$elf_bytes" -v sections="$work/sections" -v data="$work/data" -v public="$work/public" \
    -v words="$work/words" '
function hex(s,    n, i) {
    n = 0; s = tolower(s); sub(/^0x/, "", s)
    for (i = 1; i <= length(s); i++) n = n * 16 + index("0123456789abcdef", substr(s, i, 1)) - 1
    return n
}
function module_of(path) {
    if (path !~ /\/src\//) return "(crt)"
    sub(/.*\/src\//, "", path); sub(/:[0-9]+.*$/, "", path); sub(/\.[ch]$/, "", path)
    return path
}
function section_at(a,    s) {
    for (s = 1; s <= n_sections; s++) if (a >= sec_addr[s] && a < sec_addr[s] + sec_size[s]) return s
    return 0
}
# The data symbol holding address a, by binary search over their starts.
function data_at(a,    lo, hi, mid) {
    lo = 1; hi = n_data
    while (lo <= hi) {
        mid = int((lo + hi) / 2)
        if (data_addr[mid] <= a) lo = mid + 1; else hi = mid - 1
    }
    return (hi >= 1 && a < data_addr[hi] + data_size[hi]) ? hi : 0
}
function anchor(a, module) {
    if (!(a in owner)) owner[a] = module
}
BEGIN {
    while ((getline line < sections) > 0) {
        split(line, f, " "); n_sections++
        sec_name[n_sections] = f[1]; sec_addr[n_sections] = hex(f[2])
        sec_off[n_sections] = hex(f[3]); sec_size[n_sections] = hex(f[4])
    }
    while ((getline line < public) > 0) { split(line, f, " "); defined_in[f[2]] = f[1] }
    while ((getline line < data) > 0) {
        split(line, f, " ")
        a = hex(f[1])
        if (!section_at(a)) continue
        n_data++; data_addr[n_data] = a; data_size[n_data] = hex(f[2])
        if (f[4] in defined_in) anchor(a, defined_in[f[4]])
    }
}
# The disassembly with line numbers: each instruction belongs to the file of
# its line (inlined code to the module it was written in), and what it
# refers to goes to the same module unless its owner is already known.
/^\/.*:[0-9]+/ { current = module_of($1); next }
/^[0-9a-f]+ <.*>:$/ { current = "(crt)"; next }
/^ *[0-9a-f]+:\t/ {
    a = hex(substr($1, 1, length($1) - 1))
    if (current != last) { anchor(a, current); last = current }
    line = $0
    while (match(line, /(\$0x|# |[ ,]0x)[0-9a-f]+/)) {
        ref = substr(line, RSTART, RLENGTH); line = substr(line, RSTART + RLENGTH)
        sub(/^(\$0x|# |[ ,]0x)/, "", ref); r = hex(ref)
        s = section_at(r)
        if (!s || sec_name[s] !~ /^\.(rodata|data)/) continue
        d = data_at(r)
        anchor(d ? data_addr[d] : r, current)
    }
}
function sort_anchors(    a, i, j, gap, v) {
    n = 0
    for (a in owner) sorted[++n] = a + 0
    # Shell sort: a few thousand anchors.
    for (gap = int(n / 2); gap > 0; gap = int(gap / 2))
        for (i = gap + 1; i <= n; i++) {
            v = sorted[i]
            for (j = i - gap; j >= 1 && sorted[j] > v; j -= gap) sorted[j + gap] = sorted[j]
            sorted[j + gap] = v
        }
}
# The module of the run address a lies in: the last anchor at or before it.
function owner_at(a,    lo, hi, mid) {
    lo = 1; hi = n
    while (lo <= hi) {
        mid = int((lo + hi) / 2)
        if (sorted[mid] <= a) lo = mid + 1; else hi = mid - 1
    }
    return hi >= 1 ? owner[sorted[hi]] : ""
}
END {
    # What a table points to goes to the module of the table; three rounds follow
    # a table of records that point to strings.
    while ((getline line < words) > 0) {
        split(line, f, " ")
        r = hex(f[3]); s = section_at(r)
        if (s && sec_name[s] ~ /^\.(rodata|data)/) { n_words++; word_at[n_words] = hex(f[1]) + 8 * f[2]; word_to[n_words] = r }
    }
    for (round = 1; round <= 3; round++) {
        sort_anchors()
        for (w = 1; w <= n_words; w++) {
            d = data_at(word_to[w]); m = owner_at(word_at[w])
            if (m != "") anchor(d ? data_addr[d] : word_to[w], m)
        }
    }
    # Named tables nothing refers to keep an anchor of their own.
    for (d = 1; d <= n_data; d++) anchor(data_addr[d], "(unreferenced)")
    sort_anchors()
    covered = 0
    for (s = 1; s <= n_sections; s++) {
        code = sec_name[s] ~ /^\.(text|init|fini)/
        start = sec_addr[s]; end = start + sec_size[s]
        if (sec_off[s] > covered) print covered, sec_off[s] - covered, "(format)", "format"
        module = code ? "(crt)" : "(unreferenced)"
        from = start
        for (i = 1; i <= n; i++) {
            a = sorted[i]
            if (a < start || a >= end) continue
            if (a > from) emit(s, from, a, module, code)
            from = a; module = owner[a]
        }
        emit(s, from, end, module, code)
        covered = sec_off[s] + sec_size[s]
    }
    if (elf_bytes > covered) print covered, elf_bytes - covered, "(format)", "format"
}
function emit(s, from, to, module, code,    kind) {
    kind = code ? "code" : module == "gfx/shaders" ? "shaders" : module ~ /narration|_text/ ? "text" : "data"
    print sec_off[s] + from - sec_addr[s], to - from, module, kind
}' "$work/code" >"$work/ranges"

# Regroup: each module-and-kind's runs, in order of first appearance.
awk '!seen[$3 " " $4]++ { print $3, $4 }' "$work/ranges" >"$work/groups"
: >"$work/regrouped"
n=0
while read -r module kind; do
    n=$((n + 1))
    awk -v m="$module" -v k="$kind" '$3 == m && $4 == k { print $1, $2 }' "$work/ranges" |
        while read -r offset length; do
            dd if="$elf" iflag=skip_bytes,count_bytes skip="$offset" count="$length" bs=65536 2>/dev/null
        done >>"$work/regrouped"
    raw=$(awk -v m="$module" -v k="$kind" '$3 == m && $4 == k { s += $2 } END { print s + 0 }' "$work/ranges")
    prefix=$(sh "$here/pack.sh" --compress "$work/regrouped" | wc -c)
    echo "$module $kind $raw $prefix"
done <"$work/groups" >"$work/costs"

echo "== release size report"
printf '  %-34s %8d bytes\n' "packed (build/missing-mesh)" "$packed_bytes"
printf '  %-34s %8d bytes\n' "  shell stub" "$stub_bytes"
printf '  %-34s %8d bytes\n' "  LZMA payload" "$((packed_bytes - stub_bytes))"
printf '  %-34s %8d bytes\n' "raw ELF (stripped)" "$elf_bytes"
printf '  %-34s %8d bytes  (%d%% of the limit used)\n' "limit" "$limit" "$((packed_bytes * 100 / limit))"
awk -v stub="$stub_bytes" '
{ packed = $4 - before; before = $4; raw_kind[$2] += $3; packed_kind[$2] += packed
  rows[++n] = sprintf("    %-30s %-8s %8d %8d", $1, $2, $3, packed); key[n] = packed }
END {
    print "  by kind:                            raw   packed"
    split("code shaders text data format", kinds, " ")
    for (k = 1; k <= 5; k++) printf("    %-30s %8d %8d\n", kinds[k], raw_kind[kinds[k]], packed_kind[kinds[k]])
    print "  by module (most packed bytes first): kind          raw   packed"
    for (i = 1; i <= n; i++) print key[i], rows[i] | "sort -k1,1nr | cut -d\" \" -f2-"
    close("sort -k1,1nr | cut -d\" \" -f2-")
    printf("    %-30s %-8s %8s %8d\n", "(stub)", "stub", "", stub)
    printf("  %-41s %8d bytes\n", "sum of the packed costs", before + stub)
}' "$work/costs"

if [ "$packed_bytes" -gt "$limit" ]; then
    echo "size gate: $packed is $packed_bytes bytes, over the $limit-byte limit" >&2
    rm -f "$packed"
    exit 1
fi
echo "size gate: ok, $((limit - packed_bytes)) bytes to spare"
