#!/usr/bin/env bash
# Installs the Debian 12 packages the project needs, only those missing.
# Used by `make demo`, `make test` and CI (.ci/run -> make test).
set -euo pipefail

packages=(
  build-essential pkg-config meson ninja-build
  libgstreamer1.0-dev libgstreamer-plugins-base1.0-dev
  gstreamer1.0-tools gstreamer1.0-plugins-base gstreamer1.0-plugins-good
  libopencv-dev
  libeigen3-dev
  libgtest-dev libgmock-dev libbenchmark-dev
  # GigE Vision cameras: aravissrc is in libaravis-0.8-0 (the
  # GStreamer plugin); pkg-config aravis-0.8 also needs libusb-1.0-0-dev.
  libaravis-0.8-0 libaravis-dev libusb-1.0-0-dev
  # The mill: results to an MQTT broker (the tests start their own
  # mosquitto on a free loopback port), the dashboard's HTTP server
  # (libsoup 3), its browser test (headless Chromium) and TLS test CA
  # (openssl).
  mosquitto mosquitto-clients libmosquitto-dev libsoup-3.0-dev
  # rice-dashboard reads the broker's JSON with json-glib.
  libjson-glib-dev
  chromium openssl
  # Hostile files: libFuzzer targets with AddressSanitizer and UBSan.
  clang-14 libfuzzer-14-dev
)

missing=()
for p in "${packages[@]}"; do
  if ! dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed"; then
    missing+=("$p")
  fi
done

if [ ${#missing[@]} -eq 0 ]; then
  exit 0
fi

echo "install-deps: installing missing Debian packages: ${missing[*]}" >&2
SUDO=""
if [ "$(id -u)" -ne 0 ]; then
  SUDO="sudo"
fi
export DEBIAN_FRONTEND=noninteractive
$SUDO apt-get update -qq
$SUDO apt-get install -y -qq --no-install-recommends "${missing[@]}"
