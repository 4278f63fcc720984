#!/usr/bin/env bash
# End-to-end test of `skjump aero`: the printed thesis tables load, evaluate, and FAIL the
# integrity check with the Fig. 37 figures; bad postures are refused with exit code 2.
set -u
SKJUMP="$1"
TMP=$(mktemp -d)
trap 'rm -rf "$TMP"' EXIT
fail() { echo "FAIL: $*"; exit 1; }

"$SKJUMP" aero --help > /dev/null || fail "aero --help"

# --check must fail (non-zero) and show the figures.
"$SKJUMP" aero --model thesis-printed --check > "$TMP/check.txt" 2> "$TMP/check.err"
rc=$?
[ $rc -eq 2 ] || fail "--check of thesis-printed exited $rc, expected 2"
grep -q "FAILED" "$TMP/check.txt" || fail "no FAILED in the check output"
grep -q "negative_drag" "$TMP/check.txt" || fail "negative drag not reported"
grep -q "drag_falls_with_alpha" "$TMP/check.txt" || fail "falling drag not reported"
grep -Eq "^ +10\.0 +-0\.0099 +-0\.1480" "$TMP/check.txt" || { cat "$TMP/check.txt"; fail "Fig. 37 row alpha 10 (S_D -0.148) missing"; }
grep -q "integrity check" "$TMP/check.err" || fail "no error message on stderr"

"$SKJUMP" aero --model thesis-printed --check --json > "$TMP/check.json" 2> /dev/null
[ $? -eq 2 ] || fail "--check --json exit code"
/usr/bin/python3 - "$TMP/check.json" <<'PY' || fail "check JSON"
import json, sys
d = json.load(open(sys.argv[1]))
assert d["terms"] == {"S_L": 1800, "S_D": 1800, "Q_M": 1800}, d["terms"]
assert d["integrity"]["passed"] is False
row = [r for r in d["integrity"]["figure37"] if r["alpha"] == 10][0]
assert abs(row["S_D"] + 0.148) < 0.001, row
crit = {c["id"]: c for c in d["integrity"]["criteria"]}
assert not crit["negative_drag"]["passed"] and crit["negative_drag"]["worst_typical"], crit["negative_drag"]
PY

# Evaluating the failing model is refused unless forced.
"$SKJUMP" aero --model thesis-printed --alpha 10 --theta 75 --sigma 70 --lambda 0 --phi 170 > /dev/null 2> "$TMP/refused.err"
[ $? -eq 2 ] || fail "failing model evaluated without --force"
grep -q -- "--force" "$TMP/refused.err" || fail "refusal does not mention --force"
"$SKJUMP" aero --model thesis-printed --alpha 10 --theta 75 --sigma 70 --lambda 0 --phi 170 --force --gradient --json > "$TMP/eval.json" 2> /dev/null \
  || fail "forced evaluation"
/usr/bin/python3 - "$TMP/eval.json" <<'PY' || fail "evaluation JSON"
import json, sys
d = json.load(open(sys.argv[1]))
assert abs(d["S_D"] - (-0.14800160534534496)) < 1e-9, d["S_D"]
assert abs(d["S_L"] - (-0.009927633939751717)) < 1e-9, d["S_L"]
assert abs(d["Q_M"] - 185.39491700426896) < 1e-7, d["Q_M"]
assert "dS_D_dalpha" in d["partials_per_deg"]
PY

# Outside the domain: exit 2 with a clear message.
"$SKJUMP" aero --model thesis-printed --alpha 75 --theta 50 --sigma 30 --lambda 5 --phi 170 --force > /dev/null 2> "$TMP/domain.err"
[ $? -eq 2 ] || fail "alpha 75 not refused with exit 2"
grep -q "alpha 75 deg is outside the model's range -5..60 deg" "$TMP/domain.err" || { cat "$TMP/domain.err"; fail "domain message"; }

# Incomplete posture and unknown model.
"$SKJUMP" aero --model thesis-printed --alpha 10 --force > /dev/null 2>&1
[ $? -eq 2 ] || fail "incomplete posture"
"$SKJUMP" aero --model no-such-model --check > /dev/null 2> "$TMP/unknown.err"
[ $? -eq 2 ] || fail "unknown model"
grep -q "thesis-printed" "$TMP/unknown.err" || fail "unknown model does not list the available ones"

# Batch evaluation writes a CSV and refuses to overwrite it.
printf 'alpha,theta,sigma,lambda,phi\n10,75,70,0,170\n45,75,70,0,170\n' > "$TMP/postures.csv"
"$SKJUMP" aero --model thesis-printed --postures "$TMP/postures.csv" --out "$TMP/values.csv" --force 2> /dev/null || fail "batch"
[ "$(wc -l < "$TMP/values.csv")" -eq 3 ] || fail "batch rows"
"$SKJUMP" aero --coefficients "$SKJUMP_SOURCE_DIR/data/aero" --postures "$TMP/postures.csv" --out "$TMP/values.csv" > /dev/null 2>&1
[ $? -eq 2 ] || fail "--coefficients with a failing model (and existing --out) not refused"
echo "flight_aero_test: all checks passed"
