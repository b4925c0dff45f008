#!/usr/bin/env bash
# The batch-statistics tools as a user runs them: rice-mass-fit on weighed
# kernels, rice-visibility from the simulator, ricebatch with the Bayes
# correction and a mass model file, rice-plot on the report, rice-eval's
# subcommands on small runs. Arguments: the build root, the source root.
set -euo pipefail
build=$1
source=${2:-$(dirname "$0")/../..}
tools="$build/tools"
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
fail() { echo "FAIL: $*" >&2; exit 1; }

for t in rice-mass-fit rice-visibility rice-plot rice-eval; do
  "$tools/$t" --help | grep -q "Usage" || fail "$t --help"
done

# Kernels on the lines M = 1.9 A - 2.4 (broken) and M = 2.2 A - 6.5 (head), exactly.
{
  echo "area_mm2,mass_mg,class"
  for a in 2 3 4 5; do awk -v a="$a" 'BEGIN { printf "%g,%.6f,broken\n", a, 1.9 * a - 2.4 }'; done
  for a in 9 10 11 12; do awk -v a="$a" 'BEGIN { printf "%g,%.6f,head\n", a, 2.2 * a - 6.5 }'; done
} > "$tmp/weighed.csv"
"$tools/rice-mass-fit" --kind by-class --output "$tmp/mass.yaml" "$tmp/weighed.csv" > "$tmp/fit.txt"
grep -Eq '^broken +4 +1\.9000 +-2\.4000 +1\.0000' "$tmp/fit.txt" || fail "broken fit: $(cat "$tmp/fit.txt")"
grep -Eq '^head +4 +2\.2000 +-6\.5000 +1\.0000' "$tmp/fit.txt" || fail "head fit: $(cat "$tmp/fit.txt")"
grep -q "by-class" "$tmp/mass.yaml" || fail "model file kind"
printf "area_mm2,mass_mg\n12,oops\n" > "$tmp/bad.csv"
if "$tools/rice-mass-fit" "$tmp/bad.csv" 2> "$tmp/err"; then fail "bad CSV accepted"; fi
grep -q "bad.csv:2: expected area_mm2" "$tmp/err" || fail "bad CSV message: $(cat "$tmp/err")"

"$tools/rice-visibility" --frames 40 --coverage 0.10 --quiet --output "$tmp/visibility.yaml" > "$tmp/vis.txt"
grep -q "p(v|l) = " "$tmp/vis.txt" || fail "rice-visibility output: $(cat "$tmp/vis.txt")"
grep -q "chain labels" "$tmp/vis.txt" || fail "rice-visibility does not fit on the chain's singles by default"
grep -q "bin_share_covariance" "$tmp/visibility.yaml" || fail "model file lacks the fit's uncertainty"

# The same from the real-kernel scene of the test photos (the Koklu set, tests/data/koklu/README.md), at 16 px/mm.
"$tools/rice-visibility" --kernels "$source/tests/data/koklu" --blend Basmati:1 --pixels-per-mm 16 --frames 12 \
  --min-bin 5 --quiet --output "$tmp/visibility-real.yaml" > "$tmp/vis-real.txt"
grep -q "real-kernel scene of .*Basmati:1, chain labels: seed 1, 12 frames, 16 px/mm" "$tmp/vis-real.txt" ||
  fail "rice-visibility --kernels output: $(cat "$tmp/vis-real.txt")"
grep -q "real-kernel scene" "$tmp/visibility-real.yaml" || fail "the model file does not name its source"
if "$tools/rice-visibility" --kernels "$source/tests/data/koklu" --thumbnails "$tmp" 2> "$tmp/err"; then
  fail "rice-visibility took --kernels and --thumbnails"
