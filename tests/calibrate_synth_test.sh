#!/usr/bin/env bash
# skjump calibrate on `skjump synth` calibration images, whose camera is known (truth/camera.json):
# accuracy at the frame corners and 5 m before/after the edge, with and without lens distortion,
# control points across the field and the intrinsics path at 0.25 m off the plane (the size check and
# the one-tag image are in calibrate_points_test.sh).
set -u
SKJUMP="$1"
SRC="${SKJUMP_SOURCE_DIR:-$(cd "$(dirname "$0")/.." && pwd)}"
CHECK="/usr/bin/python3 $SRC/tests/data/calib/check_synth.py"
TMP=$(mktemp -d)
trap 'rm -rf "$TMP"' EXIT
fail() { echo "FAIL: $*"; exit 1; }
le() { /usr/bin/python3 -c "import sys; sys.exit(0 if $1 <= $2 else 1)"; }

if ! "$SKJUMP" synth --help > /dev/null 2>&1; then
  echo "skjump synth is not available in this build: nothing to check"  # the synth helper's command is missing
  exit 0
fi

FAR="-5,0;-5,1;-5,2;5,0;5,-1;5,1"
"$SKJUMP" synth --out "$TMP/s0" > /dev/null 2>&1 || fail "synth (default)"
"$SKJUMP" calibrate --trial "$TMP/s0/trial.json" --out "$TMP/c0.json" > "$TMP/c0.txt" || fail "calibrate default: $(cat "$TMP/c0.txt")"
CORNERS=$($CHECK frame-corners "$TMP/c0.json")
read -r _ c_rms _ c_max < <($CHECK errors "$TMP/c0.json" "$TMP/s0/truth/camera.json" --points "$CORNERS")
read -r _ f_rms _ f_max < <($CHECK errors "$TMP/c0.json" "$TMP/s0/truth/camera.json" --points "$FAR")
echo "default: frame corners RMS $c_rms mm, +-5 m RMS $f_rms mm (max $f_max)"
le "$c_rms" 2 || fail "default: frame corners RMS $c_rms mm > 2 mm"
le "$f_rms" 20 || fail "default: +-5 m RMS $f_rms mm > 20 mm"

# Lens distortion in the synthetic camera.
if grep -q -- "--k1" <<<"$("$SKJUMP" synth --help 2>&1)"; then
  "$SKJUMP" synth --out "$TMP/s1" --k1 -0.1 > /dev/null 2>&1 || fail "synth --k1"
  "$SKJUMP" calibrate --trial "$TMP/s1/trial.json" --distortion k1 --out "$TMP/c1.json" > "$TMP/c1.txt" || fail "calibrate k1"
  "$SKJUMP" calibrate --trial "$TMP/s1/trial.json" --distortion none --out "$TMP/c1n.json" > "$TMP/c1n.txt" || fail "calibrate k1 off"
  CORNERS=$($CHECK frame-corners "$TMP/c1.json")
  read -r _ c_rms _ _ < <($CHECK errors "$TMP/c1.json" "$TMP/s1/truth/camera.json" --points "$CORNERS")
  read -r _ f_rms _ _ < <($CHECK errors "$TMP/c1.json" "$TMP/s1/truth/camera.json" --points "$FAR")
  read -r _ n_rms _ _ < <($CHECK errors "$TMP/c1n.json" "$TMP/s1/truth/camera.json" --points "$FAR")
  r_on=$(/usr/bin/python3 -c "import json; print(json.load(open('$TMP/c1.json'))['report']['reprojection_rms_px'])")
  r_off=$(/usr/bin/python3 -c "import json; print(json.load(open('$TMP/c1n.json'))['report']['reprojection_rms_px'])")
  echo "k1 -0.1, fitted: corners RMS $c_rms mm, +-5 m RMS $f_rms mm; not fitted: +-5 m RMS $n_rms mm; report RMS $r_on vs $r_off px"
  le "$c_rms" 2 || fail "k1 fitted: corners $c_rms mm"
  le "$f_rms" 20 || fail "k1 fitted: +-5 m $f_rms mm"
  # Not fitted, the report must show the error instead of hiding it: its distortion check warns
  # and states how far the border positions are off; the undistorted trial gets no such warning.
  border=$(/usr/bin/python3 -c "import json; print(json.load(open('$TMP/c1n.json'))['report']['distortion_check']['border_difference_mm'])")
  echo "k1 not fitted: report warns of $border mm at the image border: $(grep 'show lens distortion' "$TMP/c1n.txt")"
  grep -q "show lens distortion" "$TMP/c1n.txt" || fail "k1 not fitted: no distortion warning"
  le 100 "$border" || fail "k1 not fitted: reported border error only $border mm"
  le "$n_rms" "$border" || fail "k1 not fitted: reported border error $border mm below the measured +-5 m error $n_rms mm"
  ! grep -q "show lens distortion" "$TMP/c0.txt" || fail "undistorted trial: spurious distortion warning"
