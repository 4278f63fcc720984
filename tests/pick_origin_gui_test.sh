#!/usr/bin/env bash
# skjump calibrate IMAGE --pick-origin under Xvfb (tests/gui_driver.sh: real X events, each
# acknowledged): on a synthetic calibration image, whose take-off edge pixel is known
# (trial.json calibration.origin_px, the truth camera's projection of the world origin), a first
# click off the edge, then zoom 4x around the edge with = (as +) and a click on its true pixel (which
# moves the point), Enter. calib.json's origin must be the clicked point (0.001 px) and within
# 0.5 px of the truth; the world error at the edge is printed. The same with --trial (its
# calibration image). Also: Esc -> exit 2 with nothing
# written, no display -> exit 2, --origin with --pick-origin -> exit 2.
set -euo pipefail
SKJUMP=${1:?usage: pick_origin_gui_test.sh path/to/skjump}
HERE=$(cd "$(dirname "$0")" && pwd)
tmp=$(mktemp -d)
. "$HERE/gui_driver.sh"

"$SKJUMP" synth --out "$tmp/trial" >/dev/null 2>&1 || fail "synth"
IMAGE="$tmp/trial/calib.png"
read -r TU TV < <($PY -c "import json, sys; print(*json.load(open(sys.argv[1]))['calibration']['origin_px'])" "$tmp/trial/trial.json")
echo "true take-off edge pixel: ($TU, $TV)"
W=$(jq -r '.image_size[0]' "$tmp/trial/truth/camera.json")  # image width (px): the side panel is right of it
grep -q -- "--pick-origin" <<<"$("$SKJUMP" calibrate --help)" || fail "calibrate --help does not list --pick-origin"

echo "no display, and --origin with --pick-origin: exit 2, nothing written"
code=0
env -u DISPLAY -u WAYLAND_DISPLAY "$SKJUMP" calibrate "$IMAGE" --pick-origin --out "$tmp/none.json" >"$tmp/nodisplay.txt" 2>&1 || code=$?
[ "$code" -eq 2 ] || fail "no display: exit code $code, expected 2"
grep -q "no display: --pick-origin needs a window" "$tmp/nodisplay.txt" || fail "no display: message was: $(cat "$tmp/nodisplay.txt")"
code=0
"$SKJUMP" calibrate "$IMAGE" --pick-origin --origin 1,2 --out "$tmp/none.json" >"$tmp/both.txt" 2>&1 || code=$?
[ "$code" -eq 2 ] && grep -q "not both" "$tmp/both.txt" || fail "--origin with --pick-origin: exit $code, $(cat "$tmp/both.txt")"
[ ! -e "$tmp/none.json" ] || fail "an output was written"

gui_start_display
# open_pick COMMAND...: runs a command with --pick-origin, waiting for its window.
open_pick() {
  app_start "$@"
  wait_ack "event [0-9]+: ready frame 0 view scale [0-9.]+ origin [-0-9.]+,[-0-9.]+; click the take-off edge$"
  read_view
  find_window '^skjump pick point$' "$($PY -c "print(round($W * $S) + 150)")" 40
}
# start_pick OUT [INPUT...]: the calibrate command (on IMAGE by default).
start_pick() {
  local out=$1
  shift
  open_pick "$SKJUMP" calibrate "${@:-$IMAGE}" --pick-origin --out "$out"
}
read_view() {  # the view's mapping from the last acknowledgement: S, OU, OV
  [[ $LAST_LINE =~ view\ scale\ ([0-9.]+)\ origin\ ([-0-9.]+),([-0-9.]+) ]] || fail "no view in: $LAST_LINE"
  S=${BASH_REMATCH[1]} OU=${BASH_REMATCH[2]} OV=${BASH_REMATCH[3]}
}
canvas() { $PY -c "print(round(($1 - $OU + 0.5) * $S - 0.5), round(($2 - $OV + 0.5) * $S - 0.5))"; }

echo "session 1: click off the edge, zoom in 4x on it, click it, Enter"
start_pick "$tmp/calib.json"
read -r X Y < <(canvas "$TU + 10" "$TV - 8")
click "$X" "$Y"; expect_state "-> take-off edge ("
read -r X Y < <(canvas "$TU" "$TV")
move "$X" "$Y"
S0=$S
key equal; expect_state "view scale $($PY -c "print('%g' % (2 * $S0))") "
key equal; read_view
echo "  zoomed: display scale x zoom = $S, view origin ($OU, $OV)"
[ "$S" = "$($PY -c "print('%g' % (4 * $S0))")" ] || fail "two + should zoom the ${S0}x view 4 times, got $S"
read -r X Y < <(canvas "$TU" "$TV")
click "$X" "$Y"; expect_state "-> take-off edge ("   # moves the point
xdotool key Return
wait_ack "event [0-9]+: accepted frame 0:"
app_wait 0
$PY - "$tmp/calib.json" "$TU" "$TV" "$X" "$Y" "$S" "$OU" "$OV" <<'PY' || fail "origin"
import json, math, sys
calib = json.load(open(sys.argv[1]))
tu, tv, x, y, s, ou, ov = map(float, sys.argv[2:])
got = calib["report"]["world_frame"]["origin_px"]
clicked = ((x + 0.5) / s + ou - 0.5, (y + 0.5) / s + ov - 0.5)
e_click, e_true = math.dist(got, clicked), math.dist(got, (tu, tv))
print(f"  calib.json origin ({got[0]:.4f}, {got[1]:.4f}) px: {e_click:.4f} px from the clicked point, "
      f"{e_true:.4f} px from the truth")
