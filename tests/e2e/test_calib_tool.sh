#!/usr/bin/env bash
# rice-calib as a user runs it: fit from one simulated target seen through the
# 8 mm lens preset, check on another at another rotation and position, write
# the file and the Appendix A plots; refuse a rice frame with what it found.
set -euo pipefail
tools="$1/tools"
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
fail() { echo "FAIL: $*" >&2; exit 1; }

"$tools/rice-calib" --help | grep -q "Usage" || fail "rice-calib --help"
"$tools/rice-sim" --target --lens 8mm --seed 1 --output "$tmp/fit" > /dev/null
"$tools/rice-sim" --target --lens 8mm --seed 2 --rotation-deg 33 --offset-x-mm 0.7 --offset-y-mm -1.1 \
  --output "$tmp/check" > /dev/null
"$tools/rice-calib" --method all "$tmp/fit/target.png" --check "$tmp/check/target.png" \
  --output "$tmp/chute.yaml" --plots "$tmp/plots" > "$tmp/table.txt"
[ -s "$tmp/chute.yaml" ] || fail "no calibration file"
grep -q "^method: prm" "$tmp/chute.yaml" || fail "the file is not a PRM calibration: $(head -8 "$tmp/chute.yaml")"
for f in prm_histogram prm_columns prm_rows uncalibrated_histogram; do
  [ -s "$tmp/plots/$f.png" ] || fail "plot $f.png missing"
done
# Issue #4 acceptance on the held-out image: PRM and SLSE eps_sigma <= 15 um, |eps_mu| <= 3 um
# at 90 and 45 degrees; uncalibrated above 150 um.
awk '$1 == "90" || $1 == "45" {
       if (($3 == "PRM" || $3 == "SLSE") && ($5 > 15 || $6 > 3)) { print "too large: " $0; bad = 1 }
       if ($3 == "UNCALIBRATED" && $5 <= 150) { print "lens too mild: " $0; bad = 1 }
       rows++ }
     END { if (rows < 10) { print "table has " rows " rows"; bad = 1 } exit bad }' "$tmp/table.txt" \
  || fail "figures of merit: $(cat "$tmp/table.txt")"

"$tools/rice-sim" --seed 3 --frames 1 --output "$tmp/rice" > /dev/null
if "$tools/rice-calib" "$tmp/rice/frame_00000.png" --output "$tmp/bad.yaml" 2> "$tmp/err" > /dev/null; then
  fail "a rice frame was taken for a target"
fi
grep -q "round dots" "$tmp/err" || fail "rice-calib message: $(cat "$tmp/err")"
[ ! -e "$tmp/bad.yaml" ] || fail "rice-calib wrote a file from a rice frame"
echo "rice-calib OK"
