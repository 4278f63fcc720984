#!/usr/bin/env bash
# Athlete files: `skjump athlete init` writes one with the study's equipment (thesis Table 6,
# data/equipment/thesis_table6.json: 10.5 kg, 72.1 kg in all for the 61.6 kg athlete), refuses an
# existing file without --force and a height or mass outside the human ranges; an athlete file
# without `equipment` is refused by analyze, kinematics and force (exit 2, the file, the field and
# the fix named, nothing written), `"equipment": []` is accepted as a deliberate choice (forces
# then per kg of body alone; results.json's trial.athlete.equipment_declared_empty), and an
# out-of-range mass is refused.
# Usage: tests/athlete_files_test.sh path/to/skjump
set -u
SKJUMP=$(realpath "${1:?usage: athlete_files_test.sh path/to/skjump}")
SRC=${SKJUMP_SOURCE_DIR:-$(cd "$(dirname "$0")/.." && pwd)}
export SKJUMP_DATA=${SKJUMP_DATA:-$SRC/data}
PY=/usr/bin/python3
TMP=$(mktemp -d)
trap 'rm -rf "$TMP"' EXIT
failures=0
fail() { echo "FAIL: $*"; failures=$((failures + 1)); }

# expect_exit2 DESCRIPTION PATTERN command...: exit 2 and PATTERN (grep -E) in stderr.
expect_exit2() {
  local what=$1 pattern=$2; shift 2
  "$@" > "$TMP/out.txt" 2> "$TMP/err.txt"
  local got=$?
  [ "$got" = 2 ] || { fail "$what: exit $got, expected 2"; sed 's/^/    /' "$TMP/err.txt" | head -5; return; }
  grep -Eq -- "$pattern" "$TMP/err.txt" || fail "$what: message lacks '$pattern': $(cat "$TMP/err.txt")"
}

# ---- skjump athlete init ----
"$SKJUMP" athlete --help > /dev/null || fail "athlete --help"
grep -q -- "--body-mass" <<<"$("$SKJUMP" athlete init --help)" || fail "athlete init --help does not list --body-mass"
A="$TMP/kf.json"
"$SKJUMP" athlete init "$A" --name "K.F." --height 1.75 --body-mass 61.6 > "$TMP/init.txt" || fail "athlete init: exit $?"
cat "$TMP/init.txt"
grep -q "10.5 kg equipment" "$TMP/init.txt" || fail "init summary lacks the equipment mass"
$PY - "$A" "$SRC/data/equipment/thesis_table6.json" <<'PYEOF' || fail "the written athlete file"
import json, sys
a, table6 = json.load(open(sys.argv[1])), json.load(open(sys.argv[2]))
assert a["name"] == "K.F." and a["height"] == 1.75 and a["body_mass"] == 61.6, a
assert a["equipment"] == table6["items"], "equipment is not the data file's Table 6 list"
mass = sum(item["mass"] for item in a["equipment"])
# thesis Table 6: 61.6 kg body, 72.1 kg with equipment
assert abs(mass - (72.1 - 61.6)) < 1e-9, mass
assert {i["segment"] for i in a["equipment"]} == {"skis", "foot", "shank", "thigh", "trunk", "head_neck", "arms"}
print(f"athlete file: {len(a['equipment'])} items, {mass:.1f} kg of equipment")
PYEOF
# The file reads back: the segment table's total is body + equipment.
total=$("$SKJUMP" segments --athlete "$A" --json | jq .total_mass)
$PY -c "import sys; sys.exit(0 if abs($total - 72.1) < 1e-9 else 1)" || fail "segments total $total kg, expected 72.1"
sum_before=$(sha256sum "$A")
expect_exit2 "existing file" "kf.json.*--force" "$SKJUMP" athlete init "$A" --name X --height 1.8 --body-mass 70
[ "$(sha256sum "$A")" = "$sum_before" ] || fail "the existing file was changed"
"$SKJUMP" athlete init "$A" --name X --height 1.8 --body-mass 70 --force > /dev/null || fail "--force: exit $?"
[ "$(jq -r .name "$A")" = X ] || fail "--force did not replace the file"
expect_exit2 "height in cm" "--height 175 m is outside the human range 1.2-2.3 m" \
  "$SKJUMP" athlete init "$TMP/cm.json" --name X --height 175 --body-mass 61.6
expect_exit2 "body mass too small" "--body-mass 20 kg is outside the human range 30-150 kg" \
  "$SKJUMP" athlete init "$TMP/light.json" --name X --height 1.75 --body-mass 20
expect_exit2 "no --name" "name" "$SKJUMP" athlete init "$TMP/noname.json" --height 1.75 --body-mass 61.6
for f in cm light noname; do [ -e "$TMP/$f.json" ] && fail "$f.json written"; done

# ---- a synthetic trial with the athlete in separate files ----
S="$TMP/trial"
"$SKJUMP" synth --out "$S" --seed 4 > /dev/null 2> "$TMP/synth.err" || { cat "$TMP/synth.err"; echo "FAIL: synth"; exit 1; }
jq -e '.athlete.equipment | length == 7' "$S/trial.json" > /dev/null || fail "the synthetic trial carries no equipment"
jq '.athlete | del(.equipment) | del(.total_mass)' "$S/trial.json" > "$S/noequipment.json"
jq '.athlete | .equipment = [] | del(.total_mass)' "$S/trial.json" > "$S/bare.json"
jq '.athlete | .body_mass = 250' "$S/trial.json" > "$S/heavy.json"
jq '.athlete = "noequipment.json"' "$S/trial.json" > "$S/trial_noequipment.json"
jq '.athlete = "heavy.json"' "$S/trial.json" > "$S/trial_heavy.json"
t0=$(jq '.sync.frame0_time' "$S/truth/takeoff.json")
kinematics() {  # kinematics OUTDIR ATHLETE
  mkdir -p "$1"
  "$SKJUMP" kinematics "$S/truth/frames.csv" --world --athlete "$2" --t0 "$t0" --photocell-time 0 --out "$1/kinematics.csv"
}
MISSING="noequipment.json:field 'equipment': is missing.*skjump athlete init.*\"equipment\": \[\]"

