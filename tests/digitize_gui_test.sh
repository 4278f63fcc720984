#!/usr/bin/env bash
# skjump digitize under Xvfb, driven by real X mouse and key events (xdotool): places, drags,
# deletes (x and right click) points, steps 1/10 frames and jumps, selects landmarks, zooms
# around the cursor, undoes, saves, quits (Esc and SIGTERM) and resumes, tracks forward and
# backward from the current frame, toggles the help overlay and the trajectories. The saved
# pixel coordinates must equal the clicked ones (canvas -> image: u = (X + 0.5) / S + origin - 0.5)
# to 0.5 px.
#
# Synchronisation (tests/gui_driver.sh): each action sends ONE X event and waits for the
# digitiser's acknowledgement, printed once the work it triggers (autosave included) is done.
set -euo pipefail
SKJUMP=${1:?usage: digitize_gui_test.sh path/to/skjump}
command -v ffmpeg >/dev/null || { echo "FAIL: ffmpeg is not installed"; exit 1; }
tmp=$(mktemp -d)
. "$(dirname "$0")/gui_driver.sh"

# A smooth random texture (the "athlete") sliding 2 px per frame to the left over a plain
# background: a feature at u in frame n is at u - 2 (m - n) in frame m, which checks the
# tracking keys against truth.
$PY - "$tmp/object.png" <<'PY'
import sys, numpy as np, cv2
rng = np.random.default_rng(4)
tex = cv2.GaussianBlur(rng.random((240, 260)).astype(np.float32), (0, 0), 3.0)
tex = (tex - tex.mean()) / tex.std() * 45 + 150
cv2.imwrite(sys.argv[1], np.clip(tex, 0, 255).astype(np.uint8))
PY
ffmpeg -v error -f lavfi -i color=c=0x505050:s=640x480:r=240 -framerate 240 -loop 1 -i "$tmp/object.png" \
  -filter_complex "[0][1]overlay=x='310-2*n':y=120,format=yuv420p" -frames:v 60 -c:v libx264 -crf 10 "$tmp/clip.mp4"

# The help text lists the keys.
"$SKJUMP" digitize --help >"$tmp/help.txt"
for k in "1-7" "drag" "delete" "next / previous frame" "10 frames" "jump to a frame" "track forward / backward" \
         "undo" "save" "zoom around the cursor" "trajectories" "quit"; do
  grep -q -- "$k" "$tmp/help.txt" || fail "digitize --help does not list '$k'"
done

