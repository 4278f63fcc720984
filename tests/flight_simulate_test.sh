#!/usr/bin/env bash
# End-to-end test of `skjump simulate`: the study's four flight models with the time-function
# aerodynamics reproduce the study's DCGx, DCGy (Fig. 48) within 0.03 m and Vx, Vy (Fig. 45)
# within 0.03 m/s at 0.2, 0.6, 1.0 s; RK4 0.01 s agrees with 0.001 s within 1 mm at the landing;
# a posture model (fitted here) with --what-if and a measured posture file work; bad input exits 2.
set -u
SKJUMP="$1"
SRC="${SKJUMP_SOURCE_DIR:-$(cd "$(dirname "$0")/.." && pwd)}"
TMP=$(mktemp -d)
trap 'rm -rf "$TMP"' EXIT
fail() { echo "FAIL: $*"; exit 1; }

"$SKJUMP" simulate --help > /dev/null || fail "simulate --help"

for m in hip_large hip_small mh mh_case_study; do
  "$SKJUMP" simulate --model $m --out "$TMP/$m.csv" --report "$TMP/$m.html" --json > "$TMP/$m.json" 2> "$TMP/$m.err" \
    || { cat "$TMP/$m.err"; fail "simulate $m"; }
done
"$SKJUMP" simulate --model hip_large --step 0.001 --out "$TMP/fine.csv" --json > "$TMP/fine.json" 2> /dev/null || fail "step 0.001"
/usr/bin/python3 - "$TMP" <<'PY' || fail "reproduction of the study"
import csv, json, sys
tmp = sys.argv[1]
for m in ("hip_large", "hip_small", "mh", "mh_case_study"):
    s = json.load(open(f"{tmp}/{m}.json"))
    th = s["thesis"]
    worst = 0
    for t in ("0.2", "0.6", "1.0"):
        for k in ("DCGx", "DCGy", "Vx", "Vy"):
            d = abs(s["at"][t][k] - th[t][k])
            worst = max(worst, d)
            assert d <= 0.03, (m, t, k, s["at"][t][k], th[t][k])
    assert s["convergence"]["landing_difference_m"] < 0.001, s["convergence"]
    print(f"{m:14s} worst |sim - study| {worst:.3f}; distance {s['landing']['distance']:.2f} m "
          f"({s['landing']['distance_rounded']:.1f} m), study {th['distance']} m ({th['distance_rounded']} m)")
    rows = list(csv.DictReader(open(f"{tmp}/{m}.csv")))
    assert list(rows[0].keys())[:14] == ["t", "CGx", "CGy", "DCGx", "DCGy", "Vx", "Vy", "V", "beta", "S_L", "S_D", "Q_M", "L", "D"], rows[0].keys()
    assert abs(float(rows[-1]["t"]) - s["landing"]["t"]) < 1e-12
    assert abs(float(rows[20]["t"]) - 0.2) < 1e-12 and abs(float(rows[20]["DCGx"]) - s["at"]["0.2"]["DCGx"]) < 1e-12
a = json.load(open(f"{tmp}/hip_large.json")); b = json.load(open(f"{tmp}/fine.json"))
assert abs(a["landing"]["x"] - b["landing"]["x"]) < 0.001 and abs(a["landing"]["y"] - b["landing"]["y"]) < 0.001
PY
[ $? -eq 0 ] || exit 1
# The report: self-contained Vega-Lite charts (stick pictures, flight path), every one rendered in
# headless Chromium; one stick picture of 5 segments every 0.1 s from 0 to 1 s (Fig. 47).
ARTIFACTS="${SKJUMP_ARTIFACTS:-$(pwd)/artifacts}"
mkdir -p "$ARTIFACTS"
/usr/bin/python3 "$SRC/tests/report_check.py" "$TMP/hip_large.html" --min-charts 2 --render --data-out "$TMP/report_data.json" \
  --screenshot "$ARTIFACTS/simulate_report.png" || fail "simulate report"
