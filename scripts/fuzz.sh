#!/usr/bin/env bash
# make fuzz: builds the libFuzzer targets (tests/fuzz) in a clang build of
# their own with AddressSanitizer and UBSan, then runs each for SECONDS
# (default 60) from its seed corpus (tests/fuzz/corpus/<target>). New inputs
# go to BUILD/corpus/<target>, a crash, hang or sanitizer report to
# BUILD/artifacts/ (and the exit status is 1). docs/robustness.md.
# usage: scripts/fuzz.sh [BUILD [SECONDS [TARGET...]]]
# With FUZZ_RUNS=N each target instead runs N inputs from a fixed seed
# (FUZZ_SEED, default 1): the same inputs on every machine, as CI needs (a
# time budget explores further on a faster machine and may find something
# new there; finding new things is what `make fuzz` is for).
set -euo pipefail
cd "$(dirname "$0")/.."
build="${1:-build-fuzz}"
seconds="${2:-60}"
shift 2 2>/dev/null || shift $#
./scripts/sanitizer-build.sh "$build"
targets=("$@")
[ ${#targets[@]} -gt 0 ] || targets=($(sed -n "s/^  '\(fuzz_[a-z_]*\)',$/\1/p" tests/fuzz/meson.build))
ninja -C "$build" "${targets[@]/#/tests/fuzz/}" > /dev/null
mkdir -p "$build/artifacts"
export ASAN_OPTIONS="${ASAN_OPTIONS:-detect_leaks=1:abort_on_error=1}"
export UBSAN_OPTIONS="${UBSAN_OPTIONS:-print_stacktrace=1:halt_on_error=1}"
status=0
for t in "${targets[@]}"; do
  mkdir -p "$build/corpus/$t"
  log="$build/artifacts/$t.log"
  budget=(-max_total_time="$seconds")
  spent="in ${seconds} s"
  if [ -n "${FUZZ_RUNS:-}" ]; then
    budget=(-runs="$FUZZ_RUNS" -seed="${FUZZ_SEED:-1}")
    spent="from seed ${FUZZ_SEED:-1}"
  fi
  if "$build/tests/fuzz/$t" "${budget[@]}" -timeout=10 -rss_limit_mb=2048 -max_len=65536 \
      -print_final_stats=1 -artifact_prefix="$build/artifacts/$t-" \
      "$build/corpus/$t" "tests/fuzz/corpus/$t" > "$log" 2>&1; then
    echo "$t: $(grep -o 'stat::number_of_executed_units: *[0-9]*' "$log" | grep -o '[0-9]*$') runs $spent, no finding"
  else
    echo "$t: FINDING (log: $log)" >&2
    grep -m 5 -E 'ERROR|SUMMARY|rice fuzz|runtime error|Test unit written' "$log" >&2 || tail -20 "$log" >&2
    status=1
  fi
done
exit $status
