#!/usr/bin/env bash
# End-to-end test of `skjump aero-fit`: a synthetic wind-tunnel table from a known smooth function
# (tests/data/flight/make_wind_tunnel.py, 2000 postures, 0.005 m^2 noise) is fitted; the model
# recovers the function on 500 held-out postures within 0.01 m^2 RMS; degrees and radians agree;
# the study's case design densified by PCHIP fits and passes the integrity check; too few
# postures are refused with exit code 2.
set -u
SKJUMP="$1"
DATA="${SKJUMP_SOURCE_DIR:-$(cd "$(dirname "$0")/.." && pwd)}/tests/data/flight"
TMP=$(mktemp -d)
trap 'rm -rf "$TMP"' EXIT
fail() { echo "FAIL: $*"; exit 1; }

"$SKJUMP" aero-fit --help > /dev/null || fail "aero-fit --help"

"$SKJUMP" aero-fit "$DATA/wind_tunnel_synthetic.csv" --degrees 4,3,3,2,1 --out "$TMP/deg" --json > "$TMP/deg.json" 2> "$TMP/deg.err" \
  || { cat "$TMP/deg.err"; fail "fit in degrees"; }
for f in SL_coefficients.csv SD_coefficients.csv QM_coefficients.csv model.json residuals.csv residuals.html integrity.json; do
  [ -s "$TMP/deg/$f" ] || fail "missing $f"
done
[ "$(wc -l < "$TMP/deg/SL_coefficients.csv")" -eq 481 ] || fail "480 terms expected"
[ "$(wc -l < "$TMP/deg/residuals.csv")" -eq 2001 ] || fail "2000 residual rows expected"
# Residual plots: two Vega-Lite charts per output (S_L, S_D, Q_M), the page self-contained, every
# chart rendered in headless Chromium.
/usr/bin/python3 "$DATA/../../report_check.py" "$TMP/deg/residuals.html" --min-charts 6 --render --data-out "$TMP/res.json" \
  || fail "residual report"
/usr/bin/python3 -c "
import json
page = json.load(open('$TMP/res.json'))
assert len(page['charts']) == 6 and all(len(page['data']['fit%d' % o]) == 2000 for o in range(3)), len(page['charts'])
" || fail "residual plots"
"$SKJUMP" aero-fit "$DATA/wind_tunnel_synthetic.csv" --degrees 4,3,3,2,1 --angle-unit rad --out "$TMP/rad" > /dev/null 2>&1 || fail "fit in radians"

# Held-out evaluation through the CLI (the fitted domain is the table's range; keep rows inside it).
/usr/bin/python3 - "$DATA/wind_tunnel_heldout.csv" "$TMP/deg/model.json" "$TMP/inside.csv" <<'PY' || fail "held-out selection"
import csv, json, sys
dom = json.load(open(sys.argv[2]))["domain"]
rows = list(csv.DictReader(open(sys.argv[1])))
with open(sys.argv[3], "w", newline="") as f:
    w = csv.writer(f); w.writerow(["alpha", "theta", "sigma", "lambda", "phi", "S_L", "S_D", "Q_M"])
    n = 0
    for r in rows:
        if all(dom[k][0] <= float(r[k]) <= dom[k][1] for k in dom):
            w.writerow([r[k] for k in ["alpha", "theta", "sigma", "lambda", "phi", "S_L", "S_D", "Q_M"]]); n += 1
