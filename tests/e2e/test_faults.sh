#!/usr/bin/env bash
# Faults a plant throws at the chain, through gst-launch-1.0 as users run it
# (docs/robustness.md): a pipeline killed with SIGKILL leaves only whole lines
# in every report file; a report on a full disk is an element error naming the
# file and the pipeline stops by itself; gst-launch-1.0 -e stopped with SIGINT
# writes the batch in progress. Every line is parsed by rice-soak --check-*.
# (The camera unplugged mid-run: tests/e2e/test_camera.cpp.)
set -euo pipefail
soak=$1
tmp=$(mktemp -d)
pids=()
cleanup() {
  for p in "${pids[@]}"; do kill -9 "$p" 2>/dev/null || true; done
  rm -rf "$tmp"
}
trap cleanup EXIT
fail() { echo "FAIL: $*" >&2; exit 1; }

chain="ricecalib pixels-per-mm=12 ! ricesegment ! ricesingles ! ricelength ! riceclassify"
source="ricesimsrc width=640 height=480 coverage=0.08"

lines() { if [ -f "$1" ]; then wc -l < "$1"; else echo 0; fi; }
# Waits (at most 60 s) until file has at least n lines.
wait_for_lines() {
  local i
  for ((i = 0; i < 600; i++)); do
    [ "$(lines "$1")" -ge "$2" ] && return 0
    sleep 0.1
  done
  fail "$1 did not reach $2 lines in 60 s: $(tail -c 300 "$3" 2>/dev/null)"
}
check() {  # kind file: every line parses, batches follow on
  "$soak" "--check-$1" "$2" > "$tmp/check.txt" 2>&1 || fail "$2: $(cat "$tmp/check.txt")"
}

# 1. SIGKILL mid-run, at three moments, while the writer thread is busy
#    (the source is not live: frames come as fast as the chain takes them).
for k in 1 2 3; do
  d="$tmp/kill$k"
  mkdir "$d"
  gst-launch-1.0 -q $source seed=$k num-buffers=1000000 ! $chain ! ricebatch batch-grains=100 \
    report-location="$d/batches.jsonl" grains-location="$d/objects.jsonl" csv-location="$d/batches.csv" \
    ! fakesink sync=false > "$d/out.txt" 2>&1 &
  pid=$!
  pids+=("$pid")
  wait_for_lines "$d/batches.jsonl" $((k + 1)) "$d/out.txt"
  sleep "0.0$((k * 3))"
  kill -9 "$pid"
  wait "$pid" 2>/dev/null || true
  [ "$(lines "$d/objects.jsonl")" -gt 100 ] || fail "kill $k: only $(lines "$d/objects.jsonl") object lines"
  check report "$d/batches.jsonl"
  check grains "$d/objects.jsonl"
  check csv "$d/batches.csv"
  grep -q '"partial":true' "$d/batches.jsonl" && fail "kill $k: a partial batch from a killed pipeline"
  echo "SIGKILL $k: $(lines "$d/batches.jsonl") batch lines, $(lines "$d/objects.jsonl") object lines, all whole"
done

# 2. Each report on a full disk: an error naming /dev/full, and gst-launch-1.0
#    ends by itself (bounded by timeout) with an error status, not a signal.
for prop in report-location grains-location csv-location; do
  set +e
  timeout 120 gst-launch-1.0 $source seed=4 num-buffers=400 ! $chain ! ricebatch batch-grains=100 \
    "$prop=/dev/full" ! fakesink sync=false > "$tmp/full.txt" 2>&1
  rc=$?
  set -e
  [ "$rc" -ne 124 ] || fail "$prop=/dev/full: the pipeline did not stop in 120 s"
  [ "$rc" -ne 0 ] && [ "$rc" -lt 128 ] || fail "$prop=/dev/full: exit status $rc: $(cat "$tmp/full.txt")"
  grep -q 'ERROR: from element .*ricebatch' "$tmp/full.txt" || fail "$prop: no element error: $(cat "$tmp/full.txt")"
  grep -q '"/dev/full": No space left on device' "$tmp/full.txt" || fail "$prop: message: $(cat "$tmp/full.txt")"
  if grep -q 'CRITICAL\|Segmentation' "$tmp/full.txt"; then fail "$prop: $(cat "$tmp/full.txt")"; fi
  echo "$prop=/dev/full: $(grep -o 'Could not write[^.]*' "$tmp/full.txt" | head -1)"
