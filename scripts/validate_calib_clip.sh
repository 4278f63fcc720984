#!/usr/bin/env bash
# The whole-field calibration over lenses and scenes (issue 16; not CI): for k1 in
# {-0.1, -0.05, -0.03, 0, +0.03} and several seeds, `skjump synth --calib-clip on` then
# `skjump calibrate calib_clip.mp4` (frame position and placed pose from the truth), and the
# world error of the truth landmarks within +-5 m of the edge (tests/data/calib/check_synth.py).
# Prints one row per trial and the median / 95th percentile / worst of the RMS and max errors;
# exits 1 when a trial exceeds 10 mm RMS or 25 mm max.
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
for k1 in -0.1 -0.05 -0.03 0 0.03; do
  for seed in $(seq 1 "$SEEDS"); do
    S="$TMP/s"
    rm -rf "$S"
    "$SKJUMP" synth --out "$S" --width "$W" --height "$H" --k1 "$k1" --seed "$seed" --calib-clip on > /dev/null 2>&1 || { echo "synth k1 $k1 seed $seed failed"; continue; }
    POSE=$($PY -c "import json; p = json.load(open('$S/truth/calib_clip.json'))['poses']; print([q['placed'] for q in p].index(True) + 1)")
    FP=$($PY -c "import json; c = json.load(open('$S/trial.json'))['truth']['frame_tag_centres_m'][0]; print('%.4f,%.4f' % tuple(c))")
    if ! "$SKJUMP" calibrate "$S/calib_clip.mp4" --frame-position "$FP" --pose "$POSE" --out "$TMP/c.json" --force > "$TMP/c.txt" 2>&1; then
      echo "k1 $k1 seed $seed: calibrate failed: $(tail -2 "$TMP/c.txt")"; echo "$k1 $seed 999 999" >> "$TMP/rows"; continue
    fi
    read -r _ rms _ max _ n _ _ _ _ < <($CHECK landmarks "$TMP/c.json" "$S/truth/frames.csv" --width "$W" --height "$H" --xrange -5,5)
    k1_fit=$($PY -c "import json; p = json.load(open('$TMP/c.json'))['report']['field_fit']['parameters']; print('%.4f' % [q['value'] for q in p if q['name'] == 'k1'][0])")
    printf "k1 %+5.2f seed %d: k1 fitted %+.4f, %d landmarks within +-5 m: RMS %6.2f mm, max %6.2f mm\n" "$k1" "$seed" "$k1_fit" "$n" "$rms" "$max"
    echo "$k1 $seed $rms $max" >> "$TMP/rows"
  done
done
$PY - "$TMP/rows" <<'PY'
import sys
import numpy as np
rows = [l.split() for l in open(sys.argv[1]) if l.strip()]
rms = np.array([float(r[2]) for r in rows]); mx = np.array([float(r[3]) for r in rows])
for name, v in (("RMS", rms), ("max", mx)):
    print(f"{name}: median {np.median(v):.2f} mm, 95th {np.percentile(v, 95):.2f} mm, worst {v.max():.2f} mm over {len(v)} trials")
sys.exit(0 if (rms <= 10).all() and (mx <= 25).all() else 1)
PY
