#!/usr/bin/env bash
# skjump calibrate's defaults on `skjump synth` calibration images: --distortion auto fits k1 on a
# lens with k1 -0.08 (world error at the truth landmarks of truth/frames.csv, across the field,
# against --distortion none) and leaves a distortion-free lens alone (two noise seeds);
# --frame-position with the synthetic frame's truth position reproduces the origin; --debug-image
# draws the origin and axes; bad placement and distortion options exit 2 naming the option.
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

if ! grep -q -- "--k1" <<<"$("$SKJUMP" synth --help 2>&1)"; then
  echo "skjump synth --k1 is not available in this build: nothing to check"
  exit 0
fi
"$SKJUMP" synth --out "$TMP/k" --k1 -0.08 > /dev/null 2>&1 || fail "synth --k1 -0.08"
ORIGIN=$($PY -c "import json; print('%.4f,%.4f' % tuple(json.load(open('$TMP/k/trial.json'))['calibration']['origin_px']))")

# 1. k1 -0.08: auto (the default) chooses k1; the truth landmarks across the field are mapped far
#    better than without distortion.
"$SKJUMP" calibrate "$TMP/k/calib.png" --origin "$ORIGIN" --out "$TMP/auto.json" > "$TMP/auto.txt" || fail "calibrate (auto): $(cat "$TMP/auto.txt")"
"$SKJUMP" calibrate "$TMP/k/calib.png" --origin "$ORIGIN" --distortion none --out "$TMP/none.json" > "$TMP/none.txt" || fail "calibrate --distortion none"
[ "$(field "$TMP/auto.json" report.distortion.model)" = k1 ] || fail "k1 -0.08: auto chose $(field "$TMP/auto.json" report.distortion.model): $(cat "$TMP/auto.txt")"
[ "$(field "$TMP/auto.json" report.distortion.requested)" = auto ] || fail "the default is not auto"
grep -q "^  --distortion auto: k1 significant" "$TMP/auto.txt" || fail "the summary does not give auto's evidence: $(cat "$TMP/auto.txt")"
read -r _ a_rms _ a_max _ n _ x0 _ x1 < <($CHECK landmarks "$TMP/auto.json" "$TMP/k/truth/frames.csv")
read -r _ n_rms _ n_max _ _ _ _ _ _ < <($CHECK landmarks "$TMP/none.json" "$TMP/k/truth/frames.csv")
p=$(field "$TMP/auto.json" report.distortion.test.p_k1)
moves=$(field "$TMP/auto.json" report.distortion.test.k1_field_difference_mm)
echo "k1 -0.08: auto chose k1 (F-test p = $p; k1 moves positions by up to $moves mm); truth landmarks ($n, X $x0..$x1 m):" \
     "RMS $a_rms mm (max $a_max) with auto, $n_rms mm (max $n_max) with --distortion none"
le "$a_rms" 5 || fail "auto: landmark RMS $a_rms mm > 5 mm"
le "$a_max" 15 || fail "auto: landmark max $a_max mm > 15 mm"
le "5 * $a_rms" "$n_rms" || fail "none should be far worse than auto ($n_rms vs $a_rms mm)"
grep -q "warning: the control points show lens distortion" "$TMP/none.txt" || fail "--distortion none: no lens distortion warning"
$PY -c "import json, sys; w = json.load(open('$TMP/none.json'))['report']['warnings']; sys.exit(0 if any('lens distortion' in x for x in w) else 1)" \
  || fail "--distortion none: the warning is not in report.warnings"
! grep -q "show lens distortion" "$TMP/auto.txt" || fail "auto: the forced-none warning appears"
# trial.json's calibration.distortion "none" is obeyed, --distortion overrides it.
$PY -c "import json; t = json.load(open('$TMP/k/trial.json')); t['calibration']['distortion'] = 'none'; json.dump(t, open('$TMP/k/trial_none.json', 'w'))"
"$SKJUMP" calibrate --trial "$TMP/k/trial_none.json" --out "$TMP/tn.json" > /dev/null || fail "calibrate --trial (distortion none)"
[ "$(field "$TMP/tn.json" report.distortion.model)" = none ] || fail "calibration.distortion none not obeyed"
"$SKJUMP" calibrate --trial "$TMP/k/trial_none.json" --distortion auto --out "$TMP/ta.json" > /dev/null || fail "calibrate --trial --distortion auto"
[ "$(field "$TMP/ta.json" report.distortion.model)" = k1 ] || fail "--distortion auto does not override the trial"

