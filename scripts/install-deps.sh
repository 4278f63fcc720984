#!/usr/bin/env bash
# Installs every build, test and run-time dependency of skjump: Debian packages, and the
# report's plotting libraries from the npm registry (into third_party/node_modules).
set -euo pipefail
export DEBIAN_FRONTEND=noninteractive
SUDO=""
[ "$(id -u)" -eq 0 ] || SUDO="sudo"
$SUDO apt-get update -qq
$SUDO apt-get install -y -qq --no-install-recommends \
  build-essential cmake ninja-build pkg-config git ca-certificates \
  libopencv-dev libapriltag-dev libeigen3-dev libceres-dev \
  libcli11-dev nlohmann-json3-dev libboost-dev libsqlite3-dev libxlsxwriter-dev \
  libgtest-dev libgmock-dev libbenchmark-dev \
  ffmpeg python3 python3-numpy python3-scipy python3-jsonschema python3-opencv \
  xvfb xdotool x11-utils chromium jq \
  clang libclang-rt-dev >/dev/null  # the sanitizer build and the libFuzzer targets (scripts/sanitize-and-fuzz.sh)
# The plotting libraries that HTML reports inline (versions pinned in third_party/package-lock.json).
if ! command -v npm >/dev/null; then
  $SUDO apt-get install -y -qq --no-install-recommends nodejs npm >/dev/null
fi
(cd "$(dirname "$0")/../third_party" && npm ci --no-audit --no-fund --silent)