assert n > 400, n
PY
"$SKJUMP" aero --coefficients "$TMP/deg" --postures "$TMP/inside.csv" --out "$TMP/pred_deg.csv" --force > /dev/null 2>&1 || fail "evaluate (deg)"
"$SKJUMP" aero --coefficients "$TMP/rad" --postures "$TMP/inside.csv" --out "$TMP/pred_rad.csv" --force > /dev/null 2>&1 || fail "evaluate (rad)"
/usr/bin/python3 - "$TMP/inside.csv" "$TMP/pred_deg.csv" "$TMP/pred_rad.csv" "$TMP/deg.json" <<'PY' || fail "accuracy"
import csv, json, math, sys
truth = list(csv.DictReader(open(sys.argv[1])))
deg = list(csv.DictReader(open(sys.argv[2])))
rad = list(csv.DictReader(open(sys.argv[3])))
for k in ("S_L", "S_D"):
    rms = math.sqrt(sum((float(d[k]) - float(t[k])) ** 2 for d, t in zip(deg, truth)) / len(truth))
    print(f"held-out RMS {k}: {rms:.5f} m^2 over {len(truth)} postures")
    assert rms < 0.01, rms
diff = max(abs(float(a[k]) - float(b[k])) for a, b in zip(deg, rad) for k in ("S_L", "S_D", "Q_M"))
print(f"degrees vs radians fit: max difference {diff:.3g}")
assert diff < 1e-8, diff
s = json.load(open(sys.argv[4]))
fit = {f["output"]: f for f in s["fit"]}
assert fit["S_L"]["R2"] > 0.99 and abs(fit["S_L"]["standard_error"] - 0.005) < 0.0015, fit["S_L"]
assert abs(fit["S_D"]["standard_error"] - 0.005) < 0.0015, fit["S_D"]
assert s["terms"] == 480 and s["postures_used"] == 2000
PY
[ $? -eq 0 ] || exit 1

# The study's design: cases with alpha sweeps, densified along alpha (PCHIP), fitted; passes the check.
"$SKJUMP" aero-fit "$DATA/wind_tunnel_cases.csv" --densify alpha:2.5 --degrees 4,4,4,2,1 --out "$TMP/cases" --json > "$TMP/cases.json" 2> "$TMP/cases.err" \
  || { cat "$TMP/cases.err"; fail "case-design fit"; }
grep -q "1500 -> 2850" "$TMP/cases.err" || { cat "$TMP/cases.err"; fail "densify count"; }
[ -s "$TMP/cases/densified.csv" ] || fail "densified.csv"
grep -q "interpolated (alpha PCHIP)" "$TMP/cases/densified.csv" || fail "interpolated rows not marked"
"$SKJUMP" aero --coefficients "$TMP/cases" --check > "$TMP/cases_check.txt" 2> /dev/null || { cat "$TMP/cases_check.txt"; fail "fitted case model does not pass"; }
grep -q "PASSED" "$TMP/cases_check.txt" || fail "PASSED not printed"

# Bad input: fewer postures than terms; a table without S_D; an existing folder.
head -n 501 "$DATA/wind_tunnel_synthetic.csv" > "$TMP/small.csv"
"$SKJUMP" aero-fit "$TMP/small.csv" --out "$TMP/small" > /dev/null 2> "$TMP/small.err"
[ $? -eq 2 ] || fail "500 postures for 1800 terms not refused with exit 2"
grep -q "500 postures but the polynomial of degrees 4,5,5,4,1 has 1800 terms" "$TMP/small.err" || { cat "$TMP/small.err"; fail "message"; }
[ ! -e "$TMP/small" ] || fail "output written on error"
cut -d, -f1-6 "$DATA/wind_tunnel_synthetic.csv" > "$TMP/nosd.csv"
"$SKJUMP" aero-fit "$TMP/nosd.csv" --out "$TMP/nosd" > /dev/null 2>&1
[ $? -eq 2 ] || fail "table without S_D"
"$SKJUMP" aero-fit "$DATA/wind_tunnel_synthetic.csv" --degrees 4,3,3,2,1 --out "$TMP/deg" > /dev/null 2>&1
[ $? -eq 2 ] || fail "existing output folder overwritten without --force"
"$SKJUMP" aero-fit "$DATA/wind_tunnel_synthetic.csv" --degrees 4,3,3 --out "$TMP/x" > /dev/null 2>&1
[ $? -eq 2 ] || fail "bad --degrees"
echo "flight_fit_test: all checks passed"
