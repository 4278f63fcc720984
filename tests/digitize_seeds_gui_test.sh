#!/usr/bin/env bash
# skjump track --digitize under Xvfb (tests/gui_driver.sh: real X events, each acknowledged):
# on a trial without joint markers the window opens on a frame chosen automatically (where the
# truth has all seven landmarks in view), prompts the landmarks by name in order, and the user
# clicks the TRUE pixels of that frame (truth/frames.csv). The seeds written (--seeds-out) must
# be the clicked points (to 0.001 px) and the truth within the click quantisation (0.5/S px at
# display scale S); tracking from them must then match the truth as from the synthetic seeds
# (RMS <= 2 px). Also: stepping frames, undo (Backspace), Enter refused before seven points,
# an eighth click refused, Esc -> exit 2 with nothing written, no display -> exit 2.
set -euo pipefail
SKJUMP=${1:?usage: digitize_seeds_gui_test.sh path/to/skjump}
HERE=$(cd "$(dirname "$0")" && pwd)
tmp=$(mktemp -d)
. "$HERE/gui_driver.sh"
NAMES="shoulder hip knee ankle toe ski_tip ski_tail"

"$SKJUMP" synth --out "$tmp/trial" --markers off >/dev/null 2>&1 || fail "synth --markers off"
VIDEO="$tmp/trial/video.mp4"
W=$(jq -r '.image_size[0]' "$tmp/trial/truth/camera.json")  # image width (px): the side panel is right of it
"$SKJUMP" track --help >"$tmp/help.txt"
for k in --digitize --seeds-out; do grep -q -- "$k" "$tmp/help.txt" || fail "track --help does not list $k"; done

echo "no display: exit 2, the message says what to do, nothing written"
code=0
env -u DISPLAY -u WAYLAND_DISPLAY "$SKJUMP" track "$VIDEO" --digitize --out "$tmp/none.csv" >"$tmp/nodisplay.txt" 2>&1 || code=$?
[ "$code" -eq 2 ] || fail "no display: exit code $code, expected 2"
grep -q "no display: --digitize needs a window (set DISPLAY or run under xvfb-run); give --seeds FILE instead" "$tmp/nodisplay.txt" \
  || fail "no display: message was: $(cat "$tmp/nodisplay.txt")"
[ ! -e "$tmp/none.csv" ] || fail "no display: an output was written"

gui_start_display
# start_seeds OUT SEEDS_OUT: the track command, waiting for its window; sets FRAME, S, OU, OV.
start_seeds() {
  app_start "$SKJUMP" track "$VIDEO" --digitize --out "$1" --seeds-out "$2"
  wait_ack "event [0-9]+: ready frame [0-9]+ view scale [0-9.]+ origin [-0-9.]+,[-0-9.]+; click the shoulder$"
  [[ $LAST_LINE =~ ready\ frame\ ([0-9]+)\ view\ scale\ ([0-9.]+)\ origin\ ([-0-9.]+),([-0-9.]+) ]] || fail "ready line: $LAST_LINE"
  FRAME=${BASH_REMATCH[1]} S=${BASH_REMATCH[2]} OU=${BASH_REMATCH[3]} OV=${BASH_REMATCH[4]}
  grep -q "digitize: seed frame $FRAME (" "$tmp/app.log" || fail "the chosen frame $FRAME was not printed"
  # The side panel, right of the image ($W px wide at scale S).
  local ready=$LAST_LINE
  find_window '^skjump digitize seeds$' "$($PY -c "print(round($W * $S) + 150)")" 40
  LAST_LINE=$ready  # the prompt shown (pointer moves do not change it)
}
# canvas NAME: the canvas pixel nearest to the landmark's truth pixel in frame FRAME.
canvas() {
  $PY - "$tmp/trial/truth/frames.csv" "$FRAME" "$1" "$S" "$OU" "$OV" <<'PY'
import csv, sys
path, frame, name, s, ou, ov = sys.argv[1], int(sys.argv[2]), sys.argv[3], *map(float, sys.argv[4:])
row = next(r for r in csv.DictReader(open(path)) if int(r["frame"]) == frame)
u, v = float(row[name + "_u"]), float(row[name + "_v"])
print(round((u - ou + 0.5) * s - 0.5), round((v - ov + 0.5) * s - 0.5))
PY
}
click_landmark() {  # click_landmark NAME: checks the prompt names it, clicks its truth pixel
  [[ $LAST_LINE == *"; click the ${1//_/ }" ]] || fail "expected the prompt 'click the ${1//_/ }', got: $LAST_LINE"
  read -r X Y < <(canvas "$1")
  echo "$1 $X $Y" >>"$tmp/clicks.txt"
  click "$X" "$Y"
  expect_state "-> $1 ("
}

