#!/bin/sh
# Prints the K-NN estimator tables of docs/classification.md (thesis Exp. 5.1,
# Tables 5.1 and 5.2) from the data in tests/data, through `rice-eval knn`.
# Usage: tools/knn-tables.sh [BUILDDIR]   (default build)
set -eu
root="$(cd "$(dirname "$0")/.." && pwd)"
build="${1:-build}"
case "$build" in /*) ;; *) build="$root/$build" ;; esac
eval_bin="$build/tools/rice-eval"
cd "$root"

echo "### Iris (Table 5.1)"
echo
"$eval_bin" knn --markdown --k 3 --folds 10 \
  --feature tests/data/iris/SL.csv --feature tests/data/iris/SW.csv \
  --feature tests/data/iris/PL.csv --feature tests/data/iris/PW.csv \
  --reference tests/data/knn/thesis_table_5_1.csv
echo
echo "### Wheat seeds (Table 5.2)"
echo
"$eval_bin" knn --markdown --k 3 --folds 10 \
  --feature tests/data/seeds/AR.csv --feature tests/data/seeds/PE.csv --feature tests/data/seeds/CO.csv \
  --feature tests/data/seeds/LK.csv --feature tests/data/seeds/WK.csv --feature tests/data/seeds/AS.csv \
  --feature tests/data/seeds/LKG.csv \
  --reference tests/data/knn/thesis_table_5_2.csv
