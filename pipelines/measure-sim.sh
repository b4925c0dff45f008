#!/usr/bin/env bash
# Measure the simulated chute (ricesimsrc) and print one JSON line per batch.
usage() {
  cat <<USAGE
usage: $0 [-n FRAMES] [-b BROKEN_FRACTION] [-s SEED] [-c COVERAGE] [-g BATCH_GRAINS] [-o REPORT] [-k GRAINS]
  -n FRAMES           frames to simulate (default 600)
  -b BROKEN_FRACTION  broken share by count, 0..1 (default 0.10)
  -s SEED             simulator seed (default 1)
  -c COVERAGE         share of the frame covered by kernels (default 0.05)
  -g BATCH_GRAINS     kernels per batch (default 5000)
  -o REPORT           batch report file (default /dev/stdout)
  -k GRAINS           per-object report file (default: none)
Environment: the scale, set once: PIXELS_PER_MM (default 12) or CALIBRATION_FILE (a file from
calibrate.sh: calibrated lengths), passed to ricecalib; HEAD_LENGTH_MM (6.6), RICE_BUILD (./build).
USAGE
}
set -euo pipefail
frames=600 broken=0.10 seed=1 coverage=0.05 batch=5000 report=/dev/stdout grains=""
while getopts "n:b:s:c:g:o:k:h" opt; do
  case $opt in
    n) frames=$OPTARG ;; b) broken=$OPTARG ;; s) seed=$OPTARG ;; c) coverage=$OPTARG ;;
    g) batch=$OPTARG ;; o) report=$OPTARG ;; k) grains=$OPTARG ;;
    h) usage; exit 0 ;; *) usage >&2; exit 2 ;;
  esac
done
. "$(dirname "$0")/_common.sh"
# shellcheck disable=SC2046
exec gst-launch-1.0 -q ricesimsrc num-buffers="$frames" broken-fraction="$broken" seed="$seed" coverage="$coverage" \
  pixels-per-mm="${PIXELS_PER_MM:-12}" ! $(rice_chain "$report" "$grains" "$batch") ! fakesink
