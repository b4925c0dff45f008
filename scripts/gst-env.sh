# Sourced by the scripts: run GStreamer with this build's plugin first.
# usage: . scripts/gst-env.sh BUILD_DIR
_rice_build="${1:-build}"
_rice_build="$(cd "$_rice_build" && pwd)"
export GST_PLUGIN_PATH_1_0="$_rice_build/gst${GST_PLUGIN_PATH_1_0:+:$GST_PLUGIN_PATH_1_0}"
export PATH="$_rice_build/tools:$PATH"
