#!/usr/bin/env bash
# make demo: measure 600 frames of the simulated chute (about 27,000 single
# kernels, 10 % broken) and print one JSON line per batch of 5,000 kernels.
set -euo pipefail
cd "$(dirname "$0")/.."
. scripts/gst-env.sh "${1:-build}"
echo "Measuring 600 simulated frames (1360x1024, 12 px/mm, 10 % broken by count)..." >&2
gst-launch-1.0 -q ricesimsrc num-buffers=600 seed=1 broken-fraction=0.10 \
  ! ricesegment ! ricesingles ! ricelength ! riceclassify \
  ! ricebatch batch-grains=5000 report-location=/dev/stdout \
  ! fakesink
echo "Each line is one batch: broken_pct_count is the measured broken % by count," >&2
echo "broken_pct_count_ci95 its 95 % half-width, truth_broken_pct_count the simulator's own figure." >&2
