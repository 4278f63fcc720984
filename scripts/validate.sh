#!/usr/bin/env bash
# The tracking validation on randomised scenes (synth/README.md "Validation harness"): builds
# bench/validate_tracking and runs it. Not part of CI (ctest -R validate.ci runs a small subset).
#   scripts/validate.sh [--scenes 30] [--jobs N] [--out validation] [--max-width W] [--max-fps F] ...
set -euo pipefail
cd "$(dirname "$0")/.."
cmake -S . -B build -G Ninja -DCMAKE_BUILD_TYPE=Release >/dev/null
cmake --build build --parallel "$(nproc)" --target validate_tracking
exec build/bench/validate_tracking "$@"