/usr/bin/python3 - "$TMP/report_data.json" "$TMP/hip_large.csv" <<'PY' || fail "stick pictures"
import collections, csv, json, sys
page = json.load(open(sys.argv[1]))
assert [c["id"] for c in page["charts"]] == ["flight-sticks", "flight-path"], [c["id"] for c in page["charts"]]
per_t = collections.Counter(round(r["t"], 6) for r in page["data"]["sticks"])
assert sorted(per_t) == [round(0.1 * n, 6) for n in range(11)] and set(per_t.values()) == {5}, per_t
rows = {round(float(r["t"]), 6): r for r in csv.DictReader(open(sys.argv[2]))}
for m in page["data"]["cog_marks"]:  # the pictures' CoG dots are the simulated CoG
    r = rows[round(m["t"], 6)]
    assert abs(m["x"] - float(r["CGx"])) < 1e-9 and abs(m["y"] - float(r["CGy"])) < 1e-9, (m, r)
print(f"stick pictures: {len(per_t)} times x 5 segments")
PY
[ $? -eq 0 ] || exit 1
# Without the plotting libraries: exit 2 naming the library file, and nothing written.
SKJUMP_JS="$TMP/no_js" "$SKJUMP" simulate --model hip_large --out "$TMP/nojs.csv" --report "$TMP/nojs.html" > /dev/null 2> "$TMP/nojs.err"
[ $? -eq 2 ] || fail "missing plotting libraries: not exit 2"
grep -q "vega.min.js" "$TMP/nojs.err" && grep -q "install-deps.sh" "$TMP/nojs.err" || { cat "$TMP/nojs.err"; fail "missing-library message"; }
[ ! -e "$TMP/nojs.csv" ] && [ ! -e "$TMP/nojs.html" ] || fail "output written although the report failed"
"$SKJUMP" simulate --model hip_large --out "$TMP/hip_large.csv" > /dev/null 2>&1
[ $? -eq 2 ] || fail "existing output overwritten without --force"
"$SKJUMP" simulate --model hip_large --aero thesis-implied-steps --out "$TMP/steps.csv" > /dev/null 2>&1 || fail "steps reading"

# The printed tables are refused for simulation.
"$SKJUMP" simulate --model hip_large --aero thesis-printed --out "$TMP/printed.csv" > /dev/null 2> "$TMP/printed.err"
[ $? -eq 2 ] || fail "printed tables not refused"
grep -q -- "--force-model" "$TMP/printed.err" || fail "refusal does not mention --force-model"
# --what-if needs a posture model.
"$SKJUMP" simulate --model hip_large --what-if sigma=-5 --out "$TMP/w.csv" > /dev/null 2>&1
[ $? -eq 2 ] || fail "--what-if with the time-function model"

# A posture model (fitted from the synthetic case design) drives the flight; what-if changes it.
"$SKJUMP" aero-fit "$SRC/tests/data/flight/wind_tunnel_cases.csv" --densify alpha:2.5 --degrees 4,4,4,2,1 --out "$TMP/model" > /dev/null 2>&1 \
  || fail "fit a posture model"
"$SKJUMP" simulate --model mh --aero "$TMP/model" --out "$TMP/p0.csv" --json > "$TMP/p0.json" 2> /dev/null || fail "posture model"
"$SKJUMP" simulate --model mh --aero "$TMP/model" --what-if sigma=-5 --out "$TMP/p5.csv" --json > "$TMP/p5.json" 2> /dev/null || fail "what-if"
/usr/bin/python3 - "$TMP/p0.json" "$TMP/p5.json" "$TMP/p5.csv" <<'PY' || fail "what-if effect"
import csv, json, sys
a, b = json.load(open(sys.argv[1])), json.load(open(sys.argv[2]))
assert a["integrity"]["passed"] and b["what_if"] == {"sigma": -5.0}, b["what_if"]
assert abs(a["landing"]["distance"] - b["landing"]["distance"]) > 0.01
rows = list(csv.DictReader(open(sys.argv[3])))
assert abs(float(rows[10]["sigma"]) - (29.7 - 5)) < 1e-9, rows[10]["sigma"]  # M.H. at 0.1 s, minus 5
print(f"M.H. with the fitted posture model: {a['landing']['distance']:.2f} m; sigma - 5 deg: {b['landing']['distance']:.2f} m")
PY
[ $? -eq 0 ] || exit 1

