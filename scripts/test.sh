#!/usr/bin/env bash
# Builds skjump from scratch in build-test/ and runs every test (unit, end-to-end, GUI under
# Xvfb, report in headless Chromium) with ctest; then the unit tests and the fast end-to-end
# tests under AddressSanitizer and UBSan, and a bounded run of each input parser's fuzzer
# (scripts/sanitize-and-fuzz.sh). Each phase prints its time (CI must stay under 45 minutes).
set -euo pipefail
cd "$(dirname "$0")/.."
start=$SECONDS
phase() { echo "test.sh: $1 took $((SECONDS - start)) s"; start=$SECONDS; }
cmake -S . -B build-test -G Ninja -DCMAKE_BUILD_TYPE=Release >/dev/null
cmake --build build-test --parallel "$(nproc)"
phase "Release build"
(cd build-test && ctest --output-on-failure --parallel "$(nproc)" --timeout 900)
phase "ctest"
bash scripts/sanitize-and-fuzz.sh unit
phase "sanitizer build and tests"
bash scripts/sanitize-and-fuzz.sh fuzz
phase "fuzzing"
