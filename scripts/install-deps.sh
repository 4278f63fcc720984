#!/usr/bin/env bash
# Installs every build, test and run-time dependency of skjump from Debian's archive.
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
  ffmpeg python3 python3-numpy python3-scipy \
  xvfb xdotool x11-utils chromium >/dev/null
