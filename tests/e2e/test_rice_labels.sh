#!/usr/bin/env bash
# rice-labels as a user runs it: ricesingles writes a thumbnail folder, a person
# moves some files into a new label's folder, rice-labels reads the labelled
# set back (CSV and summary); bad arguments are refused with a reason.
set -euo pipefail
build="$1"
tools="$build/tools"
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
fail() { echo "FAIL: $*" >&2; exit 1; }

"$tools/rice-labels" --help | grep -q "Usage: rice-labels" || fail "rice-labels --help"
gst-launch-1.0 -q ricesimsrc num-buffers=3 seed=5 ! ricecalib pixels-per-mm=12 ! ricesegment \
  ! ricesingles thumbnails-location="$tmp/thumbs" ! fakesink > /dev/null
singles=$(find "$tmp/thumbs/single" -name '*.png' | wc -l)
[ "$singles" -ge 10 ] || fail "only $singles single thumbnails written"
# A person relabels two singles as broken, and leaves a stray file.
mkdir -p "$tmp/thumbs/broken"
mapfile -t pngs < <(find "$tmp/thumbs/single" -name '*.png' | sort)
mv "${pngs[0]}" "${pngs[1]}" "$tmp/thumbs/broken/"
touch "$tmp/thumbs/single/notes.txt"

"$tools/rice-labels" "$tmp/thumbs" > "$tmp/set.csv" 2> "$tmp/err"
head -1 "$tmp/set.csv" | grep -q "^label,frame,id,length_mm,width_mm,area_mm2,perimeter_mm,path$" \
  || fail "CSV header: $(head -1 "$tmp/set.csv")"
total=$(find "$tmp/thumbs" -name '*.png' | wc -l)
rows=$(($(wc -l < "$tmp/set.csv") - 1))
[ "$rows" -eq "$total" ] || fail "$rows CSV rows for $total thumbnails"
[ "$(grep -c '^broken,' "$tmp/set.csv")" -eq 2 ] || fail "the two relabelled kernels are not broken"
grep -q "notes.txt" "$tmp/err" || fail "the stray file was not reported: $(cat "$tmp/err")"
# The simulator's whole kernels are 6.6 mm long (10 % broken): at the scale
# given, the median single is near that.
median=$(awk -F, 'NR > 1 && $1 == "single" { print $4 }' "$tmp/set.csv" | sort -n \
  | awk '{ v[NR] = $1 } END { print v[int((NR + 1) / 2)] }')
awk -v m="$median" 'BEGIN { exit !(m > 5.5 && m < 7.5) }' || fail "median single length $median mm at 12 px/mm"
"$tools/rice-labels" --summary "$tmp/thumbs" | grep -q "broken" || fail "--summary has no broken line"

if "$tools/rice-labels" --pixels-per-mm 0 "$tmp/thumbs" 2> "$tmp/err" > /dev/null; then fail "scale 0 accepted"; fi
grep -q "pixels-per-mm" "$tmp/err" || fail "scale message: $(cat "$tmp/err")"
if "$tools/rice-labels" --bogus "$tmp/thumbs" 2> "$tmp/err" > /dev/null; then fail "--bogus accepted"; fi
grep -q "unknown option --bogus" "$tmp/err" || fail "unknown option message: $(cat "$tmp/err")"
if "$tools/rice-labels" 2> "$tmp/err" > /dev/null; then fail "no folder accepted"; fi
grep -q "DIR is required" "$tmp/err" || fail "missing folder message: $(cat "$tmp/err")"
echo "rice-labels OK"
