#!/usr/bin/env bash
# Measure a file of raw 8-bit frames (Mono8, rows of WIDTH bytes, no header),
# such as `ricesimsrc ! filesink` or a camera dump writes.
usage() {
  cat <<USAGE
usage: $0 [-f FPS] [-g BATCH_GRAINS] [-o REPORT] [-k GRAINS] FILE WIDTH HEIGHT
  -f FPS           frame rate for timestamps (default 20)
  -g BATCH_GRAINS  kernels per batch (default 25000)
  -o REPORT        batch report file (default /dev/stdout)
  -k GRAINS        per-object report file (default: none)
Environment: the scale, set once: PIXELS_PER_MM (default 12) or CALIBRATION_FILE (a file from
calibrate.sh: calibrated lengths), passed to ricecalib; HEAD_LENGTH_MM (6.6), RICE_BUILD (./build).
USAGE
}
set -euo pipefail
fps=20 batch=25000 report=/dev/stdout grains=""
while getopts "f:g:o:k:h" opt; do
  case $opt in
    f) fps=$OPTARG ;; g) batch=$OPTARG ;; o) report=$OPTARG ;; k) grains=$OPTARG ;;
    h) usage; exit 0 ;; *) usage >&2; exit 2 ;;
  esac
done
shift $((OPTIND - 1))
[ $# -eq 3 ] || { usage >&2; exit 2; }
file=$1 width=$2 height=$3
[ -f "$file" ] || { echo "$0: no such file: $file" >&2; exit 1; }
size=$(stat -c %s "$file")
if [ $((size % (width * height))) -ne 0 ]; then
  echo "$0: $file holds $size bytes, not a whole number of ${width}x${height} frames" >&2
  exit 1
fi
. "$(dirname "$0")/_common.sh"
# shellcheck disable=SC2046
exec gst-launch-1.0 -q filesrc location="$file" \
  ! rawvideoparse format=gray8 width="$width" height="$height" framerate="$fps/1" plane-strides="<$width>" \
  ! $(rice_chain "$report" "$grains" "$batch") ! fakesink
