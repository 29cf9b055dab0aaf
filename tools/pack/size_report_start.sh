# size_report_start.sh — sourced by the release size reports
# (size_report.sh, size_report_windows.sh), whose first arguments are the
# same: PACKED BINARY FULL LIMIT, taken here (the OBJECTs stay in "$@").
# Sets packed, binary, full, limit and work (a scratch folder, removed at
# exit). The report is held back and written out whole at exit: `make -j
# release` runs the Linux and the Windows report at once, and their lines
# must not mix.
packed=$1
binary=$2
full=$3
limit=$4
shift 4
work=$(mktemp -d)
exec 3>&1 >"$work/report"
trap 'cat "$work/report" >&3; rm -rf "$work"' 0

# size_tables NM OBJDUMP IMAGE DATA OBJECT... — the tables size_modules.sh
# reads that both formats make alike: public data by the object that defines
# it ($work/public; shader sources, story tables), the code with its source
# lines ($work/code), and every aligned 8-byte word of the data sections
# named in DATA (e.g. "rodata|data"), as pointers into them may be
# ($work/words; the release is linked at a fixed address, so a table of
# strings holds their addresses as they are). Needs $work/sections.
size_tables() {
    nm_tool=$1
    objdump_tool=$2
    image=$3
    data_sections=$4
    shift 4
    for object in "$@"; do
        module=${object#*/src/}
        "$nm_tool" --defined-only "$object" 2>/dev/null |
            awk -v m="${module%.o}" 'NF == 3 && $2 ~ /^[rRdD]$/ { print m, $3 }'
    done >"$work/public"
    "$objdump_tool" -d -l --no-show-raw-insn "$full" >"$work/code"
    awk -v names="$data_sections" '$1 ~ ("^[.](" names ")") { print $2, $3, $4 }' "$work/sections" |
        while read -r address offset size; do
            od -An -v -tx8 -w8 -j $((0x$offset)) -N $((0x$size / 8 * 8)) "$image" | awk -v a="$address" '{ print a, NR - 1, $1 }'
        done >"$work/words"
}
