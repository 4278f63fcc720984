#!/usr/bin/env bash
# A season of individuals (`skjump synth --season 12 --jumps 2`, synth/season.h) through
# `analyze --db` and `study`: the study's Fig. 20 recovered. Against the season's own truth
# (season.json, each trial's exact truth): r(epsilon_0m, delta_tau) and r(epsilon_0m,
# delta_kappa) over the athletes' means within 0.1, the slopes within 15 %, the median split the
# truth's, the per-metre group means within 1 deg (angles) and 0.05 m/s (velocities). The
# trials are 960x540 (58 px/m, about the former default's 53) without motion blur to keep the
# test within its time.
# The report shows the study's values beside ours and renders in Chromium.
set -euo pipefail
SKJUMP=$1
SRC="${SKJUMP_SOURCE_DIR:-$(cd "$(dirname "$0")/.." && pwd)}"
PY=/usr/bin/python3
TMP=$(mktemp -d)
trap 'rm -rf "$TMP"' EXIT
fail() { echo "FAIL: $*" >&2; exit 1; }
expect_usage() {  # message, then synth options
  local message=$1; shift
  set +e; "$SKJUMP" synth --out "$TMP/bad" "$@" > /dev/null 2> "$TMP/err"; local rc=$?; set -e
  [ $rc -eq 2 ] || fail "synth $* exited $rc, expected 2"
  grep -q -- "$message" "$TMP/err" || fail "synth $*: message lacks '$message': $(cat "$TMP/err")"
  [ ! -e "$TMP/bad" ] || fail "synth $* wrote $TMP/bad"
}
expect_usage "needs --season" --jumps 2
expect_usage "does not apply to --season" --season 4 --posture mh
expect_usage "--relation must be on or off" --season 4 --relation maybe
expect_usage "--season must be between 2 and 200" --season 1
expect_usage "--relation-tau-r" --season 4 --relation-tau-r 1.2

"$SKJUMP" synth --season 12 --jumps 2 --seed 3 --width 960 --height 540 --blur off --out "$TMP/season" > "$TMP/synth.out" 2> "$TMP/synth.err" \
  || fail "synth --season: $(cat "$TMP/synth.err")"
grep -q "truth epsilon_0m_vs_delta_tau" "$TMP/synth.out" || fail "synth --season did not print the truth: $(cat "$TMP/synth.out")"
DB="$TMP/season.db"
n=0
for T in "$TMP"/season/S*_j*/; do
  n=$((n + 1))
  "$SKJUMP" analyze "$T/trial.json" --out "$T/results" --db "$DB" --no-overlay --no-report --quiet > /dev/null 2> "$TMP/err" \
    || fail "analyze $T: $(cat "$TMP/err")"
  echo "analysed $n/24: $(basename "$T")"
done
"$SKJUMP" study --db "$DB" --out "$TMP/study" --json > "$TMP/summary.json" || fail "study"
$PY "$SRC/tests/data/study/check_season_truth.py" "$TMP/season/season.json" "$TMP/study" --relation on || fail "season vs truth"
[ -s "$TMP/study/thesis_comparison.csv" ] || fail "no thesis_comparison.csv"
"$SKJUMP" study --db "$DB" --out "$TMP/plain" --thesis-reference none > /dev/null || fail "study --thesis-reference none"
[ ! -e "$TMP/plain/thesis_comparison.csv" ] || fail "--thesis-reference none still wrote the comparison"
set +e; "$SKJUMP" study --db "$DB" --out "$TMP/nothesis" --thesis-reference "$TMP/missing.json" > /dev/null 2> "$TMP/err"; rc=$?; set -e
[ $rc -eq 2 ] && grep -q "missing.json" "$TMP/err" && [ ! -e "$TMP/nothesis" ] || fail "a missing --thesis-reference: exit $rc, $(cat "$TMP/err")"
ARTIFACTS="${SKJUMP_ARTIFACTS:-$(pwd)/artifacts}"
mkdir -p "$ARTIFACTS"
$PY "$SRC/tests/report_check.py" "$TMP/study/report.html" --min-charts 10 --render --data-out "$TMP/report_data.json" \
  --screenshot "$ARTIFACTS/study_season_fig20.png" || fail "study report"
$PY - "$TMP/study/report.html" "$TMP/report_data.json" <<'PYEOF'
import json, re, sys
html = open(sys.argv[1]).read()
page = json.load(open(sys.argv[2]))
# Fig. 20 with the study's r beside ours, and the study's per-metre values beside the groups' curves
for needle in ["Fig. 20a", "Fig. 20b", "thesis r = 0.85", "thesis r = -0.91", "thesis_reference.json"]:
    assert needle in html, needle
print("report: %d charts, the study's values beside ours" % len(page["charts"]))
PYEOF
echo PASS
