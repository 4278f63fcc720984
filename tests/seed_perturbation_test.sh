#!/usr/bin/env bash
# The CI subset of the seed-perturbation validation (scripts/validate_seeds.sh): one generated
# scene with joint markers at the default 1280x720, its seeds moved by up to 3 px in 3 fixed
# draws; every run keeps a take-off posture and no take-off angle moves by more than 0.3 deg
# (the full set, 5 scenes x 10 draws at 1280x720: median 0.01, worst 0.27 deg (knee) with
# markers, no run without a posture; the issue's goal is 1 deg).
# Usage: tests/seed_perturbation_test.sh path/to/skjump
set -euo pipefail
SKJUMP=${1:?usage: seed_perturbation_test.sh path/to/skjump}
SOURCE_DIR=${SKJUMP_SOURCE_DIR:-$(cd "$(dirname "$0")/.." && pwd)}
export SKJUMP_DATA=${SKJUMP_DATA:-$SOURCE_DIR/data}
TMP=$(mktemp -d)
trap 'rm -rf "$TMP"' EXIT
bash "$SOURCE_DIR/scripts/validate_seeds.sh" --skjump "$SKJUMP" --scenes 1 --draws 3 --size 1280x720 --markers on \
  --first-seed 101 --max-shift 3 --out "$TMP/set" --assert-markers 0.3 || { echo "FAIL: seed perturbation moved the take-off angles" >&2; exit 1; }
# The perturbed runs report the seed sensitivity in results.json and stay within the warning
# threshold with markers (the seeds snap back onto the markers).
/usr/bin/python3 - "$TMP/set" <<'PY' || { echo "FAIL: seed sensitivity missing or too large" >&2; exit 1; }
import json, sys
r = json.load(open(f"{sys.argv[1]}/mon_s101/base/results.json"))
s = r["tracking"]["seed_sensitivity"]
assert len(s["points"]) == 7 and s["shift_px"] == 2, s
worst = max(p["rms_px"] for p in s["points"] if p["rms_px"] is not None)
codes = [q["code"] for q in r["quality"]]
assert worst < s["warn_px"] and "tracking_seed_sensitivity" not in codes, (worst, codes)
print(f"seed sensitivity with markers: worst landmark {worst:.2f} px RMS for 2 px seed moves")
PY
echo "seed perturbation: OK"
