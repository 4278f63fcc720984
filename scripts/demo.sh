#!/usr/bin/env bash
# Builds skjump in build/ and runs the demo: a synthetic trial through every stage.
set -euo pipefail
cd "$(dirname "$0")/.."
cmake -S . -B build -G Ninja -DCMAKE_BUILD_TYPE=Release >/dev/null
cmake --build build --parallel "$(nproc)"
./build/apps/skjump demo --out demo --force
