#!/usr/bin/env bash
# End-to-end test of either camera side: `skjump synth --camera-side left` renders the same trial
# seen from the in-run's other side (truth pixels mirrored, world truth identical, the frame's
# tags readable), and a bad side exits 2 without writing anything. The left-side trial analysed
# end to end (trial.json with its seeds; the new-recording form with the seeds found on the
# joint markers) finds the jump direction itself and gives the right-side trial's take-off
# posture within 0.3 deg (independent sensor noise on the two renderings).
# Usage: tests/camera_side_test.sh path/to/skjump
set -euo pipefail
SKJUMP=${1:?usage: camera_side_test.sh path/to/skjump}
SOURCE_DIR=${SKJUMP_SOURCE_DIR:-$(cd "$(dirname "$0")/.." && pwd)}
export SKJUMP_DATA=${SKJUMP_DATA:-$SOURCE_DIR/data}
PY=/usr/bin/python3
TMP=$(mktemp -d)
trap 'rm -rf "$TMP"' EXIT
fail() { echo "FAIL: $*" >&2; exit 1; }

# ---- the same trial from both sides (small images) ----
common=(--seed 7 --width 800 --height 450)
"$SKJUMP" synth --out "$TMP/right" "${common[@]}" 2> "$TMP/err.txt" > /dev/null || { cat "$TMP/err.txt"; fail "synth right failed"; }
"$SKJUMP" synth --out "$TMP/left" --camera-side left "${common[@]}" 2> "$TMP/err.txt" > /dev/null ||
  { cat "$TMP/err.txt"; fail "synth left failed"; }
$PY - "$TMP" <<'PY' || fail "the left-side truth is not the mirror of the right side's"
import csv, json, sys
root = sys.argv[1]
def rows(side, name):
    return list(csv.DictReader(open(f"{root}/{side}/{name}")))
assert json.load(open(f"{root}/left/trial.json"))["camera_side"] == "left"
assert json.load(open(f"{root}/right/trial.json"))["camera_side"] == "right"
worst = 0
for name in ("truth/frames.csv", "seeds.csv"):
    for r, l in zip(rows("right", name), rows("left", name)):
        for key in r:
            if not r[key] or not l[key]:
                assert r[key] == l[key], (name, key)
            elif key.endswith("_u"):
                worst = max(worst, abs(float(l[key]) - (799 - float(r[key]))))
            else:
                worst = max(worst, abs(float(l[key]) - float(r[key])))
assert worst < 1e-6, worst
tags = [json.load(open(f"{root}/{s}/trial.json"))["truth"]["frame_tag_centres_m"] for s in ("right", "left")]
# Tag 0 is the frame's rear corner seen from the right, its front corner seen from the left.
assert tags[0][0][0] < tags[0][1][0] and tags[1][0][0] > tags[1][1][0], tags
print(f"left-side truth = mirrored right-side truth (worst {worst:.1e})")
PY

# ---- the left-side frame's tags are found (all four, readable) ----
"$SKJUMP" calibrate "$TMP/left/calib.png" --origin "$($PY -c "import json,sys; o=json.load(open(sys.argv[1]))['calibration']['origin_px']; print(f'{o[0]},{o[1]}')" "$TMP/left/trial.json")" \
  --out "$TMP/left_calib.json" > "$TMP/cal.txt" 2>&1 || { cat "$TMP/cal.txt"; fail "calibrate on the left-side image failed"; }
$PY -c "import json,sys; r=json.load(open(sys.argv[1]))['report']; assert sorted(r['tag_ids'])==[0,1,2,3], r['tag_ids']; assert r['reprojection_rms_px'] < 0.3" "$TMP/left_calib.json" ||
  fail "not all four tags found on the left-side calibration image"

