#!/usr/bin/env bash
# Measure live from a GigE Vision camera (aravissrc), opened by its IPv4
# address: a camera name would make Aravis broadcast a discovery on every
# network interface.
usage() {
  cat <<USAGE
usage: $0 [-e EXPOSURE_US] [-G GAIN_DB] [-p PACKET_SIZE] [-f FPS] [-W WIDTH] [-H HEIGHT]
          [-F FORMAT] [-n FRAMES] [-g BATCH_GRAINS] [-o REPORT] [-k GRAINS] [-r RAW.mkv] ADDRESS
  ADDRESS          the camera's IPv4 address, e.g. 192.168.1.50
  -e EXPOSURE_US   exposure time in microseconds (default: as the camera is set)
  -G GAIN_DB       gain in dB (default: as the camera is set)
  -p PACKET_SIZE   GigE Vision packet size in bytes, at most the path MTU (default: the camera's)
  -f FPS           frame rate (default 20)
  -W WIDTH -H HEIGHT  frame size (default 1360 x 1024)
  -F FORMAT        GRAY8 (Mono8 cameras, default) or GRAY16_LE (Mono10/12/16 cameras)
  -n FRAMES        stop after this many frames (default: run until Ctrl-C)
  -g BATCH_GRAINS  kernels per batch (default 25000)
  -o REPORT        batch report file (default /dev/stdout)
  -k GRAINS        per-object report file (default: none)
  -r RAW.mkv       also record the raw frames losslessly (Matroska) for measure-recording.sh
The chain measures GRAY8 (Mono8) and GRAY16_LE (Mono10/12/16, all three as aravissrc maps them).
Ctrl-C stops cleanly: the batch in progress is written with "partial": true.
Environment: the scale, set once: PIXELS_PER_MM (default 12) or CALIBRATION_FILE (a file from
calibrate.sh: calibrated lengths), passed to ricecalib; HEAD_LENGTH_MM (6.6), RICE_BUILD (./build).
USAGE
}
set -euo pipefail
exposure="" gain="" packet="" fps=20 width=1360 height=1024 frames="" batch=25000 format=GRAY8
report=/dev/stdout grains="" raw=""
while getopts "e:G:p:f:W:H:F:n:g:o:k:r:h" opt; do
  case $opt in
    e) exposure=$OPTARG ;; G) gain=$OPTARG ;; p) packet=$OPTARG ;; f) fps=$OPTARG ;;
    W) width=$OPTARG ;; H) height=$OPTARG ;; F) format=$OPTARG ;; n) frames=$OPTARG ;;
    g) batch=$OPTARG ;; o) report=$OPTARG ;; k) grains=$OPTARG ;; r) raw=$OPTARG ;;
    h) usage; exit 0 ;; *) usage >&2; exit 2 ;;
  esac
done
shift $((OPTIND - 1))
[ $# -eq 1 ] || { usage >&2; exit 2; }
address=$1
. "$(dirname "$0")/_common.sh"
src=$(rice_camera_source "$address" "$exposure" "$gain" "$packet" "$frames") || exit 2
rice_check_gray_format "$format" || exit 2
caps="video/x-raw,format=$format,width=$width,height=$height,framerate=$fps/1"
chain=$(rice_chain "$report" "$grains" "$batch")
if [ -n "$raw" ]; then
  # shellcheck disable=SC2086
  exec gst-launch-1.0 -q -e $src ! "$caps" ! $chain ! tee name=t \
    t. ! queue ! fakesink sync=false \
    t. ! queue max-size-buffers=20 max-size-bytes=0 max-size-time=0 ! matroskamux ! filesink location="$raw"
fi
# shellcheck disable=SC2086
exec gst-launch-1.0 -q -e $src ! "$caps" ! $chain ! fakesink sync=false
