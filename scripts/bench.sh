#!/usr/bin/env bash
# make bench: runs the benchmarks on one core (taskset), prints medians and ratios.
set -euo pipefail
cd "$(dirname "$0")/.."
build="${1:-build}"
runner=""
command -v taskset >/dev/null && runner="taskset -c 0"
$runner "$build/tests/bench/bench_chain" "${@:2}"
