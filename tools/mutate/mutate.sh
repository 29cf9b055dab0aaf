#!/bin/sh
# mutate.sh [MUTATIONS_FILE] — `make mutate`: does the test suite catch
# deliberate bugs?
#
# Copies the working tree (and its build folder, so builds stay
# incremental) to a scratch folder under /tmp, checks that the named tests
# pass there, then puts in each mutation of tools/mutate/mutations.txt alone:
# the exact search string, found once in the named file, becomes the
# replacement; the tests the mutation names are rebuilt and run; the file is
# put back. A mutation is "killed" when a test fails (or the build does),
# "SURVIVED" when all pass, and "does not apply" when its search string is
# not in the file exactly once (the code moved on: update the string).
# The score is killed / (killed + survived).
#
# MUTATE_ONLY=NAME runs one mutation. MUTATE_FULL=1 runs the whole suite
# (make test) on every survivor, to tell a gap in the named tests from a
# gap in the suite.
set -u
cd "$(dirname "$0")/../.."
root=$(pwd)
list=${1:-tools/mutate/mutations.txt}
case $list in /*) ;; *) list=$root/$list ;; esac
started=$(date +%s)
scratch=$(mktemp -d /tmp/missing-mesh-mutate.XXXXXX)
trap 'rm -rf "$scratch"' EXIT INT TERM

git ls-files -z --cached --others --exclude-standard | xargs -0 cp -p --parents -t "$scratch"
[ -d build ] && cp -a build "$scratch/"
cd "$scratch" || exit 1

# One line per mutation: name <TAB> file <TAB> tests, and the search and
# replacement strings in files of their own (they may hold any character).
mkdir -p .mutate
awk -v dir=.mutate '
    function flush() {
        if (name != "") {
            n++
            printf "%s", find > (dir "/" n ".find"); close(dir "/" n ".find")
            printf "%s", replace > (dir "/" n ".replace"); close(dir "/" n ".replace")
            printf "%d\t%s\t%s\t%s\n", n, name, file, tests
        }
        name = file = find = replace = tests = ""
    }
    /^#/ { next }
    /^[ \t]*$/ { flush(); next }
    {
        key = $0; sub(/:.*/, "", key)
        value = $0; sub(/^[a-z]*: ?/, "", value)
        if (key == "name") name = value
        else if (key == "file") file = value
        else if (key == "find") find = value
        else if (key == "replace") replace = value
        else if (key == "tests") tests = value
        else if (key != "why") { print "mutations: unknown key \"" key "\"" > "/dev/stderr"; exit 2 }
    }
    END { flush() }
' "$list" >.mutate/index || exit 2

# Puts the replacement for the one occurrence of the search string in FILE;
# exit status 2 when the string is not there, 3 when it is there twice.
apply() {
    FIND_FILE=$1 REPLACE_FILE=$2 awk '
        BEGIN {
            while ((getline line < ENVIRON["FIND_FILE"]) > 0) find = find (find_lines++ ? "\n" : "") line
            while ((getline line < ENVIRON["REPLACE_FILE"]) > 0) replace = replace (replace_lines++ ? "\n" : "") line
        }
        { text = text $0 "\n" }
        END {
            at = index(text, find)
            if (!at || find == "") exit 2
            if (index(substr(text, at + length(find)), find)) exit 3
            printf "%s", substr(text, 1, at - 1) replace substr(text, at + length(find))
        }' "$3" >"$3.mutated" || { status=$?; rm -f "$3.mutated"; return $status; }
    mv "$3.mutated" "$3"
}

binaries() {
    for t in $1; do printf ' build/tests/%s' "$t"; done
    case " $1 " in *release_test*) printf ' build/missing-mesh' ;; esac
}

# Runs the named tests; prints the first thing a failing one said.
run_tests() {
    for t in $1; do
        out=$(CMOCKA_MESSAGE_OUTPUT=TAP "build/tests/$t" 2>&1)
        status=$?
        if [ $status != 0 ] || printf '%s\n' "$out" | grep -q '^not ok'; then
            said=$(printf '%s\n' "$out" | grep -m 1 -e '^ERROR: ' -e '^not ok' -e 'error:')
            echo "$t: ${said:-exit status $status}"
            return 1
        fi
    done
    return 0
}

if [ -n "${MUTATE_ONLY:-}" ]; then
    awk -F '\t' -v only="$MUTATE_ONLY" '$2 == only' .mutate/index >.mutate/only
    mv .mutate/only .mutate/index
fi
all_tests=$(cut -f 4 .mutate/index | tr ' ' '\n' | sort -u | tr '\n' ' ')
echo "mutate: building and running the named tests unmutated in $scratch"
if ! make -s -j2 build/missing-mesh-dev $(binaries "$all_tests") >.mutate/build.log 2>&1; then
    cat .mutate/build.log
    echo "mutate: the unmutated tree does not build"
    exit 1
fi
if ! baseline=$(run_tests "$all_tests"); then
    echo "mutate: the unmutated tree fails its tests: $baseline"
    exit 1
fi

killed=0 survived=0 stale=0
while IFS="$(printf '\t')" read -r n name file tests; do
    if [ ! -f "$file" ]; then
        echo "does not apply  $name: $file is gone"
        stale=$((stale + 1))
        continue
    fi
    cp -p "$file" .mutate/original
    apply ".mutate/$n.find" ".mutate/$n.replace" "$file"
    case $? in
    0) ;;
    2) echo "does not apply  $name: its search string is not in $file"; stale=$((stale + 1)); continue ;;
    *) echo "does not apply  $name: its search string is in $file more than once"; stale=$((stale + 1)); continue ;;
    esac
    if ! make -s -j2 build/missing-mesh-dev $(binaries "$tests") >.mutate/build.log 2>&1; then
        echo "killed          $name: it does not build"
        killed=$((killed + 1))
    elif said=$(run_tests "$tests"); then
        note=""
        if [ "${MUTATE_FULL:-0}" = 1 ]; then
            if make -s test >.mutate/full.log 2>&1; then
                note=" (the whole suite passes too)"
            else
                note=" (the whole suite catches it: $(grep -m 1 'not ok' .mutate/full.log))"
            fi
        fi
        echo "SURVIVED        $name: $tests all pass$note"
        survived=$((survived + 1))
    else
        echo "killed          $name: $said"
        killed=$((killed + 1))
    fi
    cp -p .mutate/original "$file"
    touch "$file"   # newer than what the mutation built, so the next build redoes it
done <.mutate/index

tried=$((killed + survived))
seconds=$(($(date +%s) - started))
if [ $tried -gt 0 ]; then
    percent=$((killed * 100 / tried))
else
    percent=0
fi
[ "${MUTATE_FULL:-0}" = 1 ] || [ $survived = 0 ] ||
    echo "mutate: survivors ran only their named tests; MUTATE_FULL=1 tries the whole suite on them"
echo "mutate: $killed of $tried mutations killed ($percent %), $survived survived, $stale do not apply; ${seconds} s"
[ $survived = 0 ]