# ---- analysis: the jump direction found, the same take-off posture from either side ----
analyze() {  # NAME ARGS...: analyze, quiet, no overlay/report
  local name=$1
  shift
  "$SKJUMP" analyze "$@" --out "$TMP/$name" --no-overlay --no-report > "$TMP/$name.txt" 2>&1 || { cat "$TMP/$name.txt"; fail "analyze $name failed"; }
}
analyze right_trial "$TMP/right/trial.json"
analyze left_trial "$TMP/left/trial.json"
for s in left right; do
  $PY - "$TMP/$s" <<'PY'
import json, sys
t = json.load(open(f"{sys.argv[1]}/trial.json"))
json.dump(t["athlete"], open(f"{sys.argv[1]}/athlete.json", "w"))
open(f"{sys.argv[1]}/origin.txt", "w").write("%s,%s" % tuple(t["calibration"]["origin_px"]))
PY
  # The new-recording form: seeds found on the joint markers, the jump direction from the calibration.
  analyze ${s}_new --video "$TMP/$s/video.mp4" --calib-image "$TMP/$s/calib.png" --athlete "$TMP/$s/athlete.json" \
    --force-csv "$TMP/$s/force.csv" --origin "$(cat "$TMP/$s/origin.txt")"
done
analyze left_given "$TMP/left/trial.json" --jump-direction left
$PY - "$TMP" <<'PY' || fail "the left-side take-off posture differs from the right side's"
import csv, json, sys
root = sys.argv[1]
angles = ["beta", "gamma", "alpha", "tau", "kappa", "theta", "epsilon", "sigma", "knee", "hip", "thigh", "shank", "foot"]
def posture(name):  # full precision (takeoff_posture.csv rounds angles to 0.1 deg)
    return json.load(open(f"{root}/{name}/results.json"))["takeoff_posture"]
def side(name):
    return json.load(open(f"{root}/{name}/results.json"))["calibration"]["report"]["world_frame"]["jump_direction"]
for name in ("right_trial", "right_new"):
    assert side(name) == "right", (name, side(name))
# Each left-side run against the right-side run seeded the same way: the same seed points, 0.3 deg
# (the issue's goal); seeds found on the markers (the two sides' noise picks different seed
# frames, e.g. 139 and 172, and each side alone is then up to 0.6 deg off the truth), 1 deg.
for name, twin, tolerance in (("left_trial", "right_trial", 0.3), ("left_given", "right_trial", 0.3), ("left_new", "right_new", 1.0)):
    assert side(name) == "left", (name, side(name))
    left, right = posture(name), posture(twin)
    d = {a: float(left[a]) - float(right[a]) for a in angles}
    worst = max(d, key=lambda a: abs(d[a]))
    print(f"{name}: worst take-off angle difference to the right side {d[worst]:+.3f} deg ({worst}); "
          f"epsilon {d['epsilon']:+.3f}, knee {d['knee']:+.3f}, hip {d['hip']:+.3f}")
    assert abs(d[worst]) <= tolerance, (name, worst, d[worst])
PY
# a bad direction is refused, naming the option
if "$SKJUMP" analyze "$TMP/left/trial.json" --jump-direction up --out "$TMP/bad_dir" > /dev/null 2> "$TMP/err.txt"; then
  fail "--jump-direction up accepted"
fi
grep -q -- "--jump-direction must be auto, right or left" "$TMP/err.txt" || { cat "$TMP/err.txt"; fail "no clear message for a bad direction"; }
[ ! -e "$TMP/bad_dir" ] || fail "a bad --jump-direction wrote output"

# ---- a bad side ----
if "$SKJUMP" synth --out "$TMP/bad" --camera-side up > /dev/null 2> "$TMP/err.txt"; then fail "--camera-side up accepted"; fi
grep -q -- "--camera-side must be right or left" "$TMP/err.txt" || { cat "$TMP/err.txt"; fail "no clear message for a bad side"; }
[ ! -e "$TMP/bad" ] || fail "a bad --camera-side wrote output"
echo "camera side: OK"
