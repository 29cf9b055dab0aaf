#!/bin/sh
# run.sh TEST... — runs every test program, prints each result, and ends
# with the one line CI reads: "N passed, N failed" (", N skipped").
# Each program reports in TAP (cmocka's CMOCKA_MESSAGE_OUTPUT=TAP); a program
# that dies before reporting counts as one failure.
passed=0
failed=0
skipped=0
log=$(mktemp)
for test in "$@"; do
    CMOCKA_MESSAGE_OUTPUT=TAP "$test" >"$log" 2>&1
    status=$?
    p=$(grep -c '^ok ' "$log" | head -n 1)
    s=$(grep -c '^ok .*# SKIP' "$log" | head -n 1)
    f=$(grep -c '^not ok ' "$log" | head -n 1)
    p=$((p - s))
    if [ "$status" != 0 ] && [ "$f" = 0 ]; then
        f=1
        echo "not ok - $test exited with status $status"
    fi
    sed -n -e '/^not ok /p' -e '/^# ok/d' -e '/^# /p' "$log" | sed "s|^|  $test: |"
    printf '%-50s %3d passed %3d failed %3d skipped\n' "$test" "$p" "$f" "$s"
    passed=$((passed + p))
    failed=$((failed + f))
    skipped=$((skipped + s))
done
rm -f "$log"
if [ "$skipped" -gt 0 ]; then
    echo "$passed passed, $failed failed, $skipped skipped"
else
    echo "$passed passed, $failed failed"
fi
[ "$failed" = 0 ]