gui_start_display
start_app() {  # start_app OUT [options...]
  app_start "$SKJUMP" digitize "$tmp/clip.mp4" --out "$@" --scale 2
  wait_ack "event [0-9]+: ready"
  find_window '^skjump digitize$' 1400 900
}
finish_app() { app_wait 0; }  # after Esc or a signal
quit_app() {
  xdotool key Escape
  wait_ack "event [0-9]+: quit \(Esc\)"
  finish_app
}
# check FILE "FRAME NAME U V" | "FRAME NAME none" ...: points of a landmark file (0.5 px).
check() {
  $PY - "$@" <<'PY' || fail "check $*"
import csv, math, sys
path = sys.argv[1]
rows = {int(float(r["frame"])): r for r in csv.DictReader(open(path))}
bad = []
for spec in sys.argv[2:]:
    frame, name, *want = spec.split()
    row = rows.get(int(frame), {})
    u, v = row.get(name + "_u", ""), row.get(name + "_v", "")
    if want == ["none"]:
        if u not in ("", None): bad.append(f"{name} in frame {frame} should be empty, is {u},{v}")
        continue
    want = tuple(map(float, want))
    if u in ("", None):
        bad.append(f"{name} in frame {frame} missing"); continue
    err = math.hypot(float(u) - want[0], float(v) - want[1])
    print(f"  {path.split('/')[-1]:26s} frame {int(frame):2d} {name:9s} saved ({float(u):.3f}, {float(v):.3f}) "
          f"clicked {want} error {err:.3f} px")
    if err > 0.5: bad.append(f"{name} in frame {frame}: error {err:.3f} px > 0.5 px")
for b in bad: print(f"  {path}: {b}")
sys.exit(1 if bad else 0)
PY
}
count_points() { $PY -c "
import csv, sys
print(sum(1 for r in csv.DictReader(open(sys.argv[1])) for k, v in r.items() if k.endswith('_u') and v != ''))" "$1"; }

OUT="$tmp/landmarks.csv"
AUTO="$OUT.autosave.csv"

echo "session 1: place, drag, delete, step, zoom, undo, save, Esc"
start_app "$OUT"
key p; cp "$OUT.screenshot-0.png" "$tmp/help_on.png"
key h; key p; cp "$OUT.screenshot-0.png" "$tmp/help_off.png"
grep -q "help hidden" "$tmp/app.log" || fail "help overlay not toggled"
$PY - "$tmp/help_on.png" "$tmp/help_off.png" <<'PY' || fail "help overlay not drawn"
import sys, cv2
import numpy as np
on, off = (cv2.imread(p, cv2.IMREAD_GRAYSCALE)[12:270, 12:470] for p in sys.argv[1:3])
# Shown: the frame darkened behind white lines of text; hidden: the plain frame.
text_on, text_off = int((on > 200).sum()), int((off > 200).sum())
print(f"  help overlay: median grey {np.median(on):.0f} shown, {np.median(off):.0f} hidden; "
      f"{text_on} vs {text_off} text pixels")
sys.exit(0 if np.median(on) < 0.7 * np.median(off) and text_on > 2000 and text_off < 100 else 1)
PY
key 1; expect_state "landmark shoulder"
click 101 81                 # shoulder, frame 0 -> (50.25, 40.25)
check "$AUTO" "0 shoulder 50.25 40.25"   # autosaved by the time the click is acknowledged
key 2; click 201 161         # hip -> (100.25, 80.25)
key 3; click 301 241         # knee -> (150.25, 120.25)
check "$AUTO" "0 knee 150.25 120.25"
drag 201 161 221 175         # move the hip -> (110.25, 87.25)
check "$AUTO" "0 hip 110.25 87.25"
key 3; key x                 # delete the knee with x
check "$AUTO" "0 knee none"
click 301 241; rclick 301 241   # place it again, delete it with a right click
check "$AUTO" "0 knee none"
key d; key d; expect_state "frame 2 "
key 4; click 401 301         # ankle, frame 2 -> (200.25, 150.25)
key e; expect_state "frame 12 "
key a; expect_state "frame 11 "
key 5; click 51 401          # toe -> (25.25, 200.25)
key 6; click 600 300         # ski_tip, then undone
check "$AUTO" "11 ski_tip 299.75 149.75"
key u
check "$AUTO" "11 ski_tip none"
# Zoom 2x around the cursor at canvas (401, 301), i.e. image (200.25, 150.25): that point stays
# under the cursor, so S = 4 and origin = (200.75, 150.75) - (401.5, 301.5) / 4 = (100.375, 75.375).
move 401 301; key equal; expect_state "zoom 2"
key 1; click 601 401         # shoulder, frame 11 -> (601.5 / 4 + 99.875, 401.5 / 4 + 74.875) = (250.25, 175.25)
key 0; expect_state "zoom 1"
key 6                        # ski_tip selected when quitting
key s; key p
[ -s "$OUT.screenshot-11.png" ] || fail "no screenshot"
quit_app
check "$OUT" "0 shoulder 50.25 40.25" "0 hip 110.25 87.25" "0 knee none" "2 ankle 200.25 150.25" \
  "11 toe 25.25 200.25" "11 shoulder 250.25 175.25" "11 ski_tip none"
[ "$(count_points "$OUT")" -eq 5 ] || fail "session 1 saved $(count_points "$OUT") points, expected 5"

echo "session 2: resume at frame 11 with ski_tip, jump, place, end by SIGTERM without saving"
start_app "$OUT"
grep -q "resuming at frame 11 (ski_tip)" "$tmp/app.log" || fail "did not resume at frame 11 with ski_tip"
click 701 501                # ski_tip, frame 11 -> (350.25, 250.25)
key g 2 0 Return; expect_state "frame 20 "
key q; expect_state "frame 10 "
key e; expect_state "frame 20 "
key 7; click 1001 601        # ski_tail, frame 20 -> (500.25, 300.25)
kill -TERM "$APP_PID"
wait_ack "event [0-9]+: quit \(signal\)"
finish_app
check "$AUTO" "20 ski_tail 500.25 300.25" "11 ski_tip 350.25 250.25"  # autosaved, not yet in OUT
check "$OUT" "20 ski_tail none"

echo "session 3: resume at frame 20, save, Esc"
start_app "$OUT"
grep -q "resuming at frame 20 (ski_tail)" "$tmp/app.log" || fail "did not resume at frame 20 with ski_tail"
key s
quit_app
check "$OUT" "11 ski_tip 350.25 250.25" "20 ski_tail 500.25 300.25" "11 shoulder 250.25 175.25" "0 hip 110.25 87.25"
[ "$(count_points "$OUT")" -eq 7 ] || fail "saved $(count_points "$OUT") points, expected 7"

echo "session 4: track forward and backward from frame 30, trajectories, undo"
TRK="$tmp/tracked.csv"
start_app "$TRK"
key h
key g 3 0 Return; expect_state "frame 30 "
key 1; click 601 401         # shoulder, frame 30 -> (300.25, 200.25)
key 2; click 801 521         # hip -> (400.25, 260.25)
key f
key b
$PY - "$TRK.autosave.csv" <<'PY' || fail "tracking forward/backward from frame 30"
import csv, math, sys
rows = {int(float(r["frame"])): r for r in csv.DictReader(open(sys.argv[1]))}
errors, missing = [], 0
for f in range(60):
    for name, (u0, v0) in (("shoulder", (300.25, 200.25)), ("hip", (400.25, 260.25))):
        r = rows.get(f, {})
        if r.get(name + "_u", "") == "": missing += 1; continue
        errors.append(math.hypot(float(r[name + "_u"]) - (u0 - 2 * (f - 30)), float(r[name + "_v"]) - v0))
rms = math.sqrt(sum(e * e for e in errors) / len(errors)) if errors else float("nan")
print(f"  tracked {len(errors)} of 120 points, {missing} missing, RMS {rms:.3f} px, max {max(errors):.3f} px vs truth")
sys.exit(0 if missing <= 4 and rms < 0.5 and max(errors) < 1.0 else 1)
PY
key p; cp "$TRK.screenshot-30.png" "$tmp/traj_on.png"
key t; key p; cp "$TRK.screenshot-30.png" "$tmp/traj_off.png"
# The shoulder's trajectory is the row Y = 401 from X = 2 * 360.75 - 0.5 down to 2 * 242.75 - 0.5.
$PY - "$tmp/traj_on.png" "$tmp/traj_off.png" <<'PY' || fail "trajectories not drawn"
import sys, cv2, numpy as np
on, off = (cv2.imread(p).astype(int) for p in sys.argv[1:3])
band = (slice(399, 404), slice(500, 585))  # left of the point's circle, clear of its label
changed = (np.abs(on[band] - off[band]).sum(axis=2) > 60).any(axis=0).mean()
print(f"  trajectory: {changed:.0%} of the columns along the shoulder's path changed")
sys.exit(0 if changed > 0.9 else 1)
PY
key u                        # undo the backward tracking
key s
quit_app
$PY - "$TRK" <<'PY' || fail "undo of tracking"
import csv, sys
rows = {int(float(r["frame"])): r for r in csv.DictReader(open(sys.argv[1]))}
before = [f for f in rows if f < 30]
after = [f for f in rows if f > 30 and rows[f]["shoulder_u"] != ""]
print(f"  after undo: {len(before)} frames before 30, {len(after)} tracked after 30")
sys.exit(0 if not before and len(after) >= 27 else 1)
PY
check "$TRK" "30 shoulder 300.25 200.25" "30 hip 400.25 260.25"
echo "digitize GUI test passed"
