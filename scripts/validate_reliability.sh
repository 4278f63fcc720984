#!/usr/bin/env bash
# Issue 18's repeat check (not CI): the race and kill cases of tests/reliability_test.sh (two
# analyze/overlay/db add runs to one target, a file created during a run, SIGTERM/SIGHUP and
# kill -9 mid-run then a rerun) run N times (default 20); every run must pass all its checks.
# CI runs them once (e2e.reliability). Usage: bash scripts/validate_reliability.sh [N] [SKJUMP]
set -uo pipefail
cd "$(dirname "$0")/.."
runs="${1:-20}"
skjump="${2:-$PWD/build/apps/skjump}"
export SKJUMP_DATA="$PWD/data" SKJUMP_SOURCE_DIR="$PWD"
failed=0
for i in $(seq "$runs"); do
  start=$SECONDS
  if out=$(bash tests/reliability_test.sh "$skjump" 2>&1); then
    echo "run $i: $(tail -1 <<<"$out") ($((SECONDS - start)) s)"
  else
    failed=$((failed + 1))
    echo "run $i FAILED ($((SECONDS - start)) s):"; grep FAIL <<<"$out"
  fi
done
echo "validate_reliability: $((runs - failed)) of $runs runs passed every race and kill check"
[[ $failed == 0 ]]