sys.exit(0 if e_click < 1e-3 and e_true <= 0.5 else 1)
PY
read -r _ rms _ _ < <($PY "$HERE/data/calib/check_synth.py" errors "$tmp/calib.json" "$tmp/trial/truth/camera.json" --points "0,0")
echo "  world error at the take-off edge: $rms mm"

echo "session 2: --trial: the trial's calibration image, one click at the display scale, Enter"
start_pick "$tmp/calib_trial.json" --trial "$tmp/trial/trial.json"
read -r X Y < <(canvas "$TU" "$TV")
click "$X" "$Y"
xdotool key Return
wait_ack "event [0-9]+: accepted frame 0:"
app_wait 0
$PY - "$tmp/calib_trial.json" "$TU" "$TV" "$S" <<'PY' || fail "origin picked with --trial"
import json, math, sys
got = json.load(open(sys.argv[1]))["report"]["world_frame"]["origin_px"]
e, q = math.dist(got, (float(sys.argv[2]), float(sys.argv[3]))), 0.5 / float(sys.argv[4])
print(f"  calib.json origin ({got[0]:.4f}, {got[1]:.4f}) px: {e:.4f} px from the truth ({q:.3f} px quantisation per axis)")
sys.exit(0 if e <= q * math.sqrt(2) + 1e-6 else 1)
PY

echo "session 3: Esc -> exit 2, nothing written"
start_pick "$tmp/cancel.json"
xdotool key Escape
wait_ack "event [0-9]+: cancelled \(Esc\)"
app_wait 2
grep -q "digitising cancelled, nothing written" "$tmp/app.log" || fail "Esc: no 'digitising cancelled, nothing written'"
[ ! -e "$tmp/cancel.json" ] || fail "Esc: calib.json was written"
echo "session 4: skjump analyze --video ... --pick-origin (the new-recording form): one click at the display scale, a completed analysis"
$PY -c "import json, sys; json.dump(json.load(open(sys.argv[1]))['athlete'], open(sys.argv[2], 'w'))" \
  "$tmp/trial/trial.json" "$tmp/trial/athlete.json"
R="$tmp/results"
open_pick "$SKJUMP" analyze --video "$tmp/trial/video.mp4" --calib-image "$IMAGE" --athlete "$tmp/trial/athlete.json" \
  --force-csv "$tmp/trial/force.csv" --pick-origin --no-overlay --out "$R"
read -r X Y < <(canvas "$TU" "$TV")
click "$X" "$Y"
xdotool key Return
wait_ack "event [0-9]+: accepted frame 0:"
app_wait 0
$PY - "$R/trial.json" "$TU" "$TV" "$S" <<'PY' || fail "analyze --pick-origin: trial.json"
import json, math, sys
c = json.load(open(sys.argv[1]))["calibration"]
e, q = math.dist(c["origin_px"], (float(sys.argv[2]), float(sys.argv[3]))), 0.5 / float(sys.argv[4])
print(f"  analyze trial.json origin_px {c['origin_px']} ({c.get('origin_source')}): {e:.4f} px from the truth")
sys.exit(0 if e <= q * math.sqrt(2) + 1e-3 and "pick-origin" in c.get("origin_source", "") else 1)
PY
$PY "$HERE/data/analysis/check_results.py" "$R" "$R/trial.json" "$tmp/trial/truth" || fail "analyze --pick-origin: results off the truth"
code=0
"$SKJUMP" analyze --video "$tmp/trial/video.mp4" --calib-image "$IMAGE" --athlete "$tmp/trial/athlete.json" --pick-origin \
  --origin 1,2 --out "$tmp/both" >"$tmp/both.txt" 2>&1 || code=$?
[ "$code" -eq 2 ] && grep -q -- "--pick-origin" "$tmp/both.txt" && [ ! -e "$tmp/both" ] \
  || fail "analyze --origin with --pick-origin: exit $code, $(cat "$tmp/both.txt")"

echo "pick origin GUI test passed"
