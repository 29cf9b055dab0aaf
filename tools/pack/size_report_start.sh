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