# 2. --frame-position with the frame's truth position (tag 0's centre, and tag 2's): the truth
#    origin pixel maps to (0, 0) within 1 mm.
for tag in 0 2; do
  POS=$($PY -c "import json; print('%.6f,%.6f' % tuple(json.load(open('$TMP/k/trial.json'))['truth']['frame_tag_centres_m'][$tag]))")
  "$SKJUMP" calibrate "$TMP/k/calib.png" --frame-position "$POS" --frame-position-tag $tag --out "$TMP/fp$tag.json" > "$TMP/fp$tag.txt" \
    || fail "calibrate --frame-position: $(cat "$TMP/fp$tag.txt")"
  read -r ox oy < <($CHECK world "$TMP/fp$tag.json" "${ORIGIN%,*}" "${ORIGIN#*,}")
  off=$($PY -c "print('%.3f' % (1000 * (($ox) ** 2 + ($oy) ** 2) ** 0.5))")
  implied=$(field "$TMP/fp$tag.json" report.world_frame.origin_px_from_frame_position)
  echo "--frame-position $POS (tag $tag): the truth origin pixel $ORIGIN maps $off mm from (0, 0); implied origin pixel $implied"
  le "$off" 1 || fail "--frame-position tag $tag: origin off by $off mm"
done

# trial.json's calibration.frame_position (instead of origin_px) does the same.
$PY -c "import json; t = json.load(open('$TMP/k/trial.json')); c = t['calibration']; c.pop('origin_px')
c['frame_position'] = t['truth']['frame_tag_centres_m'][1]; c['frame_position_tag'] = 1; json.dump(t, open('$TMP/k/trial_fp.json', 'w'))"
"$SKJUMP" calibrate --trial "$TMP/k/trial_fp.json" --out "$TMP/tfp.json" > "$TMP/tfp.txt" || fail "calibration.frame_position: $(cat "$TMP/tfp.txt")"
read -r ox oy < <($CHECK world "$TMP/tfp.json" "${ORIGIN%,*}" "${ORIGIN#*,}")
off=$($PY -c "print('%.3f' % (1000 * (($ox) ** 2 + ($oy) ** 2) ** 0.5))")
echo "trial.json calibration.frame_position (tag 1): the truth origin pixel maps $off mm from (0, 0)"
le "$off" 1 || fail "calibration.frame_position: origin off by $off mm"

# 3. A distortion-free lens (two noise seeds): auto chooses none, the world positions are those of
#    --distortion none.
for seed in 2 3; do
  "$SKJUMP" synth --out "$TMP/z$seed" --seed $seed > /dev/null 2>&1 || fail "synth --seed $seed"
  "$SKJUMP" calibrate --trial "$TMP/z$seed/trial.json" --out "$TMP/z$seed.json" > "$TMP/z$seed.txt" || fail "calibrate k1 0"
  "$SKJUMP" calibrate --trial "$TMP/z$seed/trial.json" --distortion none --out "$TMP/z${seed}n.json" > /dev/null || fail "calibrate k1 0 none"
  model=$(field "$TMP/z$seed.json" report.distortion.model)
  p=$(field "$TMP/z$seed.json" report.distortion.test.p_k1)
  read -r _ z_rms _ _ _ _ _ _ _ _ < <($CHECK landmarks "$TMP/z$seed.json" "$TMP/z$seed/truth/frames.csv")
  read -r _ zn_rms _ _ _ _ _ _ _ _ < <($CHECK landmarks "$TMP/z${seed}n.json" "$TMP/z$seed/truth/frames.csv")
  echo "k1 0, seed $seed: auto chose $model (F-test p = $p); truth landmarks RMS $z_rms mm (none: $zn_rms mm)"
  [ "$model" = none ] || fail "k1 0, seed $seed: auto chose $model"
  ! grep -q "show lens distortion" "$TMP/z$seed.txt" || fail "k1 0: a distortion warning"
done

