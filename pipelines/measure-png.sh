#!/usr/bin/env bash
# Measure a folder of 8-bit greyscale PNG frames named frame_00000.png, ...
# (as rice-sim writes them, or as recorded by a camera).
usage() {
  cat <<USAGE
usage: $0 [-f FPS] [-p PATTERN] [-g BATCH_GRAINS] [-o REPORT] [-k GRAINS] DIR
  DIR              folder holding the frames
  -p PATTERN       file name pattern (default frame_%05d.png)
  -f FPS           frame rate for timestamps (default 20)
  -g BATCH_GRAINS  kernels per batch (default 25000)
  -o REPORT        batch report file (default /dev/stdout)
  -k GRAINS        per-object report file (default: none)
Environment: the scale, set once: PIXELS_PER_MM (default 12) or CALIBRATION_FILE (a file from
calibrate.sh: calibrated lengths), passed to ricecalib; HEAD_LENGTH_MM (6.6), RICE_BUILD (./build).
USAGE
}
set -euo pipefail
fps=20 pattern=frame_%05d.png batch=25000 report=/dev/stdout grains=""
while getopts "f:p:g:o:k:h" opt; do
  case $opt in
    f) fps=$OPTARG ;; p) pattern=$OPTARG ;; g) batch=$OPTARG ;; o) report=$OPTARG ;; k) grains=$OPTARG ;;
    h) usage; exit 0 ;; *) usage >&2; exit 2 ;;
  esac
done
shift $((OPTIND - 1))
[ $# -eq 1 ] || { usage >&2; exit 2; }
dir=$1
[ -d "$dir" ] || { echo "$0: no such folder: $dir" >&2; exit 1; }
first=$(printf "$pattern" 0)
[ -f "$dir/$first" ] || { echo "$0: $dir/$first not found (the sequence starts at index 0)" >&2; exit 1; }
. "$(dirname "$0")/_common.sh"
# shellcheck disable=SC2046
exec gst-launch-1.0 -q multifilesrc location="$dir/$pattern" index=0 caps="image/png,framerate=$fps/1" \
  ! pngdec ! videoconvert ! video/x-raw,format=GRAY8 ! $(rice_chain "$report" "$grains" "$batch") ! fakesink
