#!/usr/bin/env bash
# make demo: measure 600 frames of the simulated chute (about 25,000 single
# kernels, 10 % broken) in batches of 5,000 kernels; print the batch report
# (one JSON line per batch, kept in demo-report.jsonl) and a summary table.
set -euo pipefail
cd "$(dirname "$0")/.."
. scripts/gst-env.sh "${1:-build}"
report="${DEMO_REPORT:-$(cd "${1:-build}" && pwd)/demo-report.jsonl}"
echo "Measuring 600 simulated frames (1360x1024, 12 px/mm, 10 % broken by count)..." >&2
gst-launch-1.0 -q ricesimsrc num-buffers=600 seed=1 broken-fraction=0.10 \
  ! ricesegment ! ricesingles ! ricelength ! riceclassify \
  ! ricebatch batch-grains=5000 report-location="$report" \
  ! fakesink
cat "$report"
echo
# The same lines as a table (fields: docs/reports.md).
awk '
  function field(name,   m) {
    if (match($0, "\"" name "\":[-0-9.eE+]+")) return substr($0, RSTART + length(name) + 3, RLENGTH - length(name) - 3)
    return "-"
  }
  BEGIN { printf "%-6s %8s %10s %8s %10s %10s\n", "batch", "kernels", "broken %", "+-95 %", "by mass %", "truth %" }
  { printf "%-6s %8s %10.2f %8.2f %10.2f %10.2f\n", field("batch"), field("singles"), field("broken_pct_count"),
           field("broken_pct_count_ci95"), field("broken_pct_mass"), field("truth_broken_pct_count") }
' "$report"
echo
echo "broken % is by count over the single kernels measured, +-95 % its interval (thesis §4.1);" >&2
echo "truth is the simulator's own figure over the kernels it drew single and whole in view." >&2
echo "The last batch is the partial one at end of stream. Full report: $report" >&2
