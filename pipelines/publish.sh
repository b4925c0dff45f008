#!/usr/bin/env bash
# Measure the simulated chute and publish every batch line to an MQTT broker
# (ricepublish): what a line of a mill sends to the control room.
usage() {
  cat <<USAGE
usage: $0 [-B BROKER] [-l LINE] [-n FRAMES] [-g BATCH_GRAINS] [-C CREDENTIALS_FILE] [-a CA_FILE] [-S SPOOL] [-o REPORT] [-k]
  -B BROKER            mqtt://host:port or mqtts://host:port (default mqtt://127.0.0.1:1883)
  -l LINE              the production line's name, one topic level (default line-1)
  -n FRAMES            frames to simulate (default: endless, Ctrl-C to stop)
  -g BATCH_GRAINS      kernels per batch (default 2000)
  -C CREDENTIALS_FILE  file with user= and password= lines (default: anonymous)
  -a CA_FILE           the CA that signed the broker's certificate, for mqtts:// (default: the system's CAs)
  -S SPOOL             spool folder kept while the broker is away (default: \$XDG_STATE_HOME/rice/spool/LINE)
  -o REPORT            also write the batch lines to this file (default: none)
  -k                   also publish one line per kernel (.../kernels, QoS 0)
Topics: rice/LINE/batch, rice/LINE/health, rice/LINE/status, rice/LINE/image (docs/mill.md).
Watch them with: mosquitto_sub -h 127.0.0.1 -t 'rice/+/batch' -t 'rice/+/status' -v
Environment: PIXELS_PER_MM (default 12) or CALIBRATION_FILE, HEAD_LENGTH_MM (6.6), RICE_BUILD (./build).
USAGE
}
set -euo pipefail
broker=mqtt://127.0.0.1:1883 line=line-1 frames="" batch=2000 credentials="" ca="" spool="" report="" kernels=false
while getopts "B:l:n:g:C:a:S:o:kh" opt; do
  case $opt in
    B) broker=$OPTARG ;; l) line=$OPTARG ;; n) frames=$OPTARG ;; g) batch=$OPTARG ;; C) credentials=$OPTARG ;;
    a) ca=$OPTARG ;; S) spool=$OPTARG ;; o) report=$OPTARG ;; k) kernels=true ;;
    h) usage; exit 0 ;; *) usage >&2; exit 2 ;;
  esac
done
. "$(dirname "$0")/_common.sh"
src="ricesimsrc is-live=true"
[ -n "$frames" ] && src="$src num-buffers=$frames"
publish="ricepublish broker=$broker line=$line kernels=$kernels"
[ -n "$credentials" ] && publish="$publish credentials-file=$credentials"
[ -n "$ca" ] && publish="$publish ca-file=$ca"
[ -n "$spool" ] && publish="$publish spool-location=$spool"
# shellcheck disable=SC2046
exec gst-launch-1.0 -e $src ! $(rice_chain "${report:-}" "" "$batch") ! $publish ! fakesink
