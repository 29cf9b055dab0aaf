#!/bin/sh
# Samples gradients with GIMP itself and writes gimp_samples.txt, the
# reference tools/ggr2c/ggr_test.c checks gradient_sample against.
#
#   sh tools/ggr2c/testdata/make_references.sh    (from the repository root)
#
# Needs GIMP 2.10 (Debian: apt-get install gimp); the tests do not, they
# read the stored file. Rerun it whenever a .ggr under assets/gradients or
# tools/ggr2c/testdata changes.
#
# How: every .ggr of Debian's gimp-data, of assets/gradients and of this
# folder is sampled by gimp-gradient-get-custom-samples (the PDB call that
# runs gimp_gradient_get_color_at with GIMP's default perceptual RGB
# blending) in one batch session of gimp-console with an empty profile,
# so the foreground is black and the background white. Positions: both
# ends, every segment joint, 0.3, 0.6 and 0.9 of the way through every
# segment and (k + 0.382) / 8; for our own files also each handle and
# joint +-0.001 and (k + 0.382) / 64; for the synthetic files of this
# folder, whose joints and handles are binary fractions, the handles
# themselves. Off-grid offsets keep samples away from 6-decimal joints.
set -eu

gimp_data=/usr/share/gimp/2.0/gradients
here=tools/ggr2c/testdata
out=$here/gimp_samples.txt
gimp=$(command -v gimp-console-2.10 || command -v gimp-console || true)
[ -n "$gimp" ] || { echo "make_references.sh: GIMP 2.10 (gimp-console) is not installed" >&2; exit 1; }
[ -d "$gimp_data" ] || { echo "make_references.sh: $gimp_data missing (gimp-data)" >&2; exit 1; }
[ -f tools/ggr2c/ggr.c ] || { echo "make_references.sh: run from the repository root" >&2; exit 1; }

work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT INT TERM
profile=$work/home/.config/GIMP/2.10
mkdir -p "$profile/gradients"

# kind: gimp (GIMP loads it itself), ours, synthetic (copied into the
# profile so GIMP finds them; the obsolete gimp-data flags are not loaded).
{
    for f in "$gimp_data"/*.ggr; do echo "gimp $f"; done
    for f in "$gimp_data"/gimp-obsolete-files/*.ggr; do echo "copy $f"; done
    for f in assets/gradients/*.ggr; do echo "ours $f"; done
    for f in "$here"/*.ggr; do echo "synthetic $f"; done
} > "$work/list"

: > "$work/calls.scm"
while read -r kind path; do
    case $kind in gimp) ;; *) cp "$path" "$profile/gradients/" ;; esac
    # GIMP names a gradient by its Name: line, or by its file name without one.
    name=$(sed -n '2s/^Name: *//p' "$path")
    [ -n "$name" ] || name=$(basename "$path")
    positions=$(awk -v kind="$kind" '
        function add(x) { if (x >= 0 && x <= 1) printf " %.9f", x }
        NR == 1 || NR == 2 && /^Name:/ { next }
        !counted { counted = 1; next }
        NF >= 13 {
            l = $1; m = $2; r = $3
            add(l); add(r)
            add(l + 0.3 * (r - l)); add(l + 0.6 * (r - l)); add(l + 0.9 * (r - l))
            if (kind == "ours" || kind == "synthetic") {
                add(m - 0.001); add(m + 0.001); add(l + 0.001); add(r - 0.001)
            }
            if (kind == "synthetic") add(m)
        }
        END {
            for (k = 0; k < 8; k++) add((k + 0.382) / 8)
            if (kind == "ours" || kind == "synthetic")
                for (k = 0; k < 64; k++) add((k + 0.382) / 64)
            print ""
        }' "$path" | tr ' ' '\n' | sed '/^$/d' | sort -u | tr '\n' ' ')
    quoted=""
    for x in $positions; do quoted="$quoted \"$x\""; done
    printf '(mm-sample "%s" "%s" (list%s) (vector %s))\n' "$name" "$path" "$quoted" "$positions" \
        >> "$work/calls.scm"
done < "$work/list"

cat > "$work/batch.scm" <<EOF
(define port (open-output-file "$work/raw.txt"))
(define (mm-sample name path labels positions)
  (let* ((count (vector-length positions))
         (samples (cadr (gimp-gradient-get-custom-samples name count positions FALSE))))
    (display (string-append "gradient " path) port)
    (newline port)
    (let loop ((i 0) (labels labels))
      (if (< i count)
          (begin
            (display (car labels) port)
            (let channel ((c 0))
              (if (< c 4)
                  (begin
                    (display " " port)
                    (display (number->string (vector-ref samples (+ (* 4 i) c))) port)
                    (channel (+ c 1)))))
            (newline port)
            (loop (+ i 1) (cdr labels)))))))
EOF
cat "$work/calls.scm" >> "$work/batch.scm"
echo '(close-output-port port)' >> "$work/batch.scm"

version=$("$gimp" --version)
HOME=$work/home "$gimp" -i -f -b "(load \"$work/batch.scm\")" -b '(gimp-quit 0)' \
    > "$work/gimp.log" 2>&1 || { cat "$work/gimp.log" >&2; exit 1; }
grep -q '^gradient ' "$work/raw.txt" 2>/dev/null || { cat "$work/gimp.log" >&2; exit 1; }

{
    echo "# $version, gimp-gradient-get-custom-samples (reverse FALSE), fresh profile."
    echo "# Made by tools/ggr2c/testdata/make_references.sh; see README.md there."
    echo "# Blocks: 'gradient FILE', then lines 'x red green blue alpha'."
    awk '/^gradient / { print; next } { printf "%s %.7g %.7g %.7g %.7g\n", $1, $2, $3, $4, $5 }' \
        "$work/raw.txt"
} > "$out"
echo "make_references.sh: wrote $out ($(grep -c '^gradient ' "$out") gradients," \
     "$(grep -vc -e '^gradient ' -e '^#' "$out") samples)"
