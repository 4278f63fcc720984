#!/usr/bin/env bash
# skjump calibrate IMAGE --pick-lines FILE under Xvfb (tests/gui_driver.sh: real X events, each
# acknowledged): on a synthetic calibration image with lens distortion (k1 -0.05), five lines
# straight in the world (two rails, a stay, two posts: their truth pixels, from check_synth.py
# lines) are clicked at 5 points each, n between lines, Enter. FILE must hold the clicked points
# (label,u,v, within the click's quantisation of the truth), calib.json must come from the joint
# fit with those lines, and the truth landmarks within +-5 m must be within 10 mm RMS / 25 mm
# max. Also: n on a line of 2 points and Enter before 3 are refused, u undoes a click, Esc exits 2
# with nothing written, no display exits 2, --lines with --pick-lines exits 2.
set -euo pipefail
SKJUMP=${1:?usage: calibrate_pick_lines_gui_test.sh path/to/skjump}
HERE=$(cd "$(dirname "$0")" && pwd)
tmp=$(mktemp -d)
. "$HERE/gui_driver.sh"
CHECK="$PY $HERE/data/calib/check_synth.py"

"$SKJUMP" synth --out "$tmp/trial" --width 640 --height 480 --k1 -0.05 --seed 3 >/dev/null 2>&1 || fail "synth"
IMAGE="$tmp/trial/calib.png"
ORIGIN=$($PY -c "import json, sys; print('%.4f,%.4f' % tuple(json.load(open(sys.argv[1]))['calibration']['origin_px']))" "$tmp/trial/trial.json")
grep -q -- "--pick-lines" <<<"$("$SKJUMP" calibrate --help)" || fail "calibrate --help does not list --pick-lines"
# The points to click: 5 per line, spread along it (truth pixels, no noise).
$CHECK lines "$tmp/trial/truth/camera.json" 640 480 --noise 0 > "$tmp/truth_lines.csv"
$PY - "$tmp/truth_lines.csv" > "$tmp/targets.txt" <<'PY'
import csv, sys
lines = {}
for row in csv.DictReader(open(sys.argv[1])):
    lines.setdefault(row["label"], []).append((float(row["u"]), float(row["v"])))
for label, pts in lines.items():
    for k in range(5):
        u, v = pts[round(k * (len(pts) - 1) / 4)]
        print(label.replace(" ", "_"), u, v)
PY

echo "no display, and --lines with --pick-lines: exit 2, nothing written"
code=0
env -u DISPLAY -u WAYLAND_DISPLAY "$SKJUMP" calibrate "$IMAGE" --origin "$ORIGIN" --pick-lines "$tmp/none.csv" --out "$tmp/none.json" \
  >"$tmp/nodisplay.txt" 2>&1 || code=$?
[ "$code" -eq 2 ] && grep -q "no display: --pick-lines needs a window" "$tmp/nodisplay.txt" || fail "no display: exit $code, $(cat "$tmp/nodisplay.txt")"
code=0
"$SKJUMP" calibrate "$IMAGE" --origin "$ORIGIN" --pick-lines "$tmp/none.csv" --lines auto --out "$tmp/none.json" >"$tmp/both.txt" 2>&1 || code=$?
[ "$code" -eq 2 ] && grep -q "not both" "$tmp/both.txt" || fail "--lines with --pick-lines: exit $code, $(cat "$tmp/both.txt")"
[ ! -e "$tmp/none.json" ] && [ ! -e "$tmp/none.csv" ] || fail "an output was written"

gui_start_display
W=640
open_pick() {  # open_pick OUT LINES: the calibrate command, waiting for its window
  app_start "$SKJUMP" calibrate "$IMAGE" --origin "$ORIGIN" --pick-lines "$2" --out "$1"
  wait_ack "event [0-9]+: ready frame 0 view scale [0-9.]+ origin [-0-9.]+,[-0-9.]+; click along line 1 \(0 points\)$"
  [[ $LAST_LINE =~ view\ scale\ ([0-9.]+)\ origin\ ([-0-9.]+),([-0-9.]+) ]] || fail "no view in: $LAST_LINE"
  S=${BASH_REMATCH[1]} OU=${BASH_REMATCH[2]} OV=${BASH_REMATCH[3]}
  find_window '^skjump pick lines$' "$($PY -c "print(round($W * $S) + 150)")" 40
}
canvas() { $PY -c "print(round(($1 - $OU + 0.5) * $S - 0.5), round(($2 - $OV + 0.5) * $S - 0.5))"; }

