#!/usr/bin/env bash
# Measure and, through a tee, record an annotated video (riceoverlay: objects
# coloured by status and class, measured lengths, the batch figure) that a
# standard player opens; the batch report is written as usual. The raw frames
# can be recorded losslessly too, for measure-recording.sh.
usage() {
  cat <<USAGE
usage: $0 (-a ADDRESS | -S) [-e EXPOSURE_US] [-G GAIN_DB] [-p PACKET_SIZE] [-f FPS] [-W WIDTH] [-H HEIGHT]
          [-n FRAMES] [-g BATCH_GRAINS] [-o REPORT] [-r RAW.mkv] [-l LINE_WIDTH] VIDEO
  VIDEO            annotated video: NAME.webm (VP8, gst-plugins-good) or NAME.mp4 (H.264, needs
                   x264enc from gstreamer1.0-plugins-ugly)
  -a ADDRESS       measure the GigE Vision camera at this IPv4 address (aravissrc, Mono8)
  -S               measure the simulated chute instead (ricesimsrc), to try it without a camera
  -e -G -p         camera exposure (us), gain (dB), packet size (bytes), as in measure-camera.sh
  -f FPS           frame rate (default 20)
  -W WIDTH -H HEIGHT  frame size (default 1360 x 1024)
  -n FRAMES        stop after this many frames (default: camera until Ctrl-C, simulator 200)
  -g BATCH_GRAINS  kernels per batch (default 25000)
  -o REPORT        batch report file (default /dev/stdout)
  -r RAW.mkv       also record the raw Mono8 frames losslessly (Matroska)
  -l LINE_WIDTH    outline and length-line width in pixels (default 2)
From a camera the video branch drops frames rather than hold up the
measurement when the encoder falls behind; from the simulator it drops none.
Ctrl-C stops cleanly (the files are finalised, the partial batch is written).
Environment: the scale, set once: PIXELS_PER_MM (default 12) or CALIBRATION_FILE (a file from
calibrate.sh: calibrated lengths), passed to ricecalib; HEAD_LENGTH_MM (6.6), RICE_BUILD (./build).
USAGE
}
set -euo pipefail
address="" sim=0 exposure="" gain="" packet="" fps=20 width=1360 height=1024 frames="" batch=25000
report=/dev/stdout raw="" line_width=2
while getopts "a:Se:G:p:f:W:H:n:g:o:r:l:h" opt; do
  case $opt in
    a) address=$OPTARG ;; S) sim=1 ;; e) exposure=$OPTARG ;; G) gain=$OPTARG ;; p) packet=$OPTARG ;;
    f) fps=$OPTARG ;; W) width=$OPTARG ;; H) height=$OPTARG ;; n) frames=$OPTARG ;; g) batch=$OPTARG ;;
    o) report=$OPTARG ;; r) raw=$OPTARG ;; l) line_width=$OPTARG ;;
    h) usage; exit 0 ;; *) usage >&2; exit 2 ;;
  esac
done
shift $((OPTIND - 1))
[ $# -eq 1 ] || { usage >&2; exit 2; }
video=$1
if [ -n "$address" ] && [ $sim -eq 1 ]; then echo "$0: -a and -S exclude each other" >&2; exit 2; fi
if [ -z "$address" ] && [ $sim -eq 0 ]; then echo "$0: say where the frames come from: -a ADDRESS or -S" >&2; exit 2; fi
. "$(dirname "$0")/_common.sh"
case $video in
  *.webm) encoder="vp8enc deadline=1 cpu-used=8 threads=2 target-bitrate=6000000 keyframe-max-dist=40 ! webmmux" ;;
  *.mp4)
    if ! gst-inspect-1.0 x264enc >/dev/null 2>&1; then
      echo "$0: $video needs x264enc: apt-get install gstreamer1.0-plugins-ugly, or record NAME.webm" >&2
      exit 1
    fi
    encoder="x264enc tune=zerolatency speed-preset=veryfast ! video/x-h264,profile=high ! h264parse ! mp4mux" ;;
  *) echo "$0: VIDEO must end in .webm or .mp4, not '$video'" >&2; exit 2 ;;
esac
if [ -n "$address" ]; then
  src=$(rice_camera_source "$address" "$exposure" "$gain" "$packet" "$frames") || exit 2
  # Measurement first: a slow encoder loses video frames, never measured ones.
  video_queue="queue leaky=downstream max-size-buffers=20 max-size-bytes=0 max-size-time=0"
else
  src="ricesimsrc num-buffers=${frames:-200} width=$width height=$height framerate=$fps/1 pixels-per-mm=${PIXELS_PER_MM:-12}"
  video_queue="queue max-size-buffers=20 max-size-bytes=0 max-size-time=0"
fi
caps="video/x-raw,format=GRAY8,width=$width,height=$height,framerate=$fps/1"
chain=$(rice_chain "$report" "" "$batch")
raw_branch=""
[ -n "$raw" ] && raw_branch="t. ! queue max-size-buffers=20 max-size-bytes=0 max-size-time=0 ! matroskamux ! filesink location=$raw"
# shellcheck disable=SC2086
exec gst-launch-1.0 -q -e $src ! "$caps" ! $chain ! tee name=t \
  t. ! queue ! fakesink sync=false \
  t. ! $video_queue ! riceoverlay line-width="$line_width" ! videoconvert ! video/x-raw,format=I420 ! $encoder \
  ! filesink location="$video" $raw_branch