expect_exit2 "analyze, athlete without equipment" "$MISSING" "$SKJUMP" analyze "$S/trial_noequipment.json" --out "$TMP/a_out"
[ -e "$TMP/a_out" ] && fail "analyze wrote $TMP/a_out"
ls "$TMP" | grep -q "a_out" && fail "analyze left a staging folder"
expect_exit2 "kinematics, athlete without equipment" "$MISSING" kinematics "$TMP/k_out" "$S/noequipment.json"
[ -z "$(ls -A "$TMP/k_out")" ] || fail "kinematics wrote into $TMP/k_out: $(ls "$TMP/k_out")"
expect_exit2 "kinematics, trial whose athlete lacks equipment" "$MISSING" kinematics "$TMP/k_out" "$S/trial_noequipment.json"
expect_exit2 "force, athlete without equipment" "$MISSING" \
  "$SKJUMP" force "$S/force.csv" --athlete "$S/noequipment.json" --out "$TMP/f_out/force.json"
[ -e "$TMP/f_out" ] && fail "force wrote $TMP/f_out"
expect_exit2 "force, trial whose athlete lacks equipment" "$MISSING" \
  "$SKJUMP" force --trial "$S/trial_noequipment.json" --out "$TMP/f_out.json"
[ -e "$TMP/f_out.json" ] && fail "force wrote $TMP/f_out.json"

# "equipment": [] is a deliberate trial without equipment: accepted, forces per kg of body.
kinematics "$TMP/k_bare" "$S/bare.json" > /dev/null 2>&1 || fail "kinematics with \"equipment\": []: exit $?"
kinematics "$TMP/k_full" "$S/trial.json" > /dev/null 2>&1 || fail "kinematics with the trial's athlete: exit $?"
"$SKJUMP" force "$S/force.csv" --athlete "$S/bare.json" --json > "$TMP/f_bare.json" || fail "force with \"equipment\": []: exit $?"
"$SKJUMP" force --trial "$S/trial.json" --json > "$TMP/f_full.json" || fail "force with the trial's athlete: exit $?"
$PY - "$TMP/f_bare.json" "$TMP/f_full.json" "$S/trial.json" <<'PYEOF' || fail "masses with and without equipment"
import json, sys
bare, full, trial = (json.load(open(p)) for p in sys.argv[1:4])
body = trial["athlete"]["body_mass"]
equipment = sum(i["mass"] for i in trial["athlete"]["equipment"])
assert abs(bare["mass"] - body) < 1e-9, (bare["mass"], body)
assert full["mass"] > body + equipment - 1e-9, (full["mass"], body, equipment)
print(f"force mass: {bare['mass']:.2f} kg without equipment, {full['mass']:.2f} kg with")
PYEOF
cmp -s "$TMP/k_bare/kinematics.csv" "$TMP/k_full/kinematics.csv" && fail "the equipment does not move the centre of gravity"
# analyze (on the truth's landmarks, no tracking) records the choice in results.json.
$PY "$SRC/tests/data/analysis/truth_pixel_landmarks.py" "$S" "$S/landmarks.csv" || fail "truth_pixel_landmarks.py"
jq 'del(.seeds) | .landmarks = "landmarks.csv" | .athlete = "bare.json"' "$S/trial.json" > "$S/trial_bare.json"
jq 'del(.seeds) | .landmarks = "landmarks.csv"' "$S/trial.json" > "$S/trial_full.json"
for name in bare full; do
  "$SKJUMP" analyze "$S/trial_$name.json" --out "$TMP/r_$name" --no-overlay --no-report --quiet > /dev/null \
    || fail "analyze, athlete $name: exit $?"
done
jq -e '.trial.athlete | .equipment_declared_empty == true and .equipment_mass == 0 and .total_mass == .body_mass' \
  "$TMP/r_bare/results.json" > /dev/null || fail "results.json: $(jq -c .trial.athlete "$TMP/r_bare/results.json")"
jq -e '.trial.athlete | .equipment_declared_empty == false and (.equipment_mass - 10.5 | fabs) < 1e-9' \
  "$TMP/r_full/results.json" > /dev/null || fail "results.json: $(jq -c .trial.athlete "$TMP/r_full/results.json")"

# Out of the human range.
expect_exit2 "force, 250 kg" "heavy.json:field 'body_mass': is 250: must be in kg between 30 and 150" \
  "$SKJUMP" force "$S/force.csv" --athlete "$S/heavy.json"
expect_exit2 "analyze, 250 kg" "heavy.json:field 'body_mass'.*between 30 and 150" \
  "$SKJUMP" analyze "$S/trial_heavy.json" --out "$TMP/h_out"
[ -e "$TMP/h_out" ] && fail "analyze wrote $TMP/h_out"

[ "$failures" = 0 ] || { echo "$failures failure(s)"; exit 1; }
echo "athlete files test passed"
