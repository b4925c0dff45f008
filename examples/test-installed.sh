#!/usr/bin/env bash
# Installs this build into a scratch folder (meson install --destdir), then
# compiles and runs the two examples against the installed headers and
# pkg-config files only, as an appliance's build would.
# usage: test-installed.sh BUILD_DIR SOURCE_DIR PREFIX LIBDIR SYSTEM_PLUGIN_DIR
set -euo pipefail
build=$1 source=$2 prefix=$3 libdir=$4 system_plugins=$5
dest=$(mktemp -d /tmp/rice-install-XXXXXX)
trap 'rm -rf "$dest"' EXIT
meson install -C "$build" --destdir "$dest" --no-rebuild --quiet >/dev/null
root="$dest$prefix"
pcdir="$root/$libdir/pkgconfig"
for pc in rice.pc gstreamer-rice-1.0.pc; do
  [ -f "$pcdir/$pc" ] || { echo "FAIL: $pc was not installed in $pcdir" >&2; exit 1; }
  # Relocate the prefix to the scratch folder, as unpacking a package elsewhere would.
  sed -i "s|^prefix=.*|prefix=$root|" "$pcdir/$pc"
done
export PKG_CONFIG_PATH="$pcdir"

# (a) C, the installed meta header only, strict warnings.
cc -std=c11 -Wall -Wextra -Werror -o "$dest/read-metadata" "$source/examples/read-metadata.c" \
  $(pkg-config --cflags --libs gstreamer-rice-1.0 gstreamer-video-1.0)
# (b) C++, the installed library, no GStreamer.
c++ -std=c++17 -Wall -Wextra -Werror -o "$dest/measure-frames" "$source/examples/measure-frames.cpp" \
  $(pkg-config --cflags --libs rice)
if ldd "$dest/measure-frames" | grep -q gstreamer; then
  echo "FAIL: measure-frames links GStreamer" >&2; exit 1
fi

export LD_LIBRARY_PATH="$root/$libdir"
# The installed plugin only (and the system's stock elements).
export GST_PLUGIN_SYSTEM_PATH_1_0="$system_plugins"
export GST_PLUGIN_PATH_1_0="$(pkg-config --variable=pluginsdir gstreamer-rice-1.0)"
export GST_REGISTRY_1_0="$dest/registry.bin"
"$dest/read-metadata"
out=$("$dest/measure-frames" 100)
echo "$out"
# The library alone measures within a point of the simulator's truth.
measured=$(echo "$out" | sed -n 's/^broken % by count: \([0-9.]*\).*/\1/p')
truth=$(echo "$out" | sed -n 's/^truth: \([0-9.]*\).*/\1/p')
awk -v m="$measured" -v t="$truth" 'BEGIN { d = m - t; if (d < 0) d = -d; if (m == "" || t == "" || d > 1.0) exit 1 }' \
  || { echo "FAIL: measured $measured % vs truth $truth %" >&2; exit 1; }
echo "PASS"