fi
grep -q "not both" "$tmp/err" || fail "--kernels with --thumbnails: $(cat "$tmp/err")"
if "$tools/rice-visibility" --blend Basmati:1 2> "$tmp/err"; then fail "rice-visibility took --blend alone"; fi
grep -q -- "--blend needs --kernels" "$tmp/err" || fail "--blend alone: $(cat "$tmp/err")"
if "$tools/rice-visibility" --kernels "$tmp/none" 2> "$tmp/err"; then fail "rice-visibility took a missing folder"; fi
grep -q "$tmp/none" "$tmp/err" || fail "a missing --kernels folder is not named: $(cat "$tmp/err")"

gst-launch-1.0 -q ricesimsrc num-buffers=30 seed=4 coverage=0.10 ! ricesegment ! ricesingles ! ricelength \
  ! riceclassify ! ricebatch batch-grains=400 bias-correction=bayes visibility-model-file="$tmp/visibility.yaml" \
    mass-model-file="$tmp/mass.yaml" report-location="$tmp/report.jsonl" ! fakesink
grep -q '"bias_correction":"bayes"' "$tmp/report.jsonl" || fail "bayes not in the report"
grep -q '"mass_model":"by-class"' "$tmp/report.jsonl" || fail "mass model file not used"
# The corrected interval carries the model's uncertainty (a 40-frame fit: far from 0).
grep -Eq '"broken_pct_count_corrected_ci95_model":[0-9.]*[1-9]' "$tmp/report.jsonl" ||
  fail "no model term in the corrected interval"

"$tools/rice-plot" --batches "$tmp/b.png" --histogram "$tmp/h.png" "$tmp/report.jsonl" > /dev/null
[ -s "$tmp/b.png" ] && [ -s "$tmp/h.png" ] || fail "plots not written"
if "$tools/rice-plot" "$tmp/weighed.csv" 2> "$tmp/err"; then fail "rice-plot took a CSV"; fi
# rice-eval batches, the evaluation behind docs/statistics.md, on a tiny flow:
# each batch printed, the spread of the corrected figure against its stated
# error, and the model-spread check of the model term.
"$tools/rice-eval" batches --coverage 0.05 --broken 0.2 --seeds 3 --batch-grains 300 --batches 2 \
  --train-frames 20 --per-batch > "$tmp/batches.txt"
[ "$(grep -c '^  batch seed 3 #' "$tmp/batches.txt")" = 2 ] || fail "per-batch lines: $(cat "$tmp/batches.txt")"
grep -q "sd of the corrected figure over the batches" "$tmp/batches.txt" || fail "no spread line"
"$tools/rice-eval" batches --coverage 0.05 --broken 0.2 --seeds 3 --model-spread 2 --diagnose 10 \
  --train-frames 20 > "$tmp/spread.txt"
[ "$(grep -Ec '^ +100[01] +[0-9.]+ +[-+][0-9.]+ +[0-9.]+ +[0-9.]+$' "$tmp/spread.txt")" = 2 ] ||
  fail "model-spread rows: $(cat "$tmp/spread.txt")"
grep -Eq "ratio observed / stated [0-9.]+" "$tmp/spread.txt" || fail "model-spread summary: $(cat "$tmp/spread.txt")"
if "$tools/rice-eval" batches --seeds x 2> "$tmp/err"; then fail "rice-eval took --seeds x"; fi
# rice-eval segment (behind docs/segmentation.md; a run takes minutes): its
# options, and bad values refused with the option named.
"$tools/rice-eval" segment --help | grep -q -- "--sigma-sweep" || fail "segment --help lacks --sigma-sweep"
"$tools/rice-eval" segment --help | grep -q -- "--field-images" || fail "segment --help lacks --field-images"
"$tools/rice-eval" segment --help | grep -q -- "--field-image PATH" || fail "segment --help lacks --field-image"
if "$tools/rice-eval" segment --edge-locator sharp 2> "$tmp/err"; then fail "rice-eval segment took --edge-locator sharp"; fi
if "$tools/rice-eval" segment --smooth-sigma 0 2> "$tmp/err"; then fail "rice-eval segment took --smooth-sigma 0"; fi
grep -q -- "--smooth-sigma" "$tmp/err" || fail "the error does not name --smooth-sigma: $(cat "$tmp/err")"
if "$tools/rice-eval" segment --field-images -1 2> "$tmp/err"; then fail "rice-eval segment took --field-images -1"; fi

