#!/usr/bin/env bash
# make bench: runs every benchmark on one core (taskset), printing medians and
# ratios to the baselines measured in the same run. Extra arguments go to each
# benchmark (e.g. --benchmark_filter=Chain).
set -euo pipefail
cd "$(dirname "$0")/.."
build="${1:-build}"
shift || true
runner=""
command -v taskset >/dev/null && runner="taskset -c 0"
for bench in bench_chain bench_segment bench_knn; do
  exe="$build/tests/bench/$bench"
  [ -x "$exe" ] || { echo "bench: $exe not built" >&2; exit 1; }
  echo "== $bench"
  $runner "$exe" --benchmark_color=false "$@"
done
# The elements' own cost over the library chain, on the same frames (GStreamer
# with this build's plugin; an isolated registry).
. scripts/gst-env.sh "$build"
export GST_REGISTRY_1_0="$(cd "$build" && pwd)/bench-registry.bin"
echo "== bench_elements"
$runner "$build/tests/bench/bench_elements"
