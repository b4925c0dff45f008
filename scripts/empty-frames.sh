#!/bin/sh
# Objects, kept objects and singles that the library chain (chain_fingerprint:
# the elements' defaults) finds on simulator frames without kernels, and, on
# thin and normal feeds, the singles that hold no truth kernel (junk) and the
# broken share they add: the figures of docs/segmentation.md, "Empty frames".
#   scripts/empty-frames.sh [BUILD=build] [OUT=/tmp/rice-empty-frames]
# Writes the frames under OUT (about 60 MB) and prints one line per set.
set -eu
BUILD=${1:-build}
OUT=${2:-/tmp/rice-empty-frames}
SIM=$BUILD/tools/rice-sim
FP=$BUILD/tests/bench/chain_fingerprint
mkdir -p "$OUT"
make_set() {  # NAME then rice-sim options
  name=$1; shift
  [ -f "$OUT/$name/truth.jsonl" ] || "$SIM" -o "$OUT/$name" "$@" >/dev/null
}
make_set empty-320 --frames 1000 --width 320 --height 240 --coverage 0 --seed 1
make_set empty-320-flat --frames 1000 --width 320 --height 240 --coverage 0 --illumination-gradient 0 --seed 2
make_set empty-320-falloff-0.9 --frames 1000 --width 320 --height 240 --coverage 0 --illumination-gradient 0.9 --seed 3
make_set empty-1360 --frames 100 --coverage 0 --seed 4
make_set empty-1360-falloff-0.9 --frames 100 --coverage 0 --illumination-gradient 0.9 --seed 5
make_set normal-320 --frames 300 --width 320 --height 240 --seed 21
make_set thin-320 --frames 300 --width 320 --height 240 --coverage 0.01 --seed 27
make_set normal-1360 --frames 30 --seed 22
if [ -n "${KOKLU:-}" ]; then
  make_set real-thin-320 --frames 300 --width 320 --height 240 --coverage 0.01 --kernels "$KOKLU" --seed 26
  make_set real-1360 --frames 30 --kernels "$KOKLU" --seed 24
  make_set real-thin-1360 --frames 30 --coverage 0.005 --kernels "$KOKLU" --seed 25
fi
# One line per set and bit depth: frames, objects (all flags), kept objects,
# singles; with truth kernels, singles holding a truth centroid within 8 px
# (matched) or none (junk), and the broken share (rough length < 4.95 mm, the
# default threshold at 6.6 mm heads) with and without the junk.
for dir in "$OUT"/*/; do
  name=$(basename "$dir")
  for depth in 8 16; do
    flag=""; [ $depth = 16 ] && flag=--sixteen-bit
    "$FP" "$dir" 12 $flag | awk -v name="$name" -v depth=$depth '
      FILENAME != "-" { { match($0, /"frame":[0-9]+/); f = substr($0, RSTART + 8, RLENGTH - 8) + 0;
                    match($0, /"x":[-0-9.]+/); x = substr($0, RSTART + 4, RLENGTH - 4); match($0, /"y":[-0-9.]+/);
                    y = substr($0, RSTART + 4, RLENGTH - 4); n[f]++; tx[f, n[f]] = x; ty[f, n[f]] = y; kernels++ } next }
      /^frame/ { frames++; f = substr($2, 7, 5) + 0 }
      /^object/ { objects++; kept += $3 == 0 }
      /^object/ && / single 1/ { for (i = 1; i <= NF; i++) if ($i == "rough") L = $(i + 1); m = 0
        for (j = 1; j <= n[f]; j++) { dx = tx[f, j] - $7; dy = ty[f, j] - $8; if (dx * dx + dy * dy < 64) m = 1 }
        singles++; if (m) { real++; rb += L < 4.95 } else { junk++; jb += L < 4.95 } }
      END { printf "%-24s %2d-bit frames %4d objects %6d (%.2f a frame) kept %4d singles %4d", name, depth, frames, objects,
              objects / frames, kept, singles
            if (kernels) printf " | matched %d, junk %d (%d broken); broken %% %.2f, without the junk %.2f", real, junk, jb,
              singles ? 100 * (rb + jb) / singles : 0, real ? 100 * rb / real : 0
            printf "\n" }' "$dir/truth.jsonl" -
  done
done
