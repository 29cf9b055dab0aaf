#!/bin/sh
# apt_backports.sh [--print] — makes this machine's Debian release's
# backports suite (where upx-ucl is) an apt source, on the mirror the
# machine already uses (read from sources.list.d/*.sources in deb822 form
# or a classic sources.list line): the project never names a mirror itself.
# Does nothing when a backports source is there already; --print only
# prints the line. APT_ROOT (default /etc/apt) is for testing.
set -eu
root=${APT_ROOT:-/etc/apt}
if [ "${1:-}" != --print ]; then
    grep -rqs -- "-backports" "$root/sources.list" "$root/sources.list.d/" && exit 0
    line=$(sh "$0" --print)
    echo "adding apt source: $line"
    echo "$line" > "$root/sources.list.d/missing-mesh-backports.list"
    exit 0
fi
# deb822: the first stanza whose Suites: has a plain release name.
for file in "$root"/sources.list.d/*.sources; do
    [ -f "$file" ] || continue
    line=$(awk '
        /^[ \t]*$/ { if (uri != "" && suite != "") exit; uri = ""; suite = ""; next }
        tolower($1) == "uris:" { uri = $2 }
        tolower($1) == "suites:" { for (i = 2; i <= NF; i++) if ($i !~ /-/) { suite = $i; break } }
        END { if (uri != "" && suite != "") print uri " " suite }' "$file")
    if [ -n "$line" ]; then
        set -- $line
        echo "deb $1 $2-backports main"
        exit 0
    fi
done
# Classic: deb [options] URI SUITE COMPONENTS...
for file in "$root"/sources.list "$root"/sources.list.d/*.list; do
    [ -f "$file" ] || continue
    line=$(awk '
        $1 == "deb" {
            i = 2
            if ($i ~ /^\[/) { while ($i !~ /\]$/) i++; i++ }
            if ($(i + 1) !~ /-/) { print $i " " $(i + 1); exit }
        }' "$file")
    if [ -n "$line" ]; then
        set -- $line
        echo "deb $1 $2-backports main"
        exit 0
    fi
done
echo "apt_backports.sh: no Debian source found under $root" >&2
exit 1
