#!/bin/sh
# Plays each rig fault of ricesimsrc through ricehealth and prints when its
# conditions start and end (frames), or counts the conditions raised on a
# clean run: the figures of docs/health.md.
#   scripts/health-faults.sh faults [FRAMES=1200 START=400 END=800]
#   scripts/health-faults.sh clean FRAMES [SEED]
# Needs GST_PLUGIN_PATH_1_0 to reach the build's plugin (README, "Run").
set -eu
WIDTH=${WIDTH:-320}
HEIGHT=${HEIGHT:-240}
chain() {  # $1: ricesimsrc settings
  gst-launch-1.0 -m ricesimsrc $1 width=$WIDTH height=$HEIGHT ! ricecalib pixels-per-mm=12 ! ricesegment ! \
    ricesingles ! ricehealth ! fakesink 2>&1 |
    sed -n 's/.*rice-warning, code=(string)\([a-z_]*\), state=(string)\([a-z]*\),.*frame=(guint64)\([0-9]*\).*/\1 \2 \3/p'
}
case "${1:-faults}" in
  faults)
    FRAMES=${FRAMES:-1200}; START=${START:-400}; END=${END:-800}
    for f in glass-dirt defocus dim-light dense-feed stopped-feed dropped-frames; do
      echo "== $f (frames $START to $END of $FRAMES)"
      chain "num-buffers=$FRAMES fault=$f fault-start-frame=$START fault-end-frame=$END seed=${SEED:-1}"
    done ;;
  clean)
    FRAMES=${2:?frames}; SEED=${3:-1}
    echo "== clean, $FRAMES frames, seed $SEED: the conditions raised, then how many started"
    chain "num-buffers=$FRAMES seed=$SEED" | grep started | tee /dev/stderr | wc -l ;;
  *) echo "usage: $0 faults | clean FRAMES [SEED]" >&2; exit 2 ;;
esac
