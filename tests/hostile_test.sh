#!/usr/bin/env bash
# Issue 18's hostile-input suite (tests/hostile/cases.txt, one case a line, run by
# tests/hostile/run_cases.sh on one small synthetic trial): every command given truncated,
# zero-byte, wrong-type, NaN/inf/huge input, CSV dialects and wrong columns, missing files and
# foreign databases exits 2 with a message naming the file/field and the fix, and writes nothing.
# The race and kill cases are in reliability_test.sh (scripts/validate_reliability.sh repeats them).
set -uo pipefail
exec bash "$(dirname "$0")/hostile/run_cases.sh" "$1"
