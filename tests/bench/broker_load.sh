#!/usr/bin/env bash
# How much one local Mosquitto broker carries from N simulated lines, each a
# whole measuring chain publishing through ricepublish (batches QoS 1, kernel
# lines QoS 0): messages per second that reached one subscriber, and the
# broker's own CPU time per 1000 messages (its headroom). docs/mill.md.
#   tests/bench/broker_load.sh [LINES] [FRAMES_PER_LINE] [BATCH_GRAINS]
set -euo pipefail
lines=${1:-4} frames=${2:-300} batch=${3:-20}
root="$(cd "$(dirname "$0")/../.." && pwd)"
build="${RICE_BUILD:-$root/build}"
export GST_PLUGIN_PATH_1_0="$build/gst:/usr/lib/x86_64-linux-gnu/gstreamer-1.0" GST_PLUGIN_SYSTEM_PATH_1_0=
tmp=$(mktemp -d)
export GST_REGISTRY_1_0="$tmp/registry.bin"
port=$(python3 -c 'import socket; s=socket.socket(); s.bind(("127.0.0.1", 0)); print(s.getsockname()[1])')
printf 'listener %s 127.0.0.1\nallow_anonymous true\npersistence false\nmax_queued_messages 0\n' "$port" > "$tmp/m.conf"
/usr/sbin/mosquitto -c "$tmp/m.conf" > "$tmp/m.log" 2>&1 &
broker=$!
trap 'kill $broker 2>/dev/null; rm -rf "$tmp"' EXIT
for _ in $(seq 50); do mosquitto_sub -p "$port" -t x -W 1 -C 1 2>&1 | grep -q refused || break; sleep 0.1; done
mosquitto_sub -p "$port" -q 1 -t 'rice/+/batch' -t 'rice/+/kernels' -F '%t' > "$tmp/topics.txt" &
sub=$!
sleep 0.5
cpu0=$(awk '{print $14 + $15}' /proc/$broker/stat)
start=$(date +%s.%N)
pids=()
for i in $(seq "$lines"); do
  gst-launch-1.0 -q ricesimsrc num-buffers="$frames" seed="$i" ! ricecalib pixels-per-mm=12 ! ricesegment ! \
    ricesingles ! ricelength ! riceclassify ! ricebatch batch-grains="$batch" ! \
    ricepublish broker="mqtt://127.0.0.1:$port" line="line-$i" kernels=true snapshot-seconds=1 \
    spool-location="$tmp/spool-$i" ! fakesink > "$tmp/line-$i.log" 2>&1 &
  pids+=($!)
done
for p in "${pids[@]}"; do wait "$p"; done
end=$(date +%s.%N)
sleep 1
kill $sub
cpu1=$(awk '{print $14 + $15}' /proc/$broker/stat)
tick=$(getconf CLK_TCK)
batches=$(grep -c '/batch$' "$tmp/topics.txt" || true)
kernels=$(grep -c '/kernels$' "$tmp/topics.txt" || true)
awk -v l="$lines" -v b="$batches" -v k="$kernels" -v s="$start" -v e="$end" -v c0="$cpu0" -v c1="$cpu1" -v t="$tick" 'BEGIN {
  d = e - s; cpu = (c1 - c0) / t;
  printf "lines %d, %.1f s: %d batch lines (%.1f/s), %d kernel lines (%.0f/s); broker CPU %.2f s (%.1f ms per 1000 messages)\n",
         l, d, b, b / d, k, k / d, cpu, 1000 * cpu * 1000 / (b + k)
}'