echo "session 1: the chosen frame, step away and back, click the seven truth pixels, Enter"
OUT="$tmp/landmarks.csv"
SEEDS="$tmp/seeds.csv"
: >"$tmp/clicks.txt"
start_seeds "$OUT" "$SEEDS"
echo "  opened on frame $FRAME at display scale $S"
$PY - "$tmp/trial/truth/frames.csv" "$FRAME" <<'PY' || fail "the chosen frame $FRAME does not show the whole athlete"
import csv, sys
row = next(r for r in csv.DictReader(open(sys.argv[1])) if int(r["frame"]) == int(sys.argv[2]))
names = "shoulder hip knee ankle toe ski_tip ski_tail".split()
hidden = [n for n in names if row[n + "_visible"] != "1"]
print(f"  truth on frame {sys.argv[2]}: hidden landmarks {hidden or 'none'}")
sys.exit(1 if hidden else 0)
PY
key d; expect_state "frame $((FRAME + 1)) "
key e; expect_state "frame $((FRAME + 11)) "
key q; key a; expect_state "frame $FRAME "
for name in shoulder hip; do click_landmark "$name"; done
key BackSpace; expect_state "placed 1/7"          # undo the hip
sed -i '$d' "$tmp/clicks.txt"
click_landmark hip
click_landmark knee
key Return; expect_state "placed 3/7"             # Enter before seven points is refused
for name in ankle toe ski_tip ski_tail; do click_landmark "$name"; done
expect_state "; all placed: Enter accepts"
click 20 20; expect_state "refused (all placed)"  # an eighth click
xdotool key Return
wait_ack "event [0-9]+: accepted frame $FRAME:"
app_wait 0
grep -q "digitize: seeds on frame $FRAME:" "$tmp/app.log" || fail "the accepted seeds were not printed"
$PY - "$SEEDS" "$tmp/trial/truth/frames.csv" "$FRAME" "$S" "$OU" "$OV" "$tmp/clicks.txt" <<'PY' || fail "seeds"
import csv, math, sys
seeds, truth, frame, s, ou, ov, clicks = sys.argv[1], sys.argv[2], int(sys.argv[3]), *map(float, sys.argv[4:7]), sys.argv[7]
rows = list(csv.DictReader(open(seeds)))
bad = [] if len(rows) == 1 and int(float(rows[0]["frame"])) == frame else [f"expected one row for frame {frame}, got {len(rows)}"]
t = next(r for r in csv.DictReader(open(truth)) if int(r["frame"]) == frame)
for line in open(clicks):
    name, x, y = line.split()
    want = ((int(x) + 0.5) / s + ou - 0.5, (int(y) + 0.5) / s + ov - 0.5)  # the clicked point
    got = (float(rows[0][name + "_u"]), float(rows[0][name + "_v"]))
    true = (float(t[name + "_u"]), float(t[name + "_v"]))
    e_click, e_true = math.dist(got, want), max(abs(got[0] - true[0]), abs(got[1] - true[1]))
    print(f"  {name:9s} seed ({got[0]:8.3f}, {got[1]:8.3f})  clicked-point error {e_click:.4f} px  "
          f"truth error {e_true:.3f} px (quantisation {0.5 / s:.3f})")
    if e_click > 1e-3: bad.append(f"{name}: seed {got} is not the clicked point {want}")
    if e_true > 0.5 / s + 1e-6: bad.append(f"{name}: seed {got} is {e_true:.3f} px from the truth {true}")
for b in bad: print("  " + b)
sys.exit(1 if bad else 0)
PY
rows=$($PY -c "import csv, sys; print(sum(1 for _ in csv.DictReader(open(sys.argv[1]))))" "$OUT")
echo "  tracked: $rows rows in landmarks.csv"
[ "$rows" -ge 100 ] || fail "tracking from the clicked seeds wrote $rows rows"
$PY "$HERE/vision/compare_landmarks.py" "$OUT" "$tmp/trial/truth/frames.csv" --names shoulder,hip,knee,ski_tip,ski_tail --rms 2.0 \
  || fail "tracking from the clicked seeds is off the truth"

