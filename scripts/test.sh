#!/usr/bin/env bash
# Builds skjump from scratch in build-test/ and runs every test (unit, end-to-end, GUI under
# Xvfb, report in headless Chromium) with ctest; then the unit tests under AddressSanitizer and
# UBSan, and a bounded run of each input parser's fuzzer (scripts/sanitize-and-fuzz.sh).
set -euo pipefail
cd "$(dirname "$0")/.."
cmake -S . -B build-test -G Ninja -DCMAKE_BUILD_TYPE=Release >/dev/null
cmake --build build-test --parallel "$(nproc)"
cd build-test
ctest --output-on-failure --parallel "$(nproc)" --timeout 900
cd ..
bash scripts/sanitize-and-fuzz.sh all
