#!/usr/bin/env bash
# Measure a lossless recording of raw Mono8 (GRAY8) or Mono10-16 (GRAY16_LE) frames (Matroska, as written by
# measure-camera.sh -r or record-annotated.sh -r) with its own timestamps:
# the same frames give the same batches as the live run.
usage() {
  cat <<USAGE
usage: $0 [-g BATCH_GRAINS] [-o REPORT] [-k GRAINS] RAW.mkv
  -g BATCH_GRAINS  kernels per batch (default 25000)
  -o REPORT        batch report file (default /dev/stdout)
  -k GRAINS        per-object report file (default: none)
Environment: the scale, set once: PIXELS_PER_MM (default 12) or CALIBRATION_FILE (a file from
calibrate.sh: calibrated lengths), passed to ricecalib; HEAD_LENGTH_MM (6.6), RICE_BUILD (./build).
USAGE
}
set -euo pipefail
batch=25000 report=/dev/stdout grains=""
while getopts "g:o:k:h" opt; do
  case $opt in
    g) batch=$OPTARG ;; o) report=$OPTARG ;; k) grains=$OPTARG ;;
    h) usage; exit 0 ;; *) usage >&2; exit 2 ;;
  esac
done
shift $((OPTIND - 1))
[ $# -eq 1 ] || { usage >&2; exit 2; }
file=$1
[ -f "$file" ] || { echo "$0: no such file: $file" >&2; exit 1; }
. "$(dirname "$0")/_common.sh"
# shellcheck disable=SC2046
exec gst-launch-1.0 -q filesrc location="$file" ! matroskademux ! video/x-raw \
  ! $(rice_chain "$report" "$grains" "$batch") ! fakesink