fi

# Control points across the field: frame tags plus posts at s = 6 and 3 m, the edge and a point
# on the landing slope, with the truth pixels.
WORLD="-5.8995,1.0934;-5.8995,2.5934;-2.9498,0.5467;-2.9498,2.0467;0,0;4,-1.5"
{
  echo "u,v,x,y"
  paste -d' ' <($CHECK pixels "$TMP/s0/truth/camera.json" "$WORLD") <(echo "$WORLD" | tr ';' '\n') | awk '{split($3, w, ","); print $1 "," $2 "," w[1] "," w[2]}'
} > "$TMP/posts.csv"
"$SKJUMP" calibrate "$TMP/s0/calib.png" --points "$TMP/posts.csv" --out "$TMP/c2.json" > "$TMP/c2.txt" || fail "calibrate with posts: $(cat "$TMP/c2.txt")"
GRID=$(/usr/bin/python3 -c "print(';'.join(f'{x},{y}' for x in range(-7, 6) for y in range(-1, 4)))")
read -r _ g_rms _ g_max < <($CHECK errors "$TMP/c2.json" "$TMP/s0/truth/camera.json" --points "$GRID")
echo "tags + posts + edge: field error RMS $g_rms mm, max $g_max mm"
le "$g_max" 10 || fail "field error $g_max mm > 10 mm"
# One tag set with world points goes through the joint fit: the parameter table gives each
# parameter's F-test, standard error and the points' share in it (the calibrate_clip test
# checks the share on a distorting lens).
/usr/bin/python3 - "$TMP/c2.json" <<'PYEOF' || fail "tags + posts: not the joint fit's table with the points: $(cat "$TMP/c2.txt")"
import json, sys
r = json.load(open(sys.argv[1]))["report"]
assert r["world_frame"]["placed_by"] == "world points", r["world_frame"]
k1 = [p for p in r["parameters"] if p["name"] == "k1"][0]
shares = {s["source"]: s["share"] for s in k1["sources"]} if isinstance(k1["sources"], list) else k1["sources"]
print(f"  joint fit: k1 {k1['value']:.4f} ({k1['note']}), sources {shares}; {r['control_points']} control points")
assert r["control_points"] == 22, r["control_points"]  # 16 tag corners and the 6 points
assert "F-test" in k1["note"], k1
# This lens has no distortion: k1 stays undetermined; when determined, the points share in it.
assert not k1["determined"] or shares.get("points", 0) > 0.2, k1
PYEOF

# Intrinsics path: 0.25 m off the plane.
$CHECK intrinsics "$TMP/s0/truth/camera.json" "$TMP/K.yml"
"$SKJUMP" calibrate --trial "$TMP/s0/trial.json" --intrinsics "$TMP/K.yml" --plane-offset 0.25 --out "$TMP/c3.json" > "$TMP/c3.txt" \
  || fail "calibrate --intrinsics: $(cat "$TMP/c3.txt")"
"$SKJUMP" calibrate --trial "$TMP/s0/trial.json" --plane-offset 0.25 --out "$TMP/c4.json" > "$TMP/c4.txt" || fail "calibrate plain offset"
ATHLETE="-5,0.5;-3,1;-1,0.8;0,0.3;2,0.5;5,-0.5"
read -r _ k_rms _ k_max < <($CHECK errors "$TMP/c3.json" "$TMP/s0/truth/camera.json" --points "$ATHLETE" --z 0.25)
read -r _ p_rms _ p_max < <($CHECK errors "$TMP/c4.json" "$TMP/s0/truth/camera.json" --points "$ATHLETE" --z 0.25)
pct=$(/usr/bin/python3 -c "import json; print(json.load(open('$TMP/c4.json'))['report']['plane_offset_scale_error_pct'])")
echo "0.25 m off the plane: intrinsics path max $k_max mm; plain homography RMS $p_rms mm (reported scale error $pct %)"
le "$k_max" 5 || fail "intrinsics path: $k_max mm > 5 mm"
le 20 "$p_rms" || fail "plain homography should be off by its scale error, is only $p_rms mm"

echo "calibrate_synth_test: all passed"
