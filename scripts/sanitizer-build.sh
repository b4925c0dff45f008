#!/usr/bin/env bash
# Sets up the sanitizer build (once): clang 14 with AddressSanitizer, UBSan
# and libFuzzer's coverage, the library, its fuzz targets and its tests only
# (-Dfuzz=true, off by default). Used by scripts/fuzz.sh and make sanitize.
# usage: scripts/sanitizer-build.sh [BUILD]
set -euo pipefail
cd "$(dirname "$0")/.."
build="${1:-build-fuzz}"
[ -f "$build/build.ninja" ] && exit 0
CC=clang-14 CXX=clang++-14 meson setup "$build" -Dfuzz=true -Db_sanitize=address,undefined -Db_lundef=false \
  -Dbuildtype=debugoptimized -Db_ndebug=false > "$build.setup.log" 2>&1 ||
  { cat "$build.setup.log" >&2; exit 1; }