echo "session 2: Esc after one point -> exit 2, nothing written"
start_seeds "$tmp/cancel.csv" "$tmp/cancel_seeds.csv"
click_landmark shoulder
xdotool key Escape
wait_ack "event [0-9]+: cancelled \(Esc\)"
app_wait 2
grep -q "digitising cancelled, nothing written" "$tmp/app.log" || fail "Esc: no 'digitising cancelled, nothing written'"
[ ! -e "$tmp/cancel.csv" ] && [ ! -e "$tmp/cancel_seeds.csv" ] || fail "Esc: something was written"
echo "session 3: skjump analyze --video ... --digitize (the new-recording form): seven clicks, a completed analysis"
# On the same trial without joint markers (the case --digitize is for): tracked from the
# clicked seeds by the limb model, the posture must meet the analysis bounds.
$PY - "$tmp/trial" <<'PY'
import json, sys
t = sys.argv[1]
trial = json.load(open(f"{t}/trial.json"))
json.dump(trial["athlete"], open(f"{t}/athlete.json", "w"))
open(f"{t}/origin.txt", "w").write("%.4f,%.4f" % tuple(trial["calibration"]["origin_px"]))
PY
R="$tmp/results"
: >"$tmp/clicks.txt"
app_start "$SKJUMP" analyze --video "$VIDEO" --calib-image "$tmp/trial/calib.png" --athlete "$tmp/trial/athlete.json" \
  --force-csv "$tmp/trial/force.csv" --origin "$(cat "$tmp/trial/origin.txt")" --digitize --no-overlay --out "$R"
wait_ack "event [0-9]+: ready frame [0-9]+ view scale [0-9.]+ origin [-0-9.]+,[-0-9.]+; click the shoulder$"
[[ $LAST_LINE =~ ready\ frame\ ([0-9]+)\ view\ scale\ ([0-9.]+)\ origin\ ([-0-9.]+),([-0-9.]+) ]] || fail "ready line: $LAST_LINE"
FRAME=${BASH_REMATCH[1]} S=${BASH_REMATCH[2]} OU=${BASH_REMATCH[3]} OV=${BASH_REMATCH[4]}
ready=$LAST_LINE
find_window '^skjump digitize seeds$' "$($PY -c "print(round($W * $S) + 150)")" 40
LAST_LINE=$ready
for name in $NAMES; do click_landmark "$name"; done
xdotool key Return
wait_ack "event [0-9]+: accepted frame $FRAME:"
app_wait 0
$PY - "$R" "$FRAME" "$S" "$OU" "$OV" "$tmp/clicks.txt" <<'PY' || fail "analyze --digitize: seeds or trial.json"
import csv, json, math, sys
r, frame, s, ou, ov, clicks = sys.argv[1], int(sys.argv[2]), *map(float, sys.argv[3:6]), sys.argv[6]
trial = json.load(open(f"{r}/trial.json"))
bad = []
if trial.get("seeds_source", {}).get("method") != "digitized" or trial["seeds_source"].get("frame") != frame:
    bad.append(f"trial.json seeds_source is {trial.get('seeds_source')}, expected digitized on frame {frame}")
row = next(csv.DictReader(open(f"{r}/seeds.csv")))
for line in open(clicks):
    name, x, y = line.split()
    want = ((int(x) + 0.5) / s + ou - 0.5, (int(y) + 0.5) / s + ov - 0.5)
    got = (float(row[name + "_u"]), float(row[name + "_v"]))
    if math.dist(got, want) > 1e-3: bad.append(f"{name}: seed {got} is not the clicked point {want}")
results = json.load(open(f"{r}/results.json"))
if not results.get("takeoff_posture"): bad.append("no take-off posture: " + str(results.get("takeoff_posture_error")))
print(f"  analyze --digitize: seeds on frame {frame} equal the clicks; take-off posture computed")
for b in bad: print("  " + b)
sys.exit(1 if bad else 0)
PY
$PY "$HERE/data/analysis/check_results.py" "$R" "$R/trial.json" "$tmp/trial/truth" || fail "analyze --digitize: posture off the truth"

echo "digitize seeds GUI test passed"
