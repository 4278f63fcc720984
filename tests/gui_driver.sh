# Sourced by the GUI tests (digitize_gui_test.sh, digitize_seeds_gui_test.sh): a private Xvfb
# display and real X mouse and key events (xdotool) sent to a skjump window, one at a time.
#
# Synchronisation: with SKJUMP_DIGITIZE_LOG=1 the windows acknowledge every handled event on
# stderr ("digitize: event N: ..."), after its work is done; each action below sends ONE X event
# and waits for its acknowledgement. No sleep stands in for a condition, so a loaded machine
# only makes a test slower; a missing acknowledgement fails after GUI_TIMEOUT s, naming it.
#
# The caller sets `tmp` (a scratch folder) before sourcing, and runs its program with
#   app_start COMMAND...   (stderr and stdout into $tmp/app.log, APP_PID set)
# Canvas pixel of image point u: X = (u - origin_u + 0.5) * S - 0.5 (vision/image_window.h).
PY=/usr/bin/python3
for tool in Xvfb xdotool $PY; do command -v "$tool" >/dev/null || { echo "FAIL: $tool is not installed"; exit 1; }; done
GUI_TIMEOUT=${DIGITIZE_TEST_TIMEOUT:-90}  # s to wait for any one acknowledgement (generous: loaded machines)
XVFB_PID=""
APP_PID=""
WID=""
PX=-1
PY_=-1
PARTIAL=""
LAST_LINE=""
gui_cleanup() {
  [ -n "$APP_PID" ] && kill "$APP_PID" 2>/dev/null || true
  [ -n "$XVFB_PID" ] && kill "$XVFB_PID" 2>/dev/null || true
  rm -rf "$tmp"
}
trap gui_cleanup EXIT
fail() { echo "FAIL: $*"; echo "--- application log (tail)"; tail -n 40 "$tmp/app.log" 2>/dev/null || true; exit 1; }

# A display of our own (-displayfd picks a free number, so parallel tests do not collide).
gui_start_display() {
  Xvfb -displayfd 3 -screen 0 1800x1100x24 -nolisten tcp 3>"$tmp/display" 2>"$tmp/xvfb.log" &
  XVFB_PID=$!
  for _ in $(seq 600); do [ -s "$tmp/display" ] && break; kill -0 "$XVFB_PID" || fail "Xvfb died"; sleep 0.1; done
  [ -s "$tmp/display" ] || fail "Xvfb gave no display"
  export DISPLAY=":$(head -n1 "$tmp/display")"
  export SKJUMP_DIGITIZE_LOG=1
  export QT_QPA_PLATFORM=xcb
  : >"$tmp/app.log"
  exec {LOGFD}<"$tmp/app.log"
}

# wait_ack REGEX: reads the log on from where the last wait stopped until a line matches REGEX
# (bash builtins only, so polling a loaded machine costs little).
wait_ack() {
  local regex=$1 waited=0 line
  while :; do
    while IFS= read -r line <&"$LOGFD"; do
      line="$PARTIAL$line"
      PARTIAL=""
      if [[ $line =~ $regex ]]; then LAST_LINE=$line; return 0; fi
    done
    PARTIAL+=$line  # a line still being written
    [ -n "$APP_PID" ] && ! kill -0 "$APP_PID" 2>/dev/null && fail "the program exited while waiting for '$regex'"
    [ "$waited" -ge $((GUI_TIMEOUT * 20)) ] && fail "no acknowledgement '$regex' within ${GUI_TIMEOUT}s"
    sleep 0.05
    waited=$((waited + 1))
  done
}

app_start() {  # app_start COMMAND...: runs it in the background, its output into the log
  "$@" >>"$tmp/app.log" 2>&1 &
  APP_PID=$!
}

# find_window NAME_REGEX X Y: waits for the visible window and puts the pointer at canvas (X, Y)
# (a spot off the image, e.g. the side panel): without a window manager, keys go there. Two
# moves, so the acknowledged one is a real motion even if the pointer was already there.
find_window() {
  WID=$(timeout "$GUI_TIMEOUT" xdotool search --sync --onlyvisible --name "$1" | head -n1) || true
  [ -n "$WID" ] || fail "no window '$1'"
  xdotool mousemove --window "$WID" "$2" "$3"
  PX=-1
  move $(($2 + 1)) $(($3 + 1))
  xdotool windowfocus --sync "$WID" 2>/dev/null || xdotool windowfocus "$WID" || true
}
key() {  # one key per call and acknowledgement
  local k
  for k in "$@"; do
    xdotool key "$k"
    wait_ack "event [0-9]+: key "
  done
}
move() {
  [ "$1" = "$PX" ] && [ "$2" = "$PY_" ] && return 0
  xdotool mousemove --window "$WID" "$1" "$2"
  wait_ack "event [0-9]+: move $1,$2\$"
  PX=$1
  PY_=$2
}
click() {
  move "$1" "$2"
  xdotool click 1
  wait_ack "event [0-9]+: click $1,$2 "
}
rclick() {
  move "$1" "$2"
  xdotool click 3
  wait_ack "event [0-9]+: right click $1,$2 "
}
drag() {
  move "$1" "$2"
  xdotool mousedown 1
  wait_ack "event [0-9]+: click $1,$2 "
  move "$3" "$4"
  xdotool mouseup 1
  wait_ack "event [0-9]+: drop $3,$4 "
}
# The state the program reported in the last acknowledgement.
expect_state() { [[ $LAST_LINE == *"$1"* ]] || fail "expected '$1' in the last acknowledgement, got: $LAST_LINE"; }
# app_wait [CODE]: waits for the program to end and checks its exit code (default 0).
app_wait() {
  local code=0 want=${1:-0}
  wait "$APP_PID" || code=$?
  APP_PID=""
  [ "$code" -eq "$want" ] || fail "the program exited with code $code, expected $want"
}
