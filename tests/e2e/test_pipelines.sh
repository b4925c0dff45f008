#!/usr/bin/env bash
# Runs the user-facing scripts in pipelines/ on simulated input and checks
# that each prints batch lines (the scripts are what users copy).
set -euo pipefail
root=$1 rice_sim=$2
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
fail() { echo "FAIL: $*" >&2; exit 1; }

check_report() {  # file, expected number of lines
  local n
  n=$(grep -c '"batch":' "$1" || true)
  [ "$n" -ge "$2" ] || fail "$1 has $n batch lines, expected at least $2: $(cat "$1")"
  grep -q '"broken_pct_count":[0-9]' "$1" || fail "$1 has no broken_pct_count"
}

"$root/pipelines/measure-sim.sh" -h | grep -q usage || fail "measure-sim.sh -h"
"$root/pipelines/measure-sim.sh" -n 30 -g 500 -o "$tmp/sim.jsonl" -k "$tmp/sim-grains.jsonl"
check_report "$tmp/sim.jsonl" 2
[ "$(wc -l < "$tmp/sim-grains.jsonl")" -gt 500 ] || fail "per-object report too short"

"$rice_sim" --seed 3 --frames 10 --output "$tmp/png" > /dev/null
"$root/pipelines/measure-png.sh" -g 200 -o "$tmp/png.jsonl" "$tmp/png"
check_report "$tmp/png.jsonl" 1
if "$root/pipelines/measure-png.sh" "$tmp/nothing-here" 2> "$tmp/err"; then fail "missing folder accepted"; fi
grep -q "no such folder" "$tmp/err" || fail "missing folder message: $(cat "$tmp/err")"

# Raw frames with a width that is not a multiple of 4 (no row padding in the file).
"$rice_sim" --seed 5 --frames 6 --width 1001 --height 700 --output "$tmp/raw" --raw frames.gray8 > /dev/null
mv "$tmp/raw/frames.gray8" "$tmp/frames.gray8"
"$root/pipelines/measure-raw.sh" -g 100 -o "$tmp/raw.jsonl" "$tmp/frames.gray8" 1001 700
check_report "$tmp/raw.jsonl" 1
if "$root/pipelines/measure-raw.sh" "$tmp/frames.gray8" 1000 700 2> "$tmp/err"; then fail "wrong size accepted"; fi
grep -q "not a whole number" "$tmp/err" || fail "wrong size message: $(cat "$tmp/err")"
# Calibrate from a target image seen through the 8 mm lens preset, then
# measure rice seen through the same lens with the calibration.
"$root/pipelines/calibrate.sh" -h | grep -q usage || fail "calibrate.sh -h"
"$rice_sim" --target --lens 8mm --seed 7 --rotation-deg 5 --output "$tmp/target" > /dev/null
"$root/pipelines/calibrate.sh" -o "$tmp/chute.yaml" -i "$tmp/target/target.png" > "$tmp/calib.txt"
[ -f "$tmp/chute.yaml" ] || fail "calibrate.sh wrote no file: $(cat "$tmp/calib.txt")"
grep -q "eps-sigma-um-after " "$tmp/calib.txt" || fail "calibrate.sh printed no figures: $(cat "$tmp/calib.txt")"
"$rice_sim" --seed 8 --frames 10 --lens 8mm --output "$tmp/lens-png" > /dev/null
CALIBRATION_FILE="$tmp/chute.yaml" "$root/pipelines/measure-png.sh" -g 200 -o "$tmp/calibrated.jsonl" "$tmp/lens-png"
check_report "$tmp/calibrated.jsonl" 1
# A rice frame is not a target: an error saying what was found, and no file.
if "$root/pipelines/calibrate.sh" -o "$tmp/bad.yaml" -i "$tmp/png/frame_00000.png" 2> "$tmp/err"; then
  fail "a rice frame was taken for a target"
fi
grep -q "No usable calibration target" "$tmp/err" || fail "calibrate.sh message: $(cat "$tmp/err")"
[ ! -e "$tmp/bad.yaml" ] || fail "calibrate.sh wrote a file from a rice frame"
if CALIBRATION_FILE="$tmp/none.yaml" "$root/pipelines/measure-png.sh" "$tmp/png" 2> "$tmp/err"; then
  fail "missing calibration file accepted"
fi
grep -q "CALIBRATION_FILE" "$tmp/err" || fail "missing calibration message: $(cat "$tmp/err")"
# publish.sh against a broker of this test's own (free loopback port, own
# configuration, never a system broker): the batch lines and the status arrive.
"$root/pipelines/publish.sh" -h | grep -q usage || fail "publish.sh -h"
port=$(python3 -c 'import socket; s=socket.socket(); s.bind(("127.0.0.1", 0)); print(s.getsockname()[1])')
printf 'listener %s 127.0.0.1\nallow_anonymous true\npersistence false\n' "$port" > "$tmp/mosquitto.conf"
/usr/sbin/mosquitto -c "$tmp/mosquitto.conf" > "$tmp/mosquitto.log" 2>&1 &
broker_pid=$!
trap 'kill $broker_pid 2>/dev/null; rm -rf "$tmp"' EXIT
for _ in $(seq 50); do mosquitto_sub -p "$port" -t x -W 1 -C 1 2>&1 | grep -q refused || break; sleep 0.1; done
timeout 60 mosquitto_sub -p "$port" -t 'rice/+/batch' -t 'rice/+/status' -v > "$tmp/published.txt" &
sub_pid=$!
sleep 0.5
"$root/pipelines/publish.sh" -B "mqtt://127.0.0.1:$port" -l line-9 -n 30 -g 300 -S "$tmp/spool" -o "$tmp/pub.jsonl" \
  > "$tmp/publish.out" 2>&1 || fail "publish.sh: $(cat "$tmp/publish.out")"
sleep 1
kill $sub_pid 2>/dev/null || true
check_report "$tmp/pub.jsonl" 2
[ "$(grep -c '^rice/line-9/batch {"stream_id":' "$tmp/published.txt")" -eq "$(wc -l < "$tmp/pub.jsonl")" ] ||
  fail "published batches differ from the report: $(cut -c1-80 "$tmp/published.txt")"
grep -q '^rice/line-9/status offline$' "$tmp/published.txt" || fail "no offline status: $(cut -c1-80 "$tmp/published.txt")"
echo "pipelines OK"
