#!/usr/bin/env bash
# skjump calibrate with points files (no tags): world-coordinate points across the field, frame
# corners with --origin, and the bad-input cases (exit 2, clear message, no calib.json), including a
# calibration image of another size than the trial video and one showing a single tag.
# Truth: tests/data/calib/synthetic_points.py (numpy), the synthetic trial's camera.
set -u
SKJUMP="$1"
SRC="${SKJUMP_SOURCE_DIR:-$(cd "$(dirname "$0")/.." && pwd)}"
DATA="$SRC/tests/data/calib"
PY=/usr/bin/python3
TMP=$(mktemp -d)
trap 'rm -rf "$TMP"' EXIT
fail() { echo "FAIL: $*"; exit 1; }

# 1. World points over the field (frame corners, posts at s = 6 and 3 m, edge, a landing marker).
"$SKJUMP" calibrate --points "$DATA/points_world.csv" --image-size 640x480 --out "$TMP/world.json" --json > "$TMP/world.out" \
  || fail "world points: exit $?"
read -r _ rms _ max < <($PY "$DATA/synthetic_points.py" check "$TMP/world.json")
echo "world points: field error rms $rms mm, max $max mm"
$PY -c "import sys; sys.exit(0 if $max <= 10 else 1)" || fail "world points: field error $max mm > 10 mm"
$PY - "$TMP/world.json" <<'PYEOF' || fail "world points: report"
import json, sys
c = json.load(open(sys.argv[1]))
r = c["report"]
assert c["image_size"] == [640, 480], c["image_size"]
assert r["control_points"] == 10, r["control_points"]
assert len(r["residuals"]) == 10
assert r["reprojection_rms_px"] < 0.2, r["reprojection_rms_px"]
assert r["world_frame"]["placed_by"] == "world points"
# camera faces the plane: distance is assumed (10 m) and the scale error is 0.5 / 9.5 of 2 m
s = r["scale_error"]
assert s["camera_distance_source"].startswith("assumed"), s
assert abs(s["horizontal_mm"] - 2000 * 0.5 / 9.5) < 2, s
print("report ok: rms %.3f px, scale error %.1f mm (%.2f %%)" % (r["reprojection_rms_px"], s["horizontal_mm"], s["horizontal_pct"]))
PYEOF

# 2. Four clicked frame corners in the frame's own axes, placed by --origin.
ORIGIN=$($PY -c "import json; o = json.load(open('$DATA/truth.json'))['origin_px']; print('%.4f,%.4f' % tuple(o))")
"$SKJUMP" calibrate --points "$DATA/points_frame.csv" --image-size 640x480 --origin "$ORIGIN" --out "$TMP/frame.json" \
  --debug-image "$TMP/frame.png" > "$TMP/frame.out" || fail "frame points: exit $?"
grep -q "scale error" "$TMP/frame.out" || fail "frame points: no report printed"
[ -s "$TMP/frame.png" ] || fail "frame points: no debug image"
read -r _ rms _ max < <($PY "$DATA/synthetic_points.py" check "$TMP/frame.json")
echo "frame corners + origin: field error rms $rms mm, max $max mm"
$PY -c "import sys; sys.exit(0 if $max <= 5 else 1)" || fail "frame points: field error $max mm"
# The field reaches far beyond the four corners: the report warns.
grep -q "extends far beyond the control points" "$TMP/frame.out" || fail "frame points: no field-of-view warning"

# 3. Refusals: existing output without --force.
"$SKJUMP" calibrate --points "$DATA/points_world.csv" --image-size 640x480 --out "$TMP/world.json" 2> "$TMP/err" && fail "overwrote"
grep -q "already exists" "$TMP/err" || fail "overwrite message: $(cat "$TMP/err")"

# 4. Bad input: exit 2, a message naming the problem, and no calib.json.
expect_error() {  # name, expected message part, args...
  local name="$1" message="$2"
  shift 2
  rm -f "$TMP/bad.json"
  "$SKJUMP" calibrate "$@" --out "$TMP/bad.json" > /dev/null 2> "$TMP/err"
  local code=$?
  [ "$code" -eq 2 ] || fail "$name: exit $code, expected 2 ($(cat "$TMP/err"))"
  grep -qi -- "$message" "$TMP/err" || fail "$name: message lacks '$message': $(cat "$TMP/err")"
  [ ! -e "$TMP/bad.json" ] || fail "$name: wrote calib.json"
  echo "$name: $(head -c 300 "$TMP/err" | head -1)"
}
expect_error "fewer than 4 points" "has 3 control points, a plane calibration needs at least 4" --points "$DATA/points_few.csv" --image-size 640x480
head -5 "$DATA/points_frame.csv" > "$TMP/frame3.csv"  # comment, header and three of the four corners
expect_error "three frame corners" "has 3 control points" --points "$TMP/frame3.csv" --image-size 640x480 --origin "$ORIGIN"
expect_error "collinear points" "collinear" --points "$DATA/points_collinear.csv" --image-size 640x480
expect_error "malformed points file" "line 4" --points "$DATA/points_bad.csv" --image-size 640x480
printf 'u,v,x\n1,2,3\n' > "$TMP/nocol.csv"
expect_error "missing column" "y" --points "$TMP/nocol.csv" --image-size 640x480
expect_error "frame points without origin" "origin" --points "$DATA/points_frame.csv" --image-size 640x480
expect_error "point outside the image" "outside" --points "$DATA/points_world.csv" --image-size 320x240
expect_error "no image size" "image-size" --points "$DATA/points_world.csv"
expect_error "bad distortion option" "distortion" --points "$DATA/points_world.csv" --image-size 640x480 --distortion k3
# Outputs that cannot be written are bad input too (exit 2), and leave nothing behind.
for out in /proc/x/calib.json /proc/calib.json; do
  "$SKJUMP" calibrate --points "$DATA/points_world.csv" --image-size 640x480 --out "$out" > /dev/null 2> "$TMP/err"
  code=$?
  [ "$code" -eq 2 ] || fail "--out $out: exit $code ($(cat "$TMP/err"))"
  echo "--out $out: $(cat "$TMP/err")"