# A measured posture (kinematics.csv style, epsilon instead of sigma).
cat > "$TMP/kinematics.csv" <<'CSV'
frame,t,alpha,theta,epsilon,CGx,CGy,Vx,Vy
0,-0.004,-3.5,86,126,0.31,0.73,25.0,-2.3
1,0,-3.8,86,126,0.41,0.72,25.02,-2.32
2,0.05,-4.2,76,135,1.66,0.59,24.9,-2.8
3,0.1,-2.2,66.7,142.7,2.9,0.44,24.8,-3.1
4,0.15,2.9,60.4,144.2,4.2,0.26,24.7,-3.5
5,0.2,9.5,53.2,145.5,5.4,0.07,24.6,-3.9
CSV
"$SKJUMP" simulate --posture "$TMP/kinematics.csv" --aero "$TMP/model" --out "$TMP/meas.csv" --report "$TMP/meas.html" --json > "$TMP/meas.json" 2> /dev/null \
  || fail "measured posture"
/usr/bin/python3 - "$TMP/meas.json" <<'PY' || fail "measured posture summary"
import json, sys
s = json.load(open(sys.argv[1]))
assert s["posture_file"]["sigma"] == "180 - epsilon" and s["posture_file"]["knots"] == 5, s["posture_file"]
assert abs(s["initial"]["CGx"] - 0.41) < 1e-12
PY
"$SKJUMP" simulate --posture "$TMP/kinematics.csv" --out "$TMP/meas2.csv" > /dev/null 2>&1
[ $? -eq 2 ] || fail "--posture without a posture model"

# Bad input: a posture file without alpha; a posture outside the domain; a hill never met.
cut -d, -f1,2,4- "$TMP/kinematics.csv" > "$TMP/noalpha.csv"
"$SKJUMP" simulate --posture "$TMP/noalpha.csv" --aero "$TMP/model" --out "$TMP/x.csv" > /dev/null 2> "$TMP/noalpha.err"
[ $? -eq 2 ] || fail "posture file without alpha"
grep -q "alpha" "$TMP/noalpha.err" || fail "no alpha message"
sed 's/^5,0.2,9.5,/5,0.2,75,/' "$TMP/kinematics.csv" > "$TMP/alpha75.csv"
"$SKJUMP" simulate --posture "$TMP/alpha75.csv" --aero "$TMP/model" --out "$TMP/x.csv" > /dev/null 2> "$TMP/alpha75.err"
[ $? -eq 2 ] || fail "alpha 75 accepted"
grep -q "outside the model's range" "$TMP/alpha75.err" || { cat "$TMP/alpha75.err"; fail "domain message"; }
cat > "$TMP/short_hill.json" <<'JSON'
{"name": "short hill", "pieces": [{"x_min": 0, "x_max": 30, "type": "line", "slope": -0.6, "x_ref": 0, "y_ref": -3.3}]}
JSON
"$SKJUMP" simulate --model hip_large --hill "$TMP/short_hill.json" --out "$TMP/x.csv" > /dev/null 2> "$TMP/hill.err"
[ $? -eq 2 ] || fail "hill never met"
grep -q "without meeting it" "$TMP/hill.err" || { cat "$TMP/hill.err"; fail "hill message"; }
[ ! -e "$TMP/x.csv" ] || fail "output written on error"
echo "flight_simulate_test: all checks passed"
