#!/usr/bin/env bash
# Calibrate the camera from the dot-grid target (thesis §3.1): ricecalib
# mode=calibrate finds the target in the frames, fits the model, writes the
# calibration file and ends the stream; the measuring scripts then use it
# (CALIBRATION_FILE=...). The figures of merit are printed from the
# element's rice-calibration message.
usage() {
  cat <<USAGE
usage: $0 -o CALIBRATION.yaml [-m METHOD] [-P PITCH_MM] [-D DOT_MM] SOURCE
SOURCE is one of:
  -c ADDRESS      a GigE Vision camera by IPv4 address (aravissrc; never a name)
  -r RAW.mkv      a lossless recording of raw frames (measure-camera.sh -r)
  -i TARGET.png   one image of the target (8 or 16-bit grey PNG)
Options:
  -o FILE         the calibration file to write (required)
  -m METHOD       prm (default, the thesis's recommendation), slse, lse or bdm
  -P PITCH_MM     dot pitch of the target (default 2)
  -D DOT_MM       dot diameter of the target (default 1)
  -e EXPOSURE_US  camera exposure in microseconds (camera only; default: as the camera is set)
  -G GAIN_DB      camera gain in dB (camera only)
  -p PACKET_SIZE  GigE Vision packet size in bytes, at most the path MTU (camera only)
  -F FORMAT       GRAY8 (default) or GRAY16_LE (Mono10/12/16 cameras)
The camera options are those of measure-camera.sh.
Environment: RICE_BUILD (./build).
USAGE
}
set -euo pipefail
output="" method=prm pitch=2 dot=1 camera="" recording="" image="" exposure="" gain="" packet="" format=GRAY8
while getopts "o:m:P:D:c:r:i:e:G:p:F:h" opt; do
  case $opt in
    o) output=$OPTARG ;; m) method=$OPTARG ;; P) pitch=$OPTARG ;; D) dot=$OPTARG ;;
    c) camera=$OPTARG ;; r) recording=$OPTARG ;; i) image=$OPTARG ;;
    e) exposure=$OPTARG ;; G) gain=$OPTARG ;; p) packet=$OPTARG ;; F) format=$OPTARG ;;
    h) usage; exit 0 ;; *) usage >&2; exit 2 ;;
  esac
done
shift $((OPTIND - 1))
[ $# -eq 0 ] || { usage >&2; exit 2; }
[ -n "$output" ] || { echo "$0: -o CALIBRATION.yaml is required" >&2; usage >&2; exit 2; }
case $method in prm|slse|lse|bdm) ;; *) echo "$0: -m must be prm, slse, lse or bdm (got '$method')" >&2; exit 2 ;; esac
case $format in GRAY8|GRAY16_LE) ;; *) echo "$0: -F must be GRAY8 or GRAY16_LE (got '$format')" >&2; exit 2 ;; esac
sources=0
for s in "$camera" "$recording" "$image"; do [ -n "$s" ] && sources=$((sources + 1)); done
[ $sources -eq 1 ] || { echo "$0: give exactly one source: -c ADDRESS, -r RAW.mkv or -i TARGET.png" >&2; exit 2; }
. "$(dirname "$0")/_common.sh"

if [ -n "$camera" ]; then
  source_desc="$(rice_camera_source "$camera" "$exposure" "$gain" "$packet" "") ! video/x-raw,format=$format"
elif [ -n "$recording" ]; then
  [ -f "$recording" ] || { echo "$0: no such file: $recording" >&2; exit 1; }
  source_desc="filesrc location=$recording ! matroskademux ! video/x-raw,format=$format"
else
  [ -f "$image" ] || { echo "$0: no such file: $image" >&2; exit 1; }
  source_desc="filesrc location=$image ! pngdec ! videoconvert ! video/x-raw,format=$format ! imagefreeze num-buffers=1"
fi
rm -f "$output"
# -m prints the bus messages: the rice-calibration message carries the figures.
# shellcheck disable=SC2086
log=$(gst-launch-1.0 -m $source_desc \
  ! ricecalib mode=calibrate method=$method pitch-mm=$pitch dot-diameter-mm=$dot calibration-file="$output" \
  ! fakesink 2>&1) || { echo "$log" | grep -o "ERROR: from element .*" | head -1 | sed 's/^ERROR: from element [^ ]*: /error: /' >&2 \
    || echo "$log" >&2; exit 1; }
[ -f "$output" ] || { echo "$0: no calibration written" >&2; echo "$log" | grep -iE "error|warn" >&2; exit 1; }
echo "$log" | grep -o 'rice-calibration, .*' | tr ',' '\n' | sed -n 's/^ *\(method\|dots\|columns\|rows\|eps-[a-z-]*\)=.*)\(.*\)/\1 \2/p' \
  | sed 's/;$//' | awk '{printf "  %-36s %s\n", $1, $2}'
echo "calibration written to $output"
