#!/bin/sh
# size_modules.sh WORK BINARY STUB_NAME STUB_BYTES COMPRESS — the part of the size
# report that the Linux and Windows releases share (size_report.sh,
# size_report_windows.sh): gives every byte of BINARY to one module and one
# kind, prices each module packed, and prints the tables by kind and by
# module. The caller reads its binary's own format and leaves in WORK:
#   sections  name, address, file offset, size (hex) of the sections that
#             hold the program's bytes (.text*, .rodata* or .rdata, .data*;
#             .idata, a PE's import table, is counted as "imports")
#   data      "address size type name" of each data symbol (nm -S)
#   public    "module symbol" for the tables each object defines
#   code      the disassembly with line numbers (objdump -d -l)
#   words     "address index word" for each aligned 8-byte word of the
#             tables, as pointers into them may be (the releases are linked
#             at a fixed address)
# STUB_NAME and STUB_BYTES are the row for the bytes the packer adds (the
# shell stub, UPX's loader). Kinds: code, shaders, text, rodata (other
# read-only tables and strings), data (writable), imports, format.
# Packed cost: the bytes are regrouped by module in the order they first
# appear and compressed by the release's packer (COMPRESS FILE writes FILE
# compressed to standard output), a module at a time; a module's cost is
# how much its bytes add to what comes before it.
set -eu
work=$1
elf=$2
stub_name=$3
stub_bytes=$4
compress=$5
here=$(dirname "$0")
elf_bytes=$(wc -c <"$elf")
# One line per run of bytes: file offset, length, module, kind. Addresses
# are kept and printed as whole numbers: mawk writes a number above 2^31 (a
# 64-bit PE's 0x140000000 and up) as "%.6g" otherwise, and table keys
# would collide.
awk -v CONVFMT=%.0f -v OFMT=%.0f -v elf_bytes="$elf_bytes" -v sections="$work/sections" -v data="$work/data" -v public="$work/public" \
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
        if (!s || sec_name[s] !~ /^\.(rodata|rdata|data)/) continue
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
        if (s && sec_name[s] ~ /^\.(rodata|rdata|data)/) { n_words++; word_at[n_words] = hex(f[1]) + 8 * f[2]; word_to[n_words] = r }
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
        if (sec_off[s] > covered) print covered, sec_off[s] - covered, "(format)", "format"
        covered = sec_off[s] + sec_size[s]
        if (sec_name[s] == ".idata") { print sec_off[s], sec_size[s], "(imports)", "imports"; continue }
        code = sec_name[s] ~ /^\.(text|init|fini)/
        start = sec_addr[s]; end = start + sec_size[s]
        module = code ? "(crt)" : "(unreferenced)"
        from = start
        for (i = 1; i <= n; i++) {
            a = sorted[i]
            if (a < start || a >= end) continue
            if (a > from) emit(s, from, a, module, code)
            from = a; module = owner[a]
        }
        emit(s, from, end, module, code)
    }
    if (elf_bytes > covered) print covered, elf_bytes - covered, "(format)", "format"
}
function emit(s, from, to, module, code,    kind) {
    kind = code ? "code" : module == "gfx/shaders" ? "shaders" : module ~ /narration|_text/ ? "text" : \
        sec_name[s] ~ /^\.r/ ? "rodata" : "data"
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
    prefix=$($compress "$work/regrouped" | wc -c)
    echo "$module $kind $raw $prefix"
done <"$work/groups" >"$work/costs"

awk -v stub="$stub_bytes" -v stub_name="$stub_name" '
{ packed = $4 - before; before = $4; raw_kind[$2] += $3; packed_kind[$2] += packed
  rows[++n] = sprintf("    %-30s %-8s %8d %8d", $1, $2, $3, packed); key[n] = packed }
END {
    print "  by kind:                            raw   packed"
    split("code shaders text rodata data imports format", kinds, " ")
    for (k = 1; k <= 7; k++)
        if (kinds[k] in raw_kind) printf("    %-30s %8d %8d\n", kinds[k], raw_kind[kinds[k]], packed_kind[kinds[k]])
    print "  by module (most packed bytes first): kind          raw   packed"
    for (i = 1; i <= n; i++) print key[i], rows[i] | "sort -k1,1nr | cut -d\" \" -f2-"
    close("sort -k1,1nr | cut -d\" \" -f2-")
    printf("    %-30s %-8s %8s %8d\n", stub_name, "stub", "", stub)
    printf("  %-41s %8d bytes\n", "sum of the packed costs", before + stub)
}' "$work/costs"
