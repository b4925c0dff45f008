#!/usr/bin/env bash
# Shape where the length rule cannot decide (docs/real-kernels.md), on the six
# test photos per variety: rice-eval real-shape's leave-one-variety-out and
# blend tables, and a model rice-train --kernels writes from three varieties
# classifying a Basmati + Karacadag blend through the elements. Arguments: the
# build root, the source root.
set -euo pipefail
build=$1
source=${2:-$(dirname "$0")/../..}
tools="$build/tools"
koklu="$source/tests/data/koklu"
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
fail() { echo "FAIL: $*" >&2; exit 1; }

"$tools/rice-eval" real-shape --help | grep -q -- "--margin-below-mm" || fail "real-shape --help lacks --margin-below-mm"
if "$tools/rice-eval" real-shape 2> "$tmp/err"; then fail "rice-eval real-shape ran without --kernels"; fi
if "$tools/rice-eval" real-shape --kernels "$koklu" --margin-below-mm x 2> "$tmp/err"; then
  fail "rice-eval real-shape took --margin-below-mm x"
fi
grep -q -- "--margin-below-mm" "$tmp/err" || fail "the error does not name --margin-below-mm: $(cat "$tmp/err")"

# One row per held-out variety; on the blend, with a model that never saw Basmati or Karacadag, the length rule
# is far off (every whole Karacadag kernel is under Basmati's tau) and the default cascade (shape from 2 mm below
# tau) at least halves its error: the issue's aim.
"$tools/rice-eval" real-shape --kernels "$koklu" --train-frames 10 --frames 20 > "$tmp/shape.md"
for v in Arborio Basmati Ipsala Jasmine Karacadag; do
  [ "$(grep -c "^| $v |" "$tmp/shape.md")" = 1 ] || fail "real-shape: no leave-one-out row for $v: $(cat "$tmp/shape.md")"
done
awk -F'|' '
  $2 ~ /^ Arborio, Ipsala, Jasmine $/ && $3 ~ /^ length $/ { length_err = $6 + 0; n++ }
  $2 ~ /^ Arborio, Ipsala, Jasmine $/ && $3 ~ /shape from tau - 2.00/ { cascade_err = $6 + 0; n++ }
  END {
    if (n != 2) { print "blend rows not found"; exit 1 }
    if (length_err < 20) { print "length rule error " length_err " < 20 points: not the blend of the issue"; exit 1 }
    if (cascade_err < 0) cascade_err = -cascade_err
    if (cascade_err > length_err / 2) { print "cascade error " cascade_err " > half of " length_err; exit 1 }
  }' "$tmp/shape.md" || fail "real-shape blend: $(cat "$tmp/shape.md")"

# rice-train --kernels: a model from Arborio, Ipsala and Jasmine at the chain's 12 px/mm.
if "$tools/rice-train" --kernels "$koklu" --output "$tmp/m.yml" 2> "$tmp/err"; then fail "rice-train --kernels without a scale"; fi
grep -q -- "--pixels-per-mm" "$tmp/err" || fail "rice-train's error does not name --pixels-per-mm: $(cat "$tmp/err")"
"$tools/rice-train" --kernels "$koklu" --varieties Arborio,Ipsala,Jasmine --pixels-per-mm 12 --frames 10 \
  --output "$tmp/shape.yml.gz" 2> "$tmp/train.log"
for v in Arborio Ipsala Jasmine; do grep -q "^rice-train: $v: [0-9]* head, [0-9]* broken" "$tmp/train.log" || fail "train log: $v"; done
if grep -q "Basmati\|Karacadag" "$tmp/train.log"; then fail "rice-train used a variety not asked for"; fi

# Through the elements: ricesimsrc's blend cuts 10 % of the kernels (its broken-fraction default), so about 10 %
# of the singles are broken. After the first batch (while the head length settles the cascade decides by length,
# docs/real-kernels.md) the cascade's batches read within 5-16 %, the length rule's above 40 %.
for method in length cascade; do
  gst-launch-1.0 -q ricesimsrc kernels="$koklu" blend=Basmati:0.5,Karacadag:0.5 num-buffers=60 coverage=0.042 seed=3 \
    ! ricecalib pixels-per-mm=12 ! ricesegment ! ricesingles ! ricelength \
    ! riceclassify head-length-auto=true method=$method model-file="$tmp/shape.yml.gz" \
    ! ricebatch batch-grains=400 report-location="$tmp/$method.jsonl" ! fakesink
done
batches() { grep -o '"broken_pct_count":[0-9.]*' "$1" | cut -d: -f2 | tail -n +2; }
[ "$(batches "$tmp/cascade.jsonl" | wc -l)" -ge 2 ] || fail "too few batches: $(cat "$tmp/cascade.jsonl")"
batches "$tmp/length.jsonl" | awk '$1 < 40 { print "length rule batch " $1 " %"; bad = 1 } END { exit bad }' ||
  fail "the length rule was not fooled by the blend"
batches "$tmp/cascade.jsonl" | awk '$1 < 5 || $1 > 16 { print "cascade batch " $1 " %"; bad = 1 } END { exit bad }' ||
  fail "cascade batches: $(batches "$tmp/cascade.jsonl" | tr '\n' ' ')"
echo "real shape OK"