# rice-eval real (behind docs/real-kernels.md; the full run takes minutes): the
# default chain on the real-kernel scene from the six test photos per variety.
"$tools/rice-eval" real --help | grep -q -- "--kernels DIR" || fail "real --help lacks --kernels"
if "$tools/rice-eval" real 2> "$tmp/err"; then fail "rice-eval real ran without --kernels"; fi
"$tools/rice-eval" real --kernels "$source/tests/data/koklu" --frames 5 > "$tmp/real.md"
for section in "### Singles per variety" "### Length on real outlines" "### Broken % on the real scene"; do
  grep -qF "$section" "$tmp/real.md" || fail "rice-eval real lacks '$section': $(cat "$tmp/real.md")"
done
for v in Arborio Basmati Ipsala Jasmine Karacadag; do
  [ "$(grep -c "^| $v |" "$tmp/real.md")" -ge 4 ] || fail "rice-eval real: too few rows for $v"
done

# Singles per variety on the six test photos each (30 frames, the default
# chain and scene): with the learned limits, the issue's aims for every
# variety, recall at least 0.98 and precision at least 0.995 (met on the full
# 500-photo set too, docs/real-kernels.md), and at least the fixed limits'
# recall.
"$tools/rice-eval" real --kernels "$source/tests/data/koklu" --frames 30 > "$tmp/real30.md"
sed -n '/^### Singles per variety/,/^Where truth/p' "$tmp/real30.md" | awk -F'|' '
  $3 ~ /learned|fixed/ {
    v = $2; gsub(/ /, "", v); l = $3; gsub(/ /, "", l); recall[v, l] = $10 + 0; precision[v, l] = $12 + 0; seen[v] = 1
  }
  END {
    bad = 0; n = 0
    for (v in seen) {
      n++
      if (recall[v, "learned"] < 0.98) { print v ": recall " recall[v, "learned"] " < 0.98"; bad = 1 }
      if (recall[v, "learned"] < recall[v, "fixed"]) { print v ": learned recall below that of the fixed limits"; bad = 1 }
      if (precision[v, "learned"] < 0.995) { print v ": precision " precision[v, "learned"] " < 0.995"; bad = 1 }
    }
    if (n != 5) { print "expected 5 varieties, read " n; bad = 1 }
    exit bad
  }' || fail "rice-eval real singles per variety: $(cat "$tmp/real30.md")"
# rice-eval photo-edges (docs/real-kernels.md, "Length on real outlines"): the
# default length on the test photos themselves at 12 px/mm, one row per
# variety, every error a number; a scale finer than the photos' is refused
# naming the option.
"$tools/rice-eval" photo-edges --help | grep -q -- "--pixels-per-mm" || fail "photo-edges --help lacks --pixels-per-mm"
if "$tools/rice-eval" photo-edges 2> "$tmp/err"; then fail "rice-eval photo-edges ran without --kernels"; fi
if "$tools/rice-eval" photo-edges --kernels "$source/tests/data/koklu" --pixels-per-mm 30 2> "$tmp/err"; then
  fail "rice-eval photo-edges took a scale finer than the photos'"
fi
grep -q -- "--pixels-per-mm" "$tmp/err" || fail "photo-edges' error does not name --pixels-per-mm: $(cat "$tmp/err")"
"$tools/rice-eval" photo-edges --kernels "$source/tests/data/koklu" --pixels-per-mm 12 > "$tmp/edges.md"
awk -F'|' '$3 ~ /^ 12 $/ { n++; if ($4 + 0 != 6 || $6 !~ /^ [-+]0\.[0-9]+ \/ 0\.[0-9]+ $/) { print "bad row: " $0; bad = 1 } }
  END { if (n != 5) { print "expected 5 rows, read " n; bad = 1 } exit bad }' "$tmp/edges.md" ||
  fail "rice-eval photo-edges: $(cat "$tmp/edges.md")"
echo "stats tools OK"
