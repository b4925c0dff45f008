#!/bin/sh
# Splits the Iris and seeds data sets into one CSV per feature (label,value),
# the input `rice-eval knn --feature` reads (thesis Exp. 5.1: one K-NN system
# per feature). Run from anywhere: ./tests/data/make_feature_csvs.sh
set -eu
cd "$(dirname "$0")"

# iris.data: sepal length, sepal width, petal length, petal width, class.
i=1
for name in SL SW PL PW; do
  awk -F, -v col=$i 'NF == 5 { print $5 "," $col }' iris/iris.data > iris/$name.csv
  i=$((i + 1))
done

# seeds_dataset.txt (tab separated): area, perimeter, compactness, kernel
# length, kernel width, asymmetry coefficient, groove length, class (1 Kama,
# 2 Rosa, 3 Canadian).
i=1
for name in AR PE CO LK WK AS LKG; do
  awk -v col=$i 'NF == 8 { split("Kama Rosa Canadian", c, " "); print c[$8] "," $col }' seeds/seeds_dataset.txt \
    > seeds/$name.csv
  i=$((i + 1))
done