done
# A full object report next to a sound batch report: what was written is whole.
set +e
timeout 120 gst-launch-1.0 -q $source seed=5 num-buffers=400 ! $chain ! ricebatch batch-grains=50 \
  report-location="$tmp/before-full.jsonl" csv-location=/dev/full ! fakesink sync=false > "$tmp/full.txt" 2>&1
set -e
check report "$tmp/before-full.jsonl"

# A disk that fills in the middle of a write (here the file size limit, 64 kB,
# with SIGXFSZ ignored so that the write fails with EFBIG): the error names
# the file, and the file is cut back to its last whole line. (The writer
# before rice::LineFile left the part of a line stdio had written.)
set +e
(trap '' XFSZ; ulimit -f 64; exec timeout 120 gst-launch-1.0 $source seed=7 num-buffers=2000 ! $chain \
  ! ricebatch batch-grains=100 grains-location="$tmp/limited.jsonl" ! fakesink sync=false) > "$tmp/limit.txt" 2>&1
rc=$?
set -e
[ "$rc" -ne 0 ] && [ "$rc" -lt 124 ] || fail "file size limit: exit status $rc: $(cat "$tmp/limit.txt")"
grep -q "\"$tmp/limited.jsonl\": File too large" "$tmp/limit.txt" || fail "file size limit: $(cat "$tmp/limit.txt")"
check grains "$tmp/limited.jsonl"
echo "file size limit: $(lines "$tmp/limited.jsonl") whole object lines kept, $(stat -c %s "$tmp/limited.jsonl") bytes"

# 3. gst-launch-1.0 -e and SIGINT (Ctrl-C) on a live source: the batch in
#    progress is written, marked partial, after the complete ones.
d="$tmp/sigint"
mkdir "$d"
gst-launch-1.0 -e $source seed=6 is-live=true num-buffers=100000 ! $chain ! ricebatch batch-grains=300 \
  report-location="$d/batches.jsonl" grains-location="$d/objects.jsonl" csv-location="$d/batches.csv" \
  ! fakesink > "$d/out.txt" 2>&1 &
pid=$!
pids+=("$pid")
wait_for_lines "$d/batches.jsonl" 2 "$d/out.txt"
complete=$(lines "$d/batches.jsonl")
kill -INT "$pid"
rc=0
for ((i = 0; i < 300; i++)); do kill -0 "$pid" 2>/dev/null || break; sleep 0.1; done
kill -0 "$pid" 2>/dev/null && fail "gst-launch-1.0 -e did not end 30 s after SIGINT"
wait "$pid" || rc=$?
[ "$rc" -eq 0 ] || fail "gst-launch-1.0 -e ended with status $rc after SIGINT: $(cat "$d/out.txt")"
check report "$d/batches.jsonl"
check grains "$d/objects.jsonl"
check csv "$d/batches.csv"
total=$(lines "$d/batches.jsonl")
[ "$total" -gt "$complete" ] || fail "no batch line after SIGINT ($total lines, $complete before)"
tail -n 1 "$d/batches.jsonl" | grep -q '"partial":true' || fail "the last line is not partial: $(tail -n 1 "$d/batches.jsonl")"
[ "$(grep -c '"partial":true' "$d/batches.jsonl")" -eq 1 ] || fail "more than one partial batch"
echo "SIGINT with -e: $((total - 1)) complete batches and the partial one"
echo "faults OK"
