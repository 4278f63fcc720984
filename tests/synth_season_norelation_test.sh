#!/usr/bin/env bash
# The pipeline does not invent the study's finding: a season with the relation switched off
# (`skjump synth --season 12 --jumps 1 --relation off`: delta_tau and delta_kappa as spread as
# with it, but without a linear trend on epsilon_0m in the season) through `analyze --db` and
# `study` gives |r(epsilon_0m, delta_tau)| and |r(epsilon_0m, delta_kappa)| below 0.3.
# 960x540 without motion blur, to keep the test short.
set -euo pipefail
SKJUMP=$1
SRC="${SKJUMP_SOURCE_DIR:-$(cd "$(dirname "$0")/.." && pwd)}"
PY=/usr/bin/python3
TMP=$(mktemp -d)
trap 'rm -rf "$TMP"' EXIT
fail() { echo "FAIL: $*" >&2; exit 1; }

"$SKJUMP" synth --season 12 --jumps 1 --relation off --seed 5 --width 960 --height 540 --blur off --out "$TMP/season" \
  --json > "$TMP/synth.json" 2> "$TMP/synth.err" || fail "synth --season --relation off: $(cat "$TMP/synth.err")"
$PY - "$TMP/synth.json" <<'PYEOF'
import json, sys
s = json.load(open(sys.argv[1]))
assert s["trials"] == 12, s
for line in ["epsilon_0m_vs_delta_tau", "epsilon_0m_vs_delta_kappa"]:
    assert abs(s[line]["r"]) < 0.1, s[line]  # the truth: no trend (jump-to-jump noise only)
    print("truth", line, "r %+.3f" % s[line]["r"])
PYEOF
DB="$TMP/season.db"
for T in "$TMP"/season/S*_j*/; do
  "$SKJUMP" analyze "$T/trial.json" --out "$T/results" --db "$DB" --no-overlay --no-report --quiet > /dev/null 2> "$TMP/err" \
    || fail "analyze $T: $(cat "$TMP/err")"
done
"$SKJUMP" study --db "$DB" --out "$TMP/study" > /dev/null || fail "study"
$PY "$SRC/tests/data/study/check_season_truth.py" "$TMP/season/season.json" "$TMP/study" --relation off || fail "relation off"
# The relation's parameters as given (a small, quick season: only season.json is checked).
"$SKJUMP" synth --season 4 --jumps 1 --relation-tau-slope 0.8 --relation-tau-r 0.95 --relation-kappa-slope -0.3 \
  --relation-kappa-r -0.5 --width 320 --height 180 --blur off --out "$TMP/custom" > /dev/null 2>&1 || fail "synth --relation-*"
$PY - "$TMP/custom/season.json" <<'PYEOF'
import json, sys
rel = json.load(open(sys.argv[1]))["population"]["relation"]
assert (rel["tau_slope"], rel["tau_r"], rel["kappa_slope"], rel["kappa_r"]) == (0.8, 0.95, -0.3, -0.5), rel
PYEOF
echo PASS