echo "session 1: five lines of five points, with refused n / Enter and an undo"
open_pick "$tmp/calib.json" "$tmp/lines.csv"
: > "$tmp/clicked.txt"
previous=""
count=0
while read -r label u v; do
  if [ -n "$previous" ] && [ "$label" != "$previous" ]; then key n; expect_state "click along line"; fi
  read -r X Y < <(canvas "$u" "$v")
  click "$X" "$Y"
  count=$((count + 1))
  if [ "$count" -eq 2 ]; then
    key n; expect_state "placed 2 line 1"       # refused: line 1 has 2 points
    key Return; expect_state "placed 2 line 1"  # refused: not accepted with 2 points
    read -r X2 Y2 < <(canvas "$u + 30" "$v + 20")
    click "$X2" "$Y2"; key u; expect_state "placed 2 line 1"  # a stray click, undone
  fi
  echo "$label $($PY -c "print((($X + 0.5) / $S + $OU - 0.5), (($Y + 0.5) / $S + $OV - 0.5))")" >> "$tmp/clicked.txt"
  previous=$label
done < "$tmp/targets.txt"
xdotool key Return
wait_ack "event [0-9]+: accepted frame 0:"
app_wait 0
grep -q "wrote the picked lines to $tmp/lines.csv" "$tmp/app.log" || fail "no 'wrote the picked lines' message"
$PY - "$tmp/lines.csv" "$tmp/clicked.txt" "$tmp/targets.txt" "$S" <<'PY' || fail "the lines file is not the clicked points"
import csv, math, sys
rows = list(csv.DictReader(open(sys.argv[1])))
clicked = [l.split() for l in open(sys.argv[2])]
targets = [l.split() for l in open(sys.argv[3])]
s = float(sys.argv[4])
assert len(rows) == len(clicked) == 25, (len(rows), len(clicked))
labels = [r["label"] for r in rows]
assert labels == [f"line {i // 5 + 1}" for i in range(25)], labels
e_click = max(math.dist((float(r["u"]), float(r["v"])), (float(c[1]), float(c[2]))) for r, c in zip(rows, clicked))
e_true = max(math.dist((float(r["u"]), float(r["v"])), (float(t[1]), float(t[2]))) for r, t in zip(rows, targets))
print(f"  lines file: 5 lines x 5 points; {e_click:.4f} px from the clicks, {e_true:.3f} px from the truth pixels")
sys.exit(0 if e_click < 1e-3 and e_true <= 0.5 / s * math.sqrt(2) + 1e-6 else 1)
PY
[ "$(jq -r .report.method "$tmp/calib.json")" = "joint field fit" ] || fail "calib.json is not the joint fit"
[ "$(jq -r '.report.lines_used | length' "$tmp/calib.json")" = 5 ] || fail "calib.json does not use the 5 lines"
jq -r '.report.lines_used[0].source' "$tmp/calib.json" | grep -q "lines.csv:2" || fail "the lines' source is not the picked file"
read -r _ rms _ max _ n _ _ _ _ < <($CHECK landmarks "$tmp/calib.json" "$tmp/trial/truth/frames.csv" --xrange -5,5)
k1=$(jq -r '.report.field_fit.parameters[] | select(.name == "k1") | "\(.value) +- \(.sigma)"' "$tmp/calib.json")
echo "  picked lines, k1 $k1 (truth -0.05): truth landmarks within +-5 m ($n): RMS $rms mm, max $max mm"
$PY -c "import sys; sys.exit(0 if $rms <= 10 and $max <= 25 else 1)" || fail "picked lines: RMS $rms mm / max $max mm above 10 / 25 mm"

echo "session 2: Esc -> exit 2, nothing written"
open_pick "$tmp/cancel.json" "$tmp/cancel.csv"
read -r X Y < <(canvas 100 100)
click "$X" "$Y"
xdotool key Escape
wait_ack "event [0-9]+: cancelled \(Esc\)"
app_wait 2
grep -q "digitising cancelled, nothing written" "$tmp/app.log" || fail "Esc: no 'digitising cancelled, nothing written'"
[ ! -e "$tmp/cancel.json" ] && [ ! -e "$tmp/cancel.csv" ] || fail "Esc: an output was written"
echo "calibrate pick lines GUI test passed"
