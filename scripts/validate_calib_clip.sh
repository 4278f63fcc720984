#!/usr/bin/env bash
# The whole-field calibration over lenses and scenes (issue 16; not CI): for k1 in
# {-0.1, -0.05, -0.03, 0, +0.03} and several seeds, `skjump synth --calib-clip on`, then
#  - the clip alone: `skjump calibrate calib_clip.mp4` (frame position and placed pose from the truth);
#  - the single image plus the in-run's lines: `calibrate calib.png --lines FILE` (rails, posts and
#    a stay straight in the world, truth pixels + 0.3 px noise, as a user would pick them);
#  - the single image alone: its predicted 1-sigma error at the athlete (X -5, 0, +5 m, Y 1 m)
#    against the measured error there (the prediction's honesty, RMS over the trials, per X);
# each scored by the world error of the truth landmarks within +-5 m of the edge
# (tests/data/calib/check_synth.py). Then the study's 0.5 m check (the athlete 0.5 m in front of
# the frame's plane, --plane-offset 0.5) and a left-side camera's clip, one seed each.
# Prints one row per trial and the median / 95th percentile / worst of the RMS and max errors;
# exits 1 when a trial exceeds 10 mm RMS or 25 mm max, the 0.5 m check exceeds 0.3 % of the
# distance, or the prediction is off by more than a factor 2.
# Usage: scripts/validate_calib_clip.sh [SKJUMP] [SEEDS (default 3)] [WIDTHxHEIGHT (default 640x480)]
set -u
SKJUMP="${1:-build/apps/skjump}"
SEEDS="${2:-3}"
SIZE="${3:-640x480}"
SRC="$(cd "$(dirname "$0")/.." && pwd)"
PY=/usr/bin/python3
CHECK="$PY $SRC/tests/data/calib/check_synth.py"
TMP=$(mktemp -d)
trap 'rm -rf "$TMP"' EXIT
W=${SIZE%x*} H=${SIZE#*x}
: > "$TMP/rows"
: > "$TMP/lines_rows"
: > "$TMP/honesty"
for k1 in -0.1 -0.05 -0.03 0 0.03; do
  for seed in $(seq 1 "$SEEDS"); do
    S="$TMP/s"
    rm -rf "$S"
    "$SKJUMP" synth --out "$S" --width "$W" --height "$H" --k1 "$k1" --seed "$seed" --calib-clip on > /dev/null 2>&1 || { echo "synth k1 $k1 seed $seed failed"; continue; }
    POSE=$($PY -c "import json; p = json.load(open('$S/truth/calib_clip.json'))['poses']; print([q['placed'] for q in p].index(True) + 1)")
    FP=$($PY -c "import json; c = json.load(open('$S/trial.json'))['truth']['frame_tag_centres_m'][0]; print('%.4f,%.4f' % tuple(c))")
    ORIGIN=$($PY -c "import json; print('%.4f,%.4f' % tuple(json.load(open('$S/trial.json'))['calibration']['origin_px']))")
    if ! "$SKJUMP" calibrate "$S/calib_clip.mp4" --frame-position "$FP" --pose "$POSE" --out "$TMP/c.json" --force > "$TMP/c.txt" 2>&1; then
      echo "k1 $k1 seed $seed: calibrate failed: $(tail -2 "$TMP/c.txt")"; echo "$k1 $seed 999 999" >> "$TMP/rows"; continue
    fi
    read -r _ rms _ max _ n _ _ _ _ < <($CHECK landmarks "$TMP/c.json" "$S/truth/frames.csv" --width "$W" --height "$H" --xrange -5,5)
    k1_fit=$($PY -c "import json; p = json.load(open('$TMP/c.json'))['report']['field_fit']['parameters']; print('%.4f' % [q['value'] for q in p if q['name'] == 'k1'][0])")
    printf "k1 %+5.2f seed %d: clip: k1 fitted %+.4f, %d landmarks within +-5 m: RMS %6.2f mm, max %6.2f mm\n" "$k1" "$seed" "$k1_fit" "$n" "$rms" "$max"
    echo "$k1 $seed $rms $max" >> "$TMP/rows"
    # The single image plus the lines.
    $CHECK lines "$S/truth/camera.json" "$W" "$H" --noise 0.3 > "$TMP/lines.csv"
    if "$SKJUMP" calibrate "$S/calib.png" --origin "$ORIGIN" --lines "$TMP/lines.csv" --out "$TMP/l.json" --force > "$TMP/l.txt" 2>&1; then
      read -r _ rms _ max _ n _ _ _ _ < <($CHECK landmarks "$TMP/l.json" "$S/truth/frames.csv" --width "$W" --height "$H" --xrange -5,5)
    else
      echo "k1 $k1 seed $seed: image + lines failed: $(tail -2 "$TMP/l.txt")"; rms=999 max=999
    fi
    printf "k1 %+5.2f seed %d: image + lines: RMS %6.2f mm, max %6.2f mm\n" "$k1" "$seed" "$rms" "$max"
    echo "$k1 $seed $rms $max" >> "$TMP/lines_rows"
    # The single image alone: predicted against measured at the athlete.
    "$SKJUMP" calibrate "$S/calib.png" --origin "$ORIGIN" --out "$TMP/i.json" --force > "$TMP/i.txt" 2>&1 || { echo "image alone failed"; continue; }
    predicted=$(grep -o "predicted 1-sigma position error at the athlete: .*" "$TMP/i.txt" | head -1 | $PY -c "import re, sys; print(' '.join(re.findall(r'([0-9.]+) mm at X', sys.stdin.read())))")
    measured=""
    for x in -5 0 5; do
      read -r _ _ _ e < <($CHECK errors "$TMP/i.json" "$S/truth/camera.json" --points "$x,1")
      measured="$measured $e"
    done
    distortion=$($PY -c "import json; d = json.load(open('$TMP/i.json'))['report']['distortion']; print(d['model'] if isinstance(d, dict) else d)")
    echo "k1 $k1 seed $seed: image alone ($distortion): predicted $predicted mm, measured$measured mm at X -5, 0, +5 m"
    echo "$k1 $distortion $predicted $measured" >> "$TMP/honesty"
  done
done

# The study's 0.5 m check, and a left-side camera.
S="$TMP/off"
"$SKJUMP" synth --out "$S" --width "$W" --height "$H" --k1 -0.05 --seed 1 --calib-clip on --plane-offset 0.5 > /dev/null 2>&1
POSE=$($PY -c "import json; p = json.load(open('$S/truth/calib_clip.json'))['poses']; print([q['placed'] for q in p].index(True) + 1)")
FP=$($PY -c "import json; c = json.load(open('$S/trial.json'))['truth']['frame_tag_centres_m'][0]; print('%.4f,%.4f' % tuple(c))")
"$SKJUMP" calibrate "$S/calib_clip.mp4" --frame-position "$FP" --pose "$POSE" --plane-offset 0.5 --out "$TMP/o.json" --force > /dev/null 2>&1
read -r _ _ _ _ _ _ _ _ _ _ _ pct _ mpct < <($CHECK landmarks "$TMP/o.json" "$S/truth/frames.csv" --width "$W" --height "$H" --xrange -5,5 --percent)
echo "athlete 0.5 m in front of the frame's plane, --plane-offset 0.5: worst $pct %, median $mpct % of the distance from the origin (goal < 0.3 %)"
S="$TMP/left"
"$SKJUMP" synth --out "$S" --width "$W" --height "$H" --k1 -0.05 --seed 1 --calib-clip on --camera-side left > /dev/null 2>&1
ORIGIN=$($PY -c "import json; print('%.4f,%.4f' % tuple(json.load(open('$S/trial.json'))['calibration']['origin_px']))")
"$SKJUMP" calibrate "$S/calib_clip.mp4" --origin "$ORIGIN" --out "$TMP/left.json" --force > /dev/null 2>&1
read -r _ lrms _ lmax _ _ _ _ _ _ < <($CHECK landmarks "$TMP/left.json" "$S/truth/frames.csv" --width "$W" --height "$H" --xrange -5,5)
echo "left-side camera, clip --origin: RMS $lrms mm, max $lmax mm"

$PY - "$TMP/rows" "$TMP/lines_rows" "$TMP/honesty" "$pct" <<'PY'
import sys
import numpy as np
ok = True
for title, path in (("clip alone", sys.argv[1]), ("image + lines", sys.argv[2])):
    rows = [l.split() for l in open(path) if l.strip()]
    rms = np.array([float(r[2]) for r in rows]); mx = np.array([float(r[3]) for r in rows])
    for name, v in (("RMS", rms), ("max", mx)):
        print(f"{title}: {name}: median {np.median(v):.2f} mm, 95th {np.percentile(v, 95):.2f} mm, worst {v.max():.2f} mm over {len(v)} trials")
    ok &= bool((rms <= 10).all() and (mx <= 25).all())
# Honesty: RMS of the predicted sigmas against RMS of the measured errors, per X, over the trials
# whose distortion was found (the prediction covers the fitted model's noise, not a missed lens).
rows = [l.split() for l in open(sys.argv[3]) if l.strip()]
for fitted in (True, False):
    sel = [r for r in rows if (r[1] != "none") == fitted and len(r) == 8]
    if not sel:
        continue
    p = np.array([[float(a) for a in r[2:5]] for r in sel]); m = np.array([[float(a) for a in r[5:8]] for r in sel])
    ratio = np.sqrt((p ** 2).mean(0)) / np.sqrt((m ** 2).mean(0))
    label = "distortion fitted" if fitted else "no distortion fitted"
    print(f"image alone, {label} ({len(sel)} trials): predicted / measured RMS at X -5, 0, +5 m: " + ", ".join(f"{r:.2f}" for r in ratio))
    if fitted:
        ok &= bool(((ratio >= 0.5) & (ratio <= 2)).all())
ok &= float(sys.argv[4] or "nan") < 0.3  # NaN (the check did not run) fails
sys.exit(0 if ok else 1)
PY