done
mkdir "$TMP/folder"
"$SKJUMP" calibrate --points "$DATA/points_world.csv" --image-size 640x480 --out "$TMP/folder" --force > /dev/null 2> "$TMP/err"
code=$?
[ "$code" -eq 2 ] || fail "--out FOLDER --force: exit $code ($(cat "$TMP/err"))"
grep -q "is a folder" "$TMP/err" || fail "--out FOLDER: message $(cat "$TMP/err")"
[ -d "$TMP/folder" ] || fail "--out FOLDER --force: the folder was replaced"
"$SKJUMP" calibrate --points "$DATA/points_world.csv" --image-size 640x480 --out "$TMP/bad.json" --debug-image /proc/debug.png \
  > /dev/null 2> "$TMP/err"
code=$?
[ "$code" -eq 2 ] || fail "--debug-image /proc/debug.png: exit $code ($(cat "$TMP/err"))"
[ ! -e "$TMP/bad.json" ] || fail "--debug-image unwritable: calib.json was written anyway"
echo "unwritable debug image: $(cat "$TMP/err")"
# An image without tags (a grey PGM): the message lists the tags found and suggests the points file.
$PY -c "
import numpy as np
img = np.full((480, 640), 128, np.uint8)
open('$TMP/blank.pgm', 'wb').write(b'P5 640 480 255\n' + img.tobytes())"
expect_error "no tags" "tags found: none" "$TMP/blank.pgm"
grep -q -- "--points" "$TMP/err" || fail "no tags: message does not suggest the points file"
# Bad input needing a synthetic trial: a calibration image of another size than the trial video,
# and an image showing only one of the frame's tags.
if "$SKJUMP" synth --help > /dev/null 2>&1; then
"$SKJUMP" synth --out "$TMP/s0" > /dev/null 2>&1 || fail "synth (default)"
# An image of another size than the trial video is refused.
/usr/bin/python3 -c "
import numpy as np
open('$TMP/s0/small.pgm', 'wb').write(b'P5 320 240 255\n' + np.full((240, 320), 128, np.uint8).tobytes())
import json
t = json.load(open('$TMP/s0/trial.json')); t['calibration']['image'] = 'small.pgm'
json.dump(t, open('$TMP/s0/trial_small.json', 'w'))"
"$SKJUMP" calibrate --trial "$TMP/s0/trial_small.json" --out "$TMP/c5.json" > /dev/null 2> "$TMP/err"
code=$?
[ "$code" -eq 2 ] || fail "size mismatch: exit $code"
grep -q "trial video" "$TMP/err" || fail "size mismatch message: $(cat "$TMP/err")"
[ ! -e "$TMP/c5.json" ] || fail "size mismatch: wrote calib.json"
echo "size mismatch: $(cat "$TMP/err")"

# Only one tag visible (the others painted over): exit 2, the tags found listed, the points file suggested.
# Tag 0 (bottom-left) is kept: the box half-way to its neighbours around its truth pixel.
centres=$($PY -c "import json; t = json.load(open('$TMP/s0/trial.json')); print(';'.join('%f,%f' % tuple(c) for c in t['truth']['frame_tag_centres_m']))")
$PY "$DATA/check_synth.py" pixels "$TMP/s0/truth/camera.json" "$centres" > "$TMP/tag_pixels.txt"
origin=$($PY - "$TMP/s0/calib.png" "$TMP/tag_pixels.txt" "$TMP/onetag.png" "$TMP/s0/trial.json" <<'PY'
import cv2, json, math, sys
im = cv2.imread(sys.argv[1])
tags = [tuple(map(float, line.split())) for line in open(sys.argv[2])]
half = math.dist(tags[0], tags[1]) / 2
u0, v0 = tags[0]
keep = im[max(0, int(v0 - half)):int(v0 + half), max(0, int(u0 - half)):int(u0 + half)].copy()
im[:] = 128
im[max(0, int(v0 - half)):int(v0 + half), max(0, int(u0 - half)):int(u0 + half)] = keep
cv2.imwrite(sys.argv[3], im)
print("%.3f,%.3f" % tuple(json.load(open(sys.argv[4]))["calibration"]["origin_px"]))
PY
)
"$SKJUMP" calibrate "$TMP/onetag.png" --origin "$origin" --out "$TMP/c6.json" > /dev/null 2> "$TMP/err"
code=$?
[ "$code" -eq 2 ] || fail "one tag: exit $code"
grep -q "tags found: 0" "$TMP/err" || fail "one tag: message does not list the tag found: $(cat "$TMP/err")"
grep -q -- "--points" "$TMP/err" || fail "one tag: message does not suggest the points file"
[ ! -e "$TMP/c6.json" ] || fail "one tag: wrote calib.json"
echo "one tag: $(cat "$TMP/err")"
fi
echo "calibrate_points_test: all passed"
