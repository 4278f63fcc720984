#!/usr/bin/env bash
# skjump calibrate CLIP: the whole-field calibration from `skjump synth`'s calib_clip.mp4 (the 2 m
# frame carried through the field and held still at five places), checked against the truth
# landmarks of truth/frames.csv within +-5 m of the edge (<= 10 mm RMS, <= 25 mm max) for k1 -0.05
# and 0; the athlete 0.5 m off the frame's plane with --plane-offset (under 0.3 % of the distance);
# a left-side camera's clip; a single image with 6 world --points (the joint fit's table);
# --frame-position with --pose and --origin (nearest pose); --error-map; a single image with
# --lines (a file) and --lines auto; a clip where the frame never stops and one where it stops at
# one place only (fallback and warning); bad lines files (exit 2 naming the file and line).
set -u
SKJUMP="$1"
SRC="${SKJUMP_SOURCE_DIR:-$(cd "$(dirname "$0")/.." && pwd)}"
PY=/usr/bin/python3
CHECK="$PY $SRC/tests/data/calib/check_synth.py"
TMP=$(mktemp -d)
trap 'rm -rf "$TMP"' EXIT
fail() { echo "FAIL: $*"; exit 1; }
le() { $PY -c "import sys; sys.exit(0 if $1 <= $2 else 1)"; }
field() { $PY -c "import json, sys; d = json.load(open('$1'))
for k in '$2'.split('.'): d = d[int(k)] if isinstance(d, list) else d[k]
print(d)"; }

for k1 in -0.05 0; do
  S="$TMP/s$k1"
  "$SKJUMP" synth --out "$S" --width 640 --height 480 --k1 "$k1" --seed 3 --calib-clip on > /dev/null 2>&1 || fail "synth --k1 $k1"
  [ -f "$S/calib_clip.mp4" ] && [ -f "$S/truth/calib_clip.json" ] || fail "synth wrote no calib_clip.mp4 / truth/calib_clip.json"
  POSE=$($PY -c "import json; p = json.load(open('$S/truth/calib_clip.json'))['poses']; print([q['placed'] for q in p].index(True) + 1)")
  FP=$($PY -c "import json; c = json.load(open('$S/trial.json'))['truth']['frame_tag_centres_m'][0]; print('%.4f,%.4f' % tuple(c))")
  "$SKJUMP" calibrate "$S/calib_clip.mp4" --frame-position "$FP" --pose "$POSE" --out "$TMP/c$k1.json" \
    --error-map "$TMP/e$k1.png" > "$TMP/c$k1.txt" 2> "$TMP/c$k1.err" || fail "calibrate CLIP (k1 $k1): $(cat "$TMP/c$k1.txt" "$TMP/c$k1.err")"
  [ "$(field "$TMP/c$k1.json" report.method)" = "joint field fit" ] || fail "k1 $k1: not the joint fit"
  poses=$($PY -c "import json; print(len(json.load(open('$TMP/c$k1.json'))['report']['still_poses']))")
  [ "$poses" = 5 ] || fail "k1 $k1: $poses still poses found, the clip has 5"
  read -r _ rms _ max _ n _ _ _ _ < <($CHECK landmarks "$TMP/c$k1.json" "$S/truth/frames.csv" --xrange -5,5)
  k1_fit=$($PY -c "import json; p = json.load(open('$TMP/c$k1.json'))['report']['field_fit']['parameters']; print([q['value'] for q in p if q['name'] == 'k1'][0])")
  echo "clip, k1 $k1: $poses poses, k1 fitted $k1_fit; truth landmarks within +-5 m ($n): RMS $rms mm, max $max mm"
  le "$rms" 10 || fail "k1 $k1: landmark RMS $rms mm > 10 mm"
  le "$max" 25 || fail "k1 $k1: landmark max $max mm > 25 mm"
  grep -q "predicted 1-sigma position error at the athlete: .* at X -5 m, .* at X +0 m, .* at X +5 m" "$TMP/c$k1.txt" \
    || fail "k1 $k1: the summary lacks the error at the athlete: $(cat "$TMP/c$k1.txt")"
  $PY -c "import struct; d = open('$TMP/e$k1.png', 'rb').read(24); assert d[:8] == b'\x89PNG\r\n\x1a\n'; assert struct.unpack('>II', d[16:24]) == (640, 480)" \
    || fail "k1 $k1: --error-map is not a 640x480 PNG"
done

# The study's check (1.7 % at 0.5 m off the plane): the athlete 0.5 m in front of the frame's
# plane, the clip's tilted poses giving the camera, --plane-offset 0.5: under 0.3 % of the
# distance from the origin for every truth landmark 1 m or more from it within +-5 m.
"$SKJUMP" synth --out "$TMP/off" --width 640 --height 480 --k1 -0.05 --seed 3 --calib-clip on --plane-offset 0.5 > /dev/null 2>&1 \
  || fail "synth --plane-offset 0.5"
POSE_OFF=$($PY -c "import json; p = json.load(open('$TMP/off/truth/calib_clip.json'))['poses']; print([q['placed'] for q in p].index(True) + 1)")
FP_OFF=$($PY -c "import json; c = json.load(open('$TMP/off/trial.json'))['truth']['frame_tag_centres_m'][0]; print('%.4f,%.4f' % tuple(c))")
for offset in 0.5 0; do
  "$SKJUMP" calibrate "$TMP/off/calib_clip.mp4" --frame-position "$FP_OFF" --pose "$POSE_OFF" --plane-offset "$offset" \
    --out "$TMP/off$offset.json" > "$TMP/off.txt" 2>&1 || fail "calibrate CLIP --plane-offset $offset: $(cat "$TMP/off.txt")"
done
read -r _ rms _ max _ n _ _ _ _ _ pct _ mpct < <($CHECK landmarks "$TMP/off0.5.json" "$TMP/off/truth/frames.csv" --xrange -5,5 --percent)
read -r _ _ _ _ _ _ _ _ _ _ _ pct0 _ _ < <($CHECK landmarks "$TMP/off0.json" "$TMP/off/truth/frames.csv" --xrange -5,5 --percent)
echo "athlete 0.5 m off the frame's plane, --plane-offset 0.5: worst $pct % (median $mpct %) of the distance from the origin, RMS $rms mm, max $max mm; without the offset: worst $pct0 %"
le "$pct" 0.3 || fail "--plane-offset 0.5: worst error $pct % of the distance > 0.3 %"
le 3 "$pct0" || fail "without --plane-offset the 0.5 m should show as about 5 % (got $pct0 %): the check cannot fail"

# A camera on the in-run's left side: the clip's frame faces it (a half turn), the jump goes to
# the image's left; --origin places the world with X along the jump (auto direction).
"$SKJUMP" synth --out "$TMP/left" --width 640 --height 480 --k1 -0.05 --seed 3 --calib-clip on --camera-side left > /dev/null 2>&1 \
  || fail "synth --calib-clip on --camera-side left"
ORIGIN_L=$($PY -c "import json; print('%.4f,%.4f' % tuple(json.load(open('$TMP/left/trial.json'))['calibration']['origin_px']))")
"$SKJUMP" calibrate "$TMP/left/calib_clip.mp4" --origin "$ORIGIN_L" --out "$TMP/left.json" > "$TMP/left.txt" 2>&1 \
  || fail "calibrate the left-side CLIP: $(cat "$TMP/left.txt")"
read -r _ rms _ max _ n _ _ _ _ < <($CHECK landmarks "$TMP/left.json" "$TMP/left/truth/frames.csv" --xrange -5,5)
poses=$($PY -c "import json; print(len(json.load(open('$TMP/left.json'))['report']['still_poses']))")
echo "left-side clip --origin: $poses poses; truth landmarks within +-5 m ($n): RMS $rms mm, max $max mm"
[ "$poses" = 5 ] || fail "left-side clip: $poses still poses found, the clip has 5"
le "$rms" 10 || fail "left-side clip: RMS $rms mm > 10 mm"
le "$max" 25 || fail "left-side clip: max $max mm > 25 mm"

# --origin instead: the pose nearest the origin's pixel is the placed one.
S="$TMP/s-0.05"
ORIGIN=$($PY -c "import json; print('%.4f,%.4f' % tuple(json.load(open('$S/trial.json'))['calibration']['origin_px']))")
"$SKJUMP" calibrate "$S/calib_clip.mp4" --origin "$ORIGIN" --out "$TMP/co.json" > "$TMP/co.txt" 2>&1 || fail "calibrate CLIP --origin: $(cat "$TMP/co.txt")"
read -r _ rms _ max _ _ _ _ _ _ < <($CHECK landmarks "$TMP/co.json" "$S/truth/frames.csv" --xrange -5,5)
echo "clip --origin: placed pose $(grep -o 'pose [0-9]: [^(]*(placed' "$TMP/co.txt" | head -1); +-5 m RMS $rms mm, max $max mm"
le "$rms" 10 || fail "--origin: RMS $rms mm"
# --frame-position with several poses needs --pose.
"$SKJUMP" calibrate "$S/calib_clip.mp4" --frame-position "$FP" --out "$TMP/x.json" > "$TMP/x.txt" 2>&1
[ $? -eq 2 ] && grep -q -- "--pose N" "$TMP/x.txt" && [ ! -f "$TMP/x.json" ] || fail "--frame-position without --pose: $(cat "$TMP/x.txt")"

# Single image + lines. The synthetic scene's own straight edges (the barrier over the 6 m table)
# are too short to show the distortion, so the lines file holds pixels a user would pick along
# rails and posts straight in the world across the field (truth pixels + 0.3 px noise).
$CHECK lines "$S/truth/camera.json" 640 480 --noise 0.3 > "$TMP/lines.csv"
"$SKJUMP" calibrate "$S/calib.png" --origin "$ORIGIN" --lines "$TMP/lines.csv" --out "$TMP/lf.json" > "$TMP/lf.txt" 2>&1 \
  || fail "calibrate IMAGE --lines FILE: $(cat "$TMP/lf.txt")"
"$SKJUMP" calibrate "$S/calib.png" --origin "$ORIGIN" --out "$TMP/li.json" > /dev/null 2>&1 || fail "calibrate IMAGE"
read -r _ l_rms _ l_max _ _ _ _ _ _ < <($CHECK landmarks "$TMP/lf.json" "$S/truth/frames.csv" --xrange -5,5)
read -r _ i_rms _ i_max _ _ _ _ _ _ < <($CHECK landmarks "$TMP/li.json" "$S/truth/frames.csv" --xrange -5,5)
echo "single image k1 -0.05, +-5 m: with $(($(wc -l < "$TMP/lines.csv") - 1)) line pixels RMS $l_rms mm (max $l_max); image alone RMS $i_rms mm (max $i_max)"
le "$l_rms" 10 || fail "image + lines: RMS $l_rms mm > 10 mm"
le "$l_max" 25 || fail "image + lines: max $l_max mm > 25 mm"
# The single image plus 4+ world control points (posts, the edge, a landing marker: truth pixels)
# in the joint fit: k1 determined, with the points' share and standard error in the table.
$PY -c "
import subprocess, sys
w = [(-5.8995, 1.0934), (-5.8995, 2.5934), (-2.9498, 0.5467), (-2.9498, 2.0467), (0, 0), (4, -1.5)]
px = subprocess.run([sys.executable, '$SRC/tests/data/calib/check_synth.py', 'pixels', '$S/truth/camera.json',
                     ';'.join('%g,%g' % p for p in w)], capture_output=True, text=True, check=True).stdout.split()
print('u,v,x,y')
for i, (x, y) in enumerate(w): print(f'{px[2 * i]},{px[2 * i + 1]},{x},{y}')" > "$TMP/posts.csv"
"$SKJUMP" calibrate "$S/calib.png" --points "$TMP/posts.csv" --out "$TMP/pt.json" > "$TMP/pt.txt" 2>&1 || fail "calibrate IMAGE --points: $(cat "$TMP/pt.txt")"
read -r _ p_rms _ p_max _ _ _ _ _ _ < <($CHECK landmarks "$TMP/pt.json" "$S/truth/frames.csv" --xrange -5,5)
share=$($PY -c "import json; k = [p for p in json.load(open('$TMP/pt.json'))['report']['parameters'] if p['name'] == 'k1'][0]; print('%.2f %.4f %.5f' % (k['sources'].get('points', 0) if k['determined'] else -1, k['value'], k['sigma']))")
echo "single image + 6 world points (k1 -0.05): k1 share of the points, value, sigma: $share; +-5 m RMS $p_rms mm (max $p_max)"
le 0.2 "${share%% *}" || fail "image + points: the points' share in k1 is ${share%% *}"
grep -q "from points" "$TMP/pt.txt" || fail "image + points: the console table does not name the points as a source"
le "$p_max" 25 || fail "image + points: max $p_max mm"

# --lines auto: long straight edges of the picture, reported, kept in calib.json.
"$SKJUMP" calibrate "$S/calib.png" --origin "$ORIGIN" --lines auto --out "$TMP/la.json" > "$TMP/la.txt" 2> "$TMP/la.err" \
  || fail "calibrate IMAGE --lines auto: $(cat "$TMP/la.txt" "$TMP/la.err")"
found=$($PY -c "import json; print(len(json.load(open('$TMP/la.json'))['report']['lines_used']))")
grep -q "lines auto found $found long straight edge" "$TMP/la.err" && [ "$found" -ge 1 ] || fail "--lines auto: $(cat "$TMP/la.err")"
read -r _ a_rms _ a_max _ _ _ _ _ _ < <($CHECK landmarks "$TMP/la.json" "$S/truth/frames.csv" --xrange -5,5)
echo "--lines auto: $found edges (the barrier follows the in-run's curve: not all straight in the world), +-5 m RMS $a_rms mm (max $a_max)"

# A clip where the frame never stops (its carried frames only), and one where it stops once.
ffmpeg -loglevel error -i "$S/calib_clip.mp4" -vf "select='gte(mod(n\,24)\,12)',setpts=N/30/TB" -r 30 -c:v mjpeg -q:v 2 "$TMP/moving.avi" \
  || fail "ffmpeg (moving clip)"
"$SKJUMP" calibrate "$TMP/moving.avi" --origin "$ORIGIN" --out "$TMP/m.json" > "$TMP/m.txt" 2>&1 || fail "never-still clip: $(cat "$TMP/m.txt")"
grep -q "warning: the frame never stands still" "$TMP/m.txt" || fail "never-still clip: no warning: $(cat "$TMP/m.txt")"
[ "$(field "$TMP/m.json" report.method)" = "single image (fallback)" ] || fail "never-still clip: not the fallback"
ffmpeg -loglevel error -i "$S/calib_clip.mp4" -vf "select='between(n\,36\,71)',setpts=N/30/TB" -r 30 -c:v mjpeg -q:v 2 "$TMP/once.avi" \
  || fail "ffmpeg (one-pose clip)"
"$SKJUMP" calibrate "$TMP/once.avi" --origin "$ORIGIN" --out "$TMP/o.json" > "$TMP/o.txt" 2>&1 || fail "one-pose clip: $(cat "$TMP/o.txt")"
grep -q "warning: the frame stands still at one place only" "$TMP/o.txt" || fail "one-pose clip: no warning: $(cat "$TMP/o.txt")"
echo "fallback: never still -> '$(grep -o 'calibrated from its best single frame [0-9]*' "$TMP/m.txt")'; one place -> single-image fit"

# Bad lines files: exit 2, the file and line named, nothing written.
printf 'label,u,v\nedge,10,20\nedge,200,abc\nedge,300,40\n' > "$TMP/bad1.csv"
printf 'label,u,v\nedge,10,20\nedge,200,30\nrail,50,50\nrail,60,52\n' > "$TMP/bad2.csv"
printf 'label,u,v\nedge,10,20\nedge,900,30\nedge,300,40\n' > "$TMP/bad3.csv"
printf 'u,v\n10,20\n' > "$TMP/bad4.csv"
for bad in "bad1.csv:line 3" "bad2.csv:line 2 (line 'edge')" "bad3.csv:line 3" "bad4.csv:header"; do
  file=${bad%%:*} where=${bad#*:}
  "$SKJUMP" calibrate "$S/calib.png" --origin "$ORIGIN" --lines "$TMP/$file" --out "$TMP/bad.json" > "$TMP/bad.txt" 2>&1
  code=$?
  [ $code -eq 2 ] || fail "$file: exit $code, not 2: $(cat "$TMP/bad.txt")"
  grep -qF "$TMP/$file" "$TMP/bad.txt" && grep -qF "$where" "$TMP/bad.txt" || fail "$file: message does not name the file and '$where': $(cat "$TMP/bad.txt")"
  [ ! -f "$TMP/bad.json" ] || fail "$file: calib.json written"
  echo "bad lines file $file: $(head -1 "$TMP/bad.txt")"
done
echo "calibrate_clip_test: all passed"