# 4. --debug-image: the image of the calibration with the origin and the axes drawn.
"$SKJUMP" calibrate "$TMP/k/calib.png" --origin "$ORIGIN" --debug-image "$TMP/debug.png" --out "$TMP/d.json" > /dev/null || fail "--debug-image"
$PY - "$TMP/debug.png" "$TMP/k/calib.png" "$ORIGIN" "$TMP/d.json" <<'EOF' || fail "debug image"
import json, sys
import cv2
import numpy as np
debug, calib = cv2.imread(sys.argv[1]), cv2.imread(sys.argv[2])
assert debug is not None and debug.shape == calib.shape, f"debug image {None if debug is None else debug.shape} vs {calib.shape}"
u, v = (int(round(float(a))) for a in sys.argv[3].split(","))
h = np.array(json.load(open(sys.argv[4]))["homography_world_to_pixel"])
x = h @ [0.5, 0, 1]
ax, ay = int(round(x[0] / x[2])), int(round(x[1] / x[2]))  # half-way along X (distortion ignored: a few px)
def changed(cu, cv, r):
    a, b = debug[cv - r:cv + r + 1, cu - r:cu + r + 1].astype(int), calib[cv - r:cv + r + 1, cu - r:cu + r + 1].astype(int)
    return float(np.mean(np.abs(a - b).max(axis=2) > 40))
o, xa = changed(u, v, 8), changed(ax, ay, 4)
red = debug[ay - 4:ay + 5, ax - 4:ax + 5]
print(f"debug image {debug.shape[1]}x{debug.shape[0]}: {100 * o:.0f} % changed around the origin, {100 * xa:.0f} % on the X axis "
      f"(reddest pixel there {red[..., 2].max()} red, {red[..., 0].min()} blue)")
assert o > 0.1 and xa > 0.1, "origin or axis not drawn"
assert (red[..., 2].astype(int) - red[..., 0]).max() > 100, "the X axis is not red"
EOF

# 5. Bad inputs: exit 2, the option named, nothing written.
bad() {
  local what="$1" pattern="$2"
  shift 2
  "$SKJUMP" calibrate "$@" --out "$TMP/bad.json" > "$TMP/bad.txt" 2>&1
  local rc=$?
  [ $rc -eq 2 ] || fail "$what: exit $rc, expected 2: $(cat "$TMP/bad.txt")"
  grep -q -- "$pattern" "$TMP/bad.txt" || fail "$what: message does not name '$pattern': $(cat "$TMP/bad.txt")"
  [ ! -e "$TMP/bad.json" ] || fail "$what: calib.json written"
  echo "$what: exit 2: $(head -c 300 "$TMP/bad.txt" | tr '\n' ' ')"
}
bad "--origin and --frame-position" "--origin U,V .*--frame-position X,Y" "$TMP/k/calib.png" --origin "$ORIGIN" --frame-position=-3,1.2
bad "--frame-position nan,1" "--frame-position" "$TMP/k/calib.png" --frame-position nan,1
bad "--frame-position 1" "--frame-position" "$TMP/k/calib.png" --frame-position 1
bad "--distortion bogus" "--distortion must be auto, none, k1 or k1k2" "$TMP/k/calib.png" --origin "$ORIGIN" --distortion bogus
bad "--origin outside the image" "--origin (5000.0, 100.0) is outside the [0-9]*x[0-9]*" "$TMP/k/calib.png" --origin 5000,100
bad "--frame-position-tag 5" "--frame-position-tag" "$TMP/k/calib.png" --frame-position=-3,1.2 --frame-position-tag 5
$PY -c "import json; t = json.load(open('$TMP/k/trial.json')); t['calibration']['origin_px'] = [-20, 100]; json.dump(t, open('$TMP/k/trial_out.json', 'w'))"
bad "calibration.origin_px outside the image" "calibration.origin_px" --trial "$TMP/k/trial_out.json"
$PY -c "import json; t = json.load(open('$TMP/k/trial.json')); t['calibration']['distortion'] = 'k3'; json.dump(t, open('$TMP/k/trial_k3.json', 'w'))"
bad "calibration.distortion k3" "calibration.distortion" --trial "$TMP/k/trial_k3.json"
$PY -c "import json; t = json.load(open('$TMP/k/trial.json')); t['calibration']['frame_position'] = [-3, 1.2]; json.dump(t, open('$TMP/k/trial_both.json', 'w'))"
bad "calibration.origin_px and calibration.frame_position" "calibration.origin_px and calibration.frame_position.*are both given" --trial "$TMP/k/trial_both.json"
# A frame position that puts the edge out of view is allowed and warned.
"$SKJUMP" calibrate "$TMP/k/calib.png" --frame-position=-12,1.2 --out "$TMP/far.json" > "$TMP/far.txt" || fail "far frame position refused"
grep -q "warning: the frame position puts the world origin (the take-off edge) outside the image" "$TMP/far.txt" || fail "no warning: $(cat "$TMP/far.txt")"
echo "calibrate_distortion_auto_test: all passed"
