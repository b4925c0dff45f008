# Sourced by the pipeline scripts. Uses this checkout's build of the plugin
# when there is one (RICE_BUILD, default ./build), else the installed plugin.
_rice_root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
_rice_build="${RICE_BUILD:-$_rice_root/build}"
if [ -f "$_rice_build/gst/libgstrice.so" ]; then
  export GST_PLUGIN_PATH_1_0="$_rice_build/gst${GST_PLUGIN_PATH_1_0:+:$GST_PLUGIN_PATH_1_0}"
fi
# Checked here, not in rice_chain: that runs in a command substitution.
if [ -n "${CALIBRATION_FILE:-}" ] && [ ! -f "$CALIBRATION_FILE" ]; then
  echo "$0: CALIBRATION_FILE: no such file: $CALIBRATION_FILE (write one with pipelines/calibrate.sh)" >&2
  exit 1
fi
if [ -n "${CALIBRATION_FILE:-}" ] && [ -n "${PIXELS_PER_MM:-}" ]; then
  echo "$0: set PIXELS_PER_MM or CALIBRATION_FILE, not both (the file holds its own scale)" >&2
  exit 2
fi
# The scale is set once, by ricecalib at the head of the chain, and every
# element after it reads it from the frame: PIXELS_PER_MM (default 12) as a
# uniform scale, or CALIBRATION_FILE (written by calibrate.sh) for calibrated
# millimetres.
rice_calib() {
  if [ -n "${CALIBRATION_FILE:-}" ]; then
    echo "ricecalib calibration-file=$CALIBRATION_FILE"
  else
    echo "ricecalib pixels-per-mm=${PIXELS_PER_MM:-12}"
  fi
}
# The measuring chain after the source; REPORT and GRAINS name the outputs.
# ricehealth checks the rig (light, focus, dirt, feed, dropped frames) and
# ricebatch adds its figures to every batch line (docs/health.md).
rice_chain() {
  local report="$1" grains="$2" batch="$3"
  local chain="$(rice_calib) ! ricesegment ! ricesingles ! ricelength ! riceclassify head-length-mm=${HEAD_LENGTH_MM:-6.6} ! ricehealth ! ricebatch batch-grains=$batch report-location=$report"
  [ -n "$grains" ] && chain="$chain grains-location=$grains"
  echo "$chain"
}
# The formats the chain measures: GRAY8 (Mono8 cameras) and GRAY16_LE (what
# aravissrc gives Mono10, Mono12 and Mono16 cameras alike). Exits 2 otherwise.
rice_check_gray_format() {
  case "$1" in
    GRAY8|GRAY16_LE) ;;
    *) echo "$0: -F must be GRAY8 or GRAY16_LE, the formats the chain measures (got '$1')" >&2; exit 2 ;;
  esac
}
# The camera source: aravissrc opened by its IPv4 address (a name makes Aravis
# broadcast a discovery) and named after it, so that its errors name the
# camera. Empty settings are left to the camera. Exits 2 on a bad address.
rice_camera_source() {
  local address="$1" exposure="$2" gain="$3" packet="$4" frames="$5"
  if ! [[ $address =~ ^[0-9]{1,3}\.[0-9]{1,3}\.[0-9]{1,3}\.[0-9]{1,3}$ ]]; then
    echo "$0: '$address' is not an IPv4 address (open the camera by address: a name makes Aravis broadcast)" >&2
    exit 2
  fi
  local src="aravissrc name=camera-$address camera-name=$address"
  [ -n "$exposure" ] && src="$src exposure=$exposure"
  [ -n "$gain" ] && src="$src gain=$gain"
  [ -n "$packet" ] && src="$src packet-size=$packet"
  [ -n "$frames" ] && src="$src num-buffers=$frames"
  echo "$src"
}
