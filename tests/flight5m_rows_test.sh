#!/usr/bin/env bash
# The study's view (thesis 4.2.2, docs/camera_setup.md): every default synthetic trial (three
# postures x 5 seeds) analysed with the defaults has by-distance rows at 0, 1, 2, 3, 4 and 5 m
# with every angle and velocity, and delta_tau, delta_kappa (5 m minus 0 m) within 0.5 deg of the
# truth. (--no-overlay --no-report only save time: neither changes a number.)
set -euo pipefail
SKJUMP=$1
PY=/usr/bin/python3
TMP=$(mktemp -d)
trap 'rm -rf "$TMP"' EXIT
fail() { echo "FAIL: $*" >&2; exit 1; }

for posture in hip_large hip_small mh; do
  for seed in 1 2 3 4 5; do
    T="$TMP/${posture}_$seed"
    "$SKJUMP" synth --out "$T" --posture "$posture" --seed "$seed" > /dev/null 2> "$TMP/err" || fail "synth: $(cat "$TMP/err")"
    "$SKJUMP" analyze "$T/trial.json" --out "$T/results" --no-overlay --no-report --quiet > /dev/null 2> "$TMP/err" \
      || fail "analyze $posture seed $seed: $(cat "$TMP/err")"
  done
done
$PY - "$TMP" <<'PYEOF'
import glob, json, math, sys
QUANTITIES = ["epsilon", "theta", "tau", "kappa", "gamma", "alpha", "beta", "sigma", "knee", "hip",
              "tau_dot", "kappa_dot", "Vx", "Vy", "V", "dVx", "dVy", "DCGy"]
worst = {"delta_tau": 0, "delta_kappa": 0}
folders = sorted(glob.glob(sys.argv[1] + "/*_[0-9]"))
assert len(folders) == 15, folders
for folder in folders:
    res = json.load(open(folder + "/results/results.json"))
    truth = json.load(open(folder + "/truth/takeoff.json"))
    rows = res["by_distance"]
    assert [r["distance"] for r in rows] == [0, 1, 2, 3, 4, 5], (folder, [r["distance"] for r in rows])
    for r in rows:
        missing = [q for q in QUANTITIES if not isinstance(r.get(q), (int, float)) or not math.isfinite(r[q])]
        assert not missing, (folder, r["distance"], missing, r.get("reason"))
    for q in worst:
        assert isinstance(res.get(q), (int, float)), (folder, q, res.get(q))
        error = res[q] - truth[q]
        worst[q] = max(worst[q], abs(error))
        assert abs(error) <= 0.5, f"{folder}: {q} {res[q]:.3f} vs truth {truth[q]:.3f}"
print("15 trials: rows 0-5 m complete; worst |error| delta_tau %.3f deg, delta_kappa %.3f deg (bound 0.5)"
      % (worst["delta_tau"], worst["delta_kappa"]))
PYEOF
echo PASS
