#!/usr/bin/env bash
# Issue 18's CI step (called by scripts/test.sh): one clang build in build-sanitize/ with
# AddressSanitizer + UndefinedBehaviorSanitizer (-DSKJUMP_SANITIZE=address,undefined) and the
# libFuzzer targets (-DSKJUMP_FUZZ=ON); then
#  1. every unit test (the *_tests executables) and the fast end-to-end scripts (the skjump
#     binary built with the sanitizers; $sanitized_e2e below) under the sanitizers;
#  2. each parser's fuzzer for FUZZ_SECONDS (default 40; the CI time budget, scripts/test.sh) on a copy of its committed corpus
#     tests/fuzz/corpus/<target>/, two targets at a time (the 2 cores of CI). A sanitizer report,
#     a crash or a non-InputError exception fails the step; the input that did it is kept in
#     build-sanitize/fuzz-artifacts/.
# Usage: bash scripts/sanitize-and-fuzz.sh [unit|fuzz|all]   (default all)
set -euo pipefail
cd "$(dirname "$0")/.."
what="${1:-all}"
fuzz_seconds="${FUZZ_SECONDS:-40}"
fuzz_jobs="${FUZZ_JOBS:-2}"
build=build-sanitize
jobs="$(nproc)"

unit_targets=$(ls ./*/*_test.cpp | cut -d/ -f2 | sort -u | sed 's/$/_tests/' | tr '\n' ' ')
fuzz_targets=$(ls tests/fuzz/fuzz_*.cpp | xargs -n1 basename | sed 's/\.cpp$//' | tr '\n' ' ')
# End-to-end scripts that run without synthesising a video (seconds in Release, a minute or less
# under the sanitizers): every command's option and file checks, CSV and JSON readers, the db.
sanitized_e2e='^e2e\.(cli_help|flight_aero|force_cli|kinematics_cli|study_db_errors|track_bad_input)_test$'

# -O1 -g1: sanitizer reports with line numbers at a fraction of a debug build's size.
# -DSKJUMP_WERROR=OFF: the Release build (gcc) has warnings as errors; clang 14's warnings in the
# test code have not all been checked yet (the libraries and apps/ have none).
CC=clang CXX=clang++ cmake -S . -B "$build" -G Ninja -DCMAKE_BUILD_TYPE=Debug \
  -DCMAKE_C_FLAGS_DEBUG="-O1 -g1" -DCMAKE_CXX_FLAGS_DEBUG="-O1 -g1" \
  -DSKJUMP_SANITIZE=address,undefined -DSKJUMP_FUZZ=ON -DSKJUMP_BUILD_BENCH=OFF -DSKJUMP_WERROR=OFF >/dev/null

export ASAN_OPTIONS="detect_leaks=0:abort_on_error=1:strict_string_checks=1:detect_stack_use_after_return=1"
export UBSAN_OPTIONS="print_stacktrace=1:halt_on_error=1"
export SKJUMP_DATA="$PWD/data"

if [[ "$what" == unit || "$what" == all ]]; then
  start=$SECONDS
  # shellcheck disable=SC2086
  cmake --build "$build" --parallel "$jobs" --target $unit_targets skjump
  echo "sanitize: unit tests and skjump built in $((SECONDS - start)) s"
  start=$SECONDS
  # Left out: the end-to-end scripts, and the markerless tracking tests that take 20-110 s each
  # under the sanitizers (ten times their Release time); the same tracker and limb-model code
  # runs under the sanitizers in the remaining LandmarkTracker, LimbModel and LimbSeeds tests.
  slow='^(e2e|validate)\.|^LimbSeeds\.TrackingFromPerturbedSeeds|^LimbModelFit\.TracksAClip|^FindSeedFrame\.(EveryFrame|NoMarkers|FindsAFrame|SkipsCluttered|SetsTheStatic)|^LandmarkTracker\.(LimbsOnly|WithoutMarkers|SeedOffBody)'
  (cd "$build" && ctest --output-on-failure --parallel "$jobs" --timeout 600 -E "$slow")
  echo "sanitize: unit tests ran in $((SECONDS - start)) s"
  start=$SECONDS
  (cd "$build" && ctest --output-on-failure --parallel "$jobs" --timeout 600 -R "$sanitized_e2e")
  echo "sanitize: fast end-to-end tests ran in $((SECONDS - start)) s"
fi

if [[ "$what" == fuzz || "$what" == all ]]; then
  start=$SECONDS
  # shellcheck disable=SC2086
  cmake --build "$build" --parallel "$jobs" --target $fuzz_targets
  echo "fuzz: targets built in $((SECONDS - start)) s"
  mkdir -p "$build/fuzz-artifacts"
  fuzz_one() {  # TARGET: its run on a fresh copy of the corpus; the log kept
    local target="$1" corpus="$build/fuzz-corpus/$1"
    rm -rf "$corpus" && mkdir -p "$corpus"
    cp tests/fuzz/corpus/"$target"/* "$corpus"/
    "$build/tests/fuzz/$target" "$corpus" -max_total_time="$fuzz_seconds" -timeout=10 -rss_limit_mb=2048 \
      -max_len=8192 -print_final_stats=1 -artifact_prefix="$build/fuzz-artifacts/$target-" 2>"$build/fuzz-$target.log"
  }
  start=$SECONDS
  # shellcheck disable=SC2086
  set -- $fuzz_targets
  while (($#)); do  # fuzz_jobs targets at a time
    batch=("${@:1:$fuzz_jobs}"); shift "${#batch[@]}"
    pids=()
    for target in "${batch[@]}"; do echo "fuzz: $target for $fuzz_seconds s"; fuzz_one "$target" & pids+=($!); done
    for k in "${!batch[@]}"; do
      target="${batch[$k]}"
      wait "${pids[$k]}" ||
        { tail -60 "$build/fuzz-$target.log"; echo "fuzz: $target failed (input in $build/fuzz-artifacts/)"; exit 1; }
      echo "fuzz: $target $(grep -E "stat::number_of_executed_units|stat::peak_rss_mb" "$build/fuzz-$target.log" | tr '\n' ' ')"
    done
  done
  echo "fuzz: all targets ran in $((SECONDS - start)) s"
fi
