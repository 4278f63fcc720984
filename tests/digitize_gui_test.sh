#!/usr/bin/env bash
# skjump digitize under Xvfb, driven by real X mouse and key events (xdotool): places, drags,
# deletes points, steps frames, undoes, saves, quits, resumes; the saved pixel coordinates must
# equal the clicked ones (canvas -> image mapping u = (X + 0.5) / scale - 0.5) to 0.5 px.
set -euo pipefail
SKJUMP=${1:?usage: digitize_gui_test.sh path/to/skjump}
for tool in Xvfb xdotool ffmpeg; do command -v "$tool" >/dev/null || { echo "FAIL: $tool is not installed"; exit 1; }; done
tmp=$(mktemp -d)
XVFB_PID=""
APP_PID=""
cleanup() {
  [ -n "$APP_PID" ] && kill "$APP_PID" 2>/dev/null || true
  [ -n "$XVFB_PID" ] && kill "$XVFB_PID" 2>/dev/null || true
  rm -rf "$tmp"
}
trap cleanup EXIT

ffmpeg -v error -f lavfi -i testsrc=size=640x480:rate=240 -frames:v 30 -pix_fmt yuv420p "$tmp/clip.mp4"

# A display of our own (-displayfd picks a free number, so parallel tests do not collide).
Xvfb -displayfd 3 -screen 0 1800x1100x24 -nolisten tcp 3>"$tmp/display" 2>"$tmp/xvfb.log" &
XVFB_PID=$!
for _ in $(seq 100); do [ -s "$tmp/display" ] && break; sleep 0.1; done
export DISPLAY=":$(head -n1 "$tmp/display")"
export SKJUMP_DIGITIZE_LOG=1
export QT_QPA_PLATFORM=xcb

OUT="$tmp/landmarks.csv"
WID=""
start_app() {
  "$SKJUMP" digitize "$tmp/clip.mp4" --out "$OUT" --scale 2 >>"$tmp/app.log" 2>&1 &
  APP_PID=$!
  WID=""
  for _ in $(seq 200); do
    WID=$(xdotool search --onlyvisible --name '^skjump digitize$' 2>/dev/null | head -n1 || true)
    [ -n "$WID" ] && break
    kill -0 "$APP_PID" 2>/dev/null || { echo "FAIL: digitize exited early"; cat "$tmp/app.log"; exit 1; }
    sleep 0.1
  done
  [ -n "$WID" ] || { echo "FAIL: no digitize window"; cat "$tmp/app.log"; exit 1; }
  sleep 1
  xdotool windowfocus --sync "$WID" 2>/dev/null || xdotool windowfocus "$WID"
  sleep 0.3
}
key() { xdotool key --delay 60 "$@"; sleep 0.35; }
click() { xdotool mousemove --window "$WID" "$1" "$2"; sleep 0.15; xdotool click 1; sleep 0.35; }
drag() {
  xdotool mousemove --window "$WID" "$1" "$2"; sleep 0.15
  xdotool mousedown 1; sleep 0.15
  xdotool mousemove --window "$WID" $(( ($1 + $3) / 2 )) $(( ($2 + $4) / 2 )); sleep 0.15
  xdotool mousemove --window "$WID" "$3" "$4"; sleep 0.15
  xdotool mouseup 1; sleep 0.35
}
quit_app() {
  key Escape
  for _ in $(seq 100); do kill -0 "$APP_PID" 2>/dev/null || break; sleep 0.1; done
  if kill -0 "$APP_PID" 2>/dev/null; then echo "FAIL: digitize did not quit on Esc"; cat "$tmp/app.log"; exit 1; fi
  wait "$APP_PID" || { echo "FAIL: digitize exited with an error"; cat "$tmp/app.log"; exit 1; }
  APP_PID=""
}

# Session 1 -------------------------------------------------------------------------------
start_app
key h                      # hide the help overlay
key 1; click 101 81        # shoulder, frame 0 -> (50.25, 40.25)
key 2; click 201 161       # hip -> (100.25, 80.25)
key 3; click 301 241       # knee -> (150.25, 120.25)
drag 201 161 221 175       # move the hip -> (110.25, 87.25)
key 3; key x               # delete the knee
key d; key d               # frame 2
key 4; click 401 301       # ankle -> (200.25, 150.25)
key e; key a               # frame 11
key 5; click 51 401        # toe -> (25.25, 200.25)
key 6; click 600 300       # ski_tip, then undone
key u
key s                      # save
key p                      # screenshot of the canvas
quit_app

# Session 2: resumes at frame 11 with ski_tip selected -------------------------------------
start_app
grep -q "resuming at frame 11" "$tmp/app.log" || { echo "FAIL: did not resume at frame 11"; cat "$tmp/app.log"; exit 1; }
click 701 501              # ski_tip (still selected) at frame 11 -> (350.25, 250.25)
key g 2 0 Return           # jump to frame 20
key 7; click 1001 601      # ski_tail -> (500.25, 300.25)
key s
quit_app

ls "$OUT".screenshot-11.png >/dev/null || { echo "FAIL: no screenshot"; exit 1; }
/usr/bin/python3 - "$OUT" <<'PY'
import csv, math, sys
rows = {int(float(r["frame"])): r for r in csv.DictReader(open(sys.argv[1]))}
expected = {
    (0, "shoulder"): (50.25, 40.25), (0, "hip"): (110.25, 87.25), (0, "knee"): None,
    (2, "ankle"): (200.25, 150.25), (11, "toe"): (25.25, 200.25),
    (11, "ski_tip"): (350.25, 250.25), (20, "ski_tail"): (500.25, 300.25),
}
failures = []
for (frame, name), want in expected.items():
    row = rows.get(frame)
    if row is None:
        failures.append(f"frame {frame} missing"); continue
    u, v = row[name + "_u"], row[name + "_v"]
    if want is None:
        if u != "" or v != "": failures.append(f"{name} in frame {frame} should be deleted, is {u},{v}")
        continue
    if u == "":
        failures.append(f"{name} in frame {frame} missing"); continue
    err = math.hypot(float(u) - want[0], float(v) - want[1])
    print(f"frame {frame:2d} {name:9s} saved ({float(u):.2f}, {float(v):.2f}) clicked {want} error {err:.3f} px")
    if err > 0.5: failures.append(f"{name} in frame {frame}: error {err:.3f} px")
# Nothing else was placed.
placed = sum(1 for r in rows.values() for k, v in r.items() if k.endswith("_u") and v != "")
if placed != 6: failures.append(f"{placed} points saved, expected 6")
for f in failures: print("FAIL:", f)
sys.exit(1 if failures else 0)
PY
echo "digitize GUI test passed"
