#!/usr/bin/env bash
# make soak: the endurance run (docs/endurance.md). Runs rice-soak for FRAMES
# frames (default 1,000,000) with this build's plugin only; extra arguments go
# to rice-soak (--width, --height, --dir, --keep, ...: rice-soak --help).
# usage: scripts/soak.sh [BUILD [FRAMES [RICE-SOAK OPTION...]]]
set -euo pipefail
cd "$(dirname "$0")/.."
build="${1:-build}"
frames="${2:-1000000}"
shift 2 2>/dev/null || shift $#
exe="$build/tests/soak/rice-soak"
[ -x "$exe" ] || { echo "soak: $exe not built" >&2; exit 1; }
build_abs="$(cd "$build" && pwd)"
export GST_PLUGIN_SYSTEM_PATH_1_0=
export GST_PLUGIN_PATH_1_0="$build_abs/gst:$(pkg-config --variable=pluginsdir gstreamer-1.0)"
export GST_REGISTRY_1_0="$build_abs/soak.registry"
exec "$exe" --frames "$frames" "$@"
