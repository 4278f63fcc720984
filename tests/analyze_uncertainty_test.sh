#!/usr/bin/env bash
# skjump analyze --uncertainty (docs/uncertainty.md), the CI subset of
# scripts/validate_uncertainty.sh: one randomised synthetic trial at 640x480 with joint markers
# (scene random, seed 4), its exact synthetic seeds declared as such ("seed_error_px": 0).
#  1. --uncertainty 0, -3 and abc exit 2 naming the option, before anything is written;
#  2. --uncertainty off: results.json's "uncertainty" is null and the point values are those of
#     an analysis with intervals (the propagation does not change them);
#  3. --uncertainty 40: every take-off angle has lo <= value <= hi; the truth lies inside the
#     interval for at least half of them (a single trial cannot measure 95 %), the epsilon half-width is
#     under 1 deg with markers; takeoff_posture.csv and by_distance.csv carry _lo/_hi/_se columns;
#     the console names the largest source; the report has the interval table; schema valid;
#  4. the same seed gives the same intervals (bit-identical results).
set -euo pipefail
skjump="$1"
src="${SKJUMP_SOURCE_DIR:-$(cd "$(dirname "$0")/.." && pwd)}"
export SKJUMP_DATA=${SKJUMP_DATA:-$src/data}
py=/usr/bin/python3
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
fail() { echo "FAIL: $*"; exit 1; }

"$skjump" synth --out "$work/t" --seed 4 --scene random --width 640 --height 480 --markers on >/dev/null 2>&1 || fail "synth"
$py - "$work/t" <<'EOF'
import json, sys
trial = json.load(open(sys.argv[1] + "/trial.json"))
trial["seed_error_px"] = 0.0
json.dump(trial, open(sys.argv[1] + "/trial.json", "w"), indent=2)
EOF

# 1. bad values
for bad in 0 -3 abc; do
  set +e
  out=$("$skjump" analyze "$work/t/trial.json" --out "$work/bad" --uncertainty "$bad" 2>&1)
  rc=$?
  set -e
  [ "$rc" = 2 ] || fail "--uncertainty $bad exited $rc, not 2: $out"
  grep -q -- "--uncertainty" <<<"$out" || fail "--uncertainty $bad: the message does not name the option: $out"
  [ ! -e "$work/bad" ] || fail "--uncertainty $bad wrote $work/bad"
done
grep -q -- "--uncertainty" <<<"$("$skjump" analyze --help)" || fail "--help does not list --uncertainty"

# 2./3./4.
"$skjump" analyze "$work/t/trial.json" --out "$work/off" --no-overlay --no-report --quiet --uncertainty off >/dev/null 2>&1 || fail "analyze --uncertainty off"
"$skjump" analyze "$work/t/trial.json" --out "$work/on" --no-overlay --quiet --uncertainty 40 --uncertainty-seed 9 > "$work/on.txt" 2>&1 || fail "analyze --uncertainty 40: $(tail -3 "$work/on.txt")"
"$skjump" analyze "$work/t/trial.json" --out "$work/again" --no-overlay --no-report --quiet --uncertainty 40 --uncertainty-seed 9 >/dev/null 2>&1 || fail "analyze again"
grep -q "% from " "$work/on.txt" || fail "the console does not name the largest source: $(head -20 "$work/on.txt")"
grep -q "95 % intervals" "$work/on/report.html" || fail "the report has no interval table"
$py "$src/tests/data/analysis/validate_results.py" "$src/data/schema/results.schema.json" "$work/on/results.json" "$work/off/results.json" >/dev/null \
  || fail "results.json does not match the schema"
$py - "$work" <<'EOF' || fail "intervals"
import csv, json, sys
w = sys.argv[1]
off, on, again = (json.load(open(f"{w}/{d}/results.json")) for d in ("off", "on", "again"))
truth = json.load(open(f"{w}/t/truth/takeoff.json"))["takeoff"]
assert off["uncertainty"] is None, "off still has intervals"
assert off["takeoff_posture"] == on["takeoff_posture"], "--uncertainty changed the point values"
assert off["by_distance"] == on["by_distance"] and off["force"]["Fmax1"] == on["force"]["Fmax1"], "point values changed"
assert on["uncertainty"]["quantities"] == again["uncertainty"]["quantities"], "the same seed gave other intervals"
q = on["uncertainty"]["quantities"]
angles = ["epsilon", "theta", "tau", "kappa", "gamma", "alpha", "knee", "hip"]
inside = 0
for a in angles:
    i = q["takeoff_posture." + a]
    assert i["lo"] <= i["value"] <= i["hi"], (a, i)
    assert abs(sum(i["shares"].values()) - 1) < 1e-9, (a, i["shares"])
    inside += i["lo"] <= truth[a] <= i["hi"]
half = (q["takeoff_posture.epsilon"]["hi"] - q["takeoff_posture.epsilon"]["lo"]) / 2
assert half < 1.0, f"epsilon half-width {half:.2f} deg with markers"
# Measured on this trial: 5 of 8 (the intervals are too narrow for tau, theta and the segment
# angles with markers, docs/uncertainty.md); zero-width or misplaced intervals would hold none.
assert inside >= 4, f"the truth inside only {inside} of {len(angles)} take-off angle intervals"
for name, key in (("takeoff_posture.csv", "hip"), ("by_distance.csv", "tau")):
    rows = [r for r in csv.DictReader(open(f"{w}/on/{name}")) if not r["trial"].startswith("#")]  # the units row
    assert all(k in rows[0] for k in (key + "_lo", key + "_hi", key + "_se")), (name, list(rows[0]))
    assert float(rows[0][key + "_lo"]) <= float(rows[0][key]) <= float(rows[0][key + "_hi"]), (name, rows[0])
print(f"truth inside {inside}/{len(angles)} take-off angle intervals; epsilon half-width {half:.2f} deg")
EOF
echo "analyze --uncertainty: OK"
