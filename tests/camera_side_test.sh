#!/usr/bin/env bash
# End-to-end test of either camera side: `skjump synth --camera-side left` renders the same trial
# seen from the in-run's other side (truth pixels mirrored, world truth identical, the frame's
# tags readable), and a bad side exits 2 without writing anything.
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
common=(--seed 7 --width 640 --height 360)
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
                worst = max(worst, abs(float(l[key]) - (639 - float(r[key]))))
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

# ---- a bad side ----
if "$SKJUMP" synth --out "$TMP/bad" --camera-side up > /dev/null 2> "$TMP/err.txt"; then fail "--camera-side up accepted"; fi
grep -q -- "--camera-side must be right or left" "$TMP/err.txt" || { cat "$TMP/err.txt"; fail "no clear message for a bad side"; }
[ ! -e "$TMP/bad" ] || fail "a bad --camera-side wrote output"
echo "camera side: OK"
