#!/usr/bin/env bash
# The exit and output promise of the README (exit 0/2/1, atomic outputs, nothing replaced without
# --force) under concurrency, interruption and hostile input (issue 18's reproductions), as a user
# meets them: two runs to one --out, a file created in the output folder during a run, kill -TERM
# and kill -9 mid-run then a rerun, outputs that clash, and hostile input files and options. Each
# case checks the exit code, that the message names the file/field/option, and that nothing was
# lost, changed or left behind (no *.tmp-* temporaries; checksums of the inputs kept).
set -uo pipefail
skjump="$1"
src="${SKJUMP_SOURCE_DIR:-$(cd "$(dirname "$0")/.." && pwd)}"
py=/usr/bin/python3
work=$(mktemp -d)
pids=()
cleanup() { for p in "${pids[@]}"; do kill -9 "$p" 2>/dev/null; done; rm -rf "$work"; }
trap cleanup EXIT
cd "$work" || exit 1
failures=0 cases=0
fail() { echo "FAIL: $*"; failures=$((failures + 1)); }
pass() { cases=$((cases + 1)); }

# expect CODE PATTERN -- command...: the exit code and a pattern (grep -E) of its stderr.
expect() {
  local code="$1" pattern="$2"; shift 3
  local rc=0
  "$@" >"$work/out.txt" 2>"$work/err.txt" || rc=$?
  if [[ $rc != "$code" ]]; then fail "exit $rc (wanted $code): $* :: $(head -c 400 "$work/err.txt")"; return; fi
  if [[ -n "$pattern" ]] && ! grep -Eq -e "$pattern" "$work/err.txt"; then
    fail "message of '$*' lacks /$pattern/: $(head -c 400 "$work/err.txt")"; return
  fi
  if grep -q "json.exception\|terminate called\|internal error" "$work/err.txt"; then
    fail "raw library text from '$*': $(head -c 300 "$work/err.txt")"; return
  fi
  pass
}
no_temporaries() {  # DIR: no staging left by any run
  local left; left=$(find "$1" -name '*.tmp-*' | head -3)
  if [[ -n "$left" ]]; then fail "temporaries left: $left"; else pass; fi
}
wait_for() {  # GLOB: until a path matching it exists (10 s at most)
  for _ in $(seq 200); do compgen -G "$1" >/dev/null && return 0; sleep 0.05; done
  return 1
}

"$skjump" synth --out t0 --width 640 --height 480 >/dev/null 2>&1 || { echo "FAIL: synth"; exit 1; }
mkdir -p base c d k o
"$skjump" analyze t0/trial.json --out base/r >/dev/null 2>&1 || { echo "FAIL: analyze"; exit 1; }
input_files=$(find t0 base -type f | sort)
input_sums=$(echo "$input_files" | xargs sha256sum)

# --- Concurrency -----------------------------------------------------------------------------
# Two analyze runs to one --out: one result, the other run refused (exit 2), nothing mixed.
"$skjump" analyze t0/trial.json --out c/r >/dev/null 2>c/e1 & p1=$!
"$skjump" analyze t0/trial.json --out c/r >/dev/null 2>c/e2 & p2=$!
wait $p1; r1=$?; wait $p2; r2=$?
if [[ "$r1$r2" == 02 || "$r1$r2" == 20 ]] && [[ -f c/r/results.json ]] && grep -q "another skjump run\|appeared" c/e1 c/e2; then pass
else fail "two analyze to one --out: exits $r1 $r2: $(cat c/e1 c/e2 | grep error)"; fi
no_temporaries c

# A folder with a user's file created during the run: kept, the run refused.
"$skjump" analyze t0/trial.json --out d/r >/dev/null 2>d/e & p=$!; pids+=($p)
wait_for "d/r.tmp-*" || fail "no staging folder seen"
mkdir -p d/r && echo mine > d/r/my_notes.txt
wait $p; r=$?
if [[ $r == 2 && "$(cat d/r/my_notes.txt)" == mine && ! -e d/r/results.json ]] && grep -q "d/r.*appeared" d/e; then pass
else fail "file created during analyze: exit $r, $(ls d/r), $(cat d/e | grep error)"; fi
no_temporaries d

# Two overlay runs to one video: one video that decodes, the other refused.
"$skjump" overlay --results base/r --out o/d.mp4 >/dev/null 2>o/e1 & p1=$!
"$skjump" overlay --results base/r --out o/d.mp4 >/dev/null 2>o/e2 & p2=$!
wait $p1; r1=$?; wait $p2; r2=$?
frames=$($py -c "import cv2,sys; c=cv2.VideoCapture(sys.argv[1]); print(int(c.get(cv2.CAP_PROP_FRAME_COUNT)))" o/d.mp4 2>/dev/null)
if [[ ("$r1$r2" == 02 || "$r1$r2" == 20) && "${frames:-0}" -gt 10 ]]; then pass
else fail "two overlay to one --out: exits $r1 $r2, $frames frames: $(cat o/e1 o/e2 | grep error)"; fi
no_temporaries o

# A file put at the overlay's target during the run: kept.
"$skjump" overlay --results base/r --out o/v.mp4 >/dev/null 2>o/e & p=$!; pids+=($p)
wait_for "o/v.mp4.tmp-*" || fail "no overlay temporary seen"
echo theirs > o/v.mp4
wait $p; r=$?
if [[ $r == 2 && "$(cat o/v.mp4)" == theirs ]]; then pass; else fail "file created during overlay: exit $r"; fi
no_temporaries o

# --- Interruption ----------------------------------------------------------------------------
for signal in TERM HUP; do  # (a background job ignores SIGINT) the staging is removed, the process dies of the signal
  "$skjump" analyze t0/trial.json --out k/$signal >/dev/null 2>&1 & p=$!; pids+=($p)
  wait_for "k/$signal.tmp-*" || fail "no staging seen ($signal)"
  sleep 0.3; kill -$signal $p; wait $p; r=$?
  if [[ $r -ge 128 && ! -e k/$signal ]]; then pass; else fail "analyze after SIG$signal: exit $r, $(ls k)"; fi
  no_temporaries k
done
"$skjump" overlay --results base/r --out k/v.mp4 >/dev/null 2>&1 & p=$!; pids+=($p)
wait_for "k/v.mp4.tmp-*" || fail "no overlay temporary seen"
sleep 0.3; kill -TERM $p; wait $p
no_temporaries k
[[ ! -e k/v.mp4 ]] && pass || fail "overlay after SIGTERM left k/v.mp4"

# kill -9 leaves the staging; the next run to the same target removes it (with a note) and works.
"$skjump" analyze t0/trial.json --out k/r9 >/dev/null 2>&1 & p=$!; pids+=($p)
wait_for "k/r9.tmp-*" || fail "no staging seen (kill -9)"
sleep 0.3; kill -9 $p; wait $p 2>/dev/null
expect 0 "removed .*k/r9.tmp-.*interrupted run" -- "$skjump" analyze t0/trial.json --out k/r9
no_temporaries k
"$skjump" overlay --results base/r --out k/v9.mp4 >/dev/null 2>&1 & p=$!; pids+=($p)
wait_for "k/v9.mp4.tmp-*" || fail "no overlay temporary seen (kill -9)"
sleep 0.3; kill -9 $p; wait $p 2>/dev/null
expect 0 "interrupted run" -- "$skjump" overlay --results base/r --out k/v9.mp4
no_temporaries k

# --- Outputs checked before anything is written ------------------------------------------------
mkdir -p kin
expect 2 "no/such/dir/p.csv.*does not exist" -- "$skjump" kinematics base/r/landmarks.csv --calib base/r/calib.json \
  --athlete t0/trial.json --out kin/kinematics.csv --append-posture no/such/dir/p.csv
[[ -z "$(ls kin)" ]] && pass || fail "kinematics wrote $(ls kin) before refusing --append-posture"
expect 2 "same.json.*two different outputs" -- "$skjump" force --trial t0/trial.json --out kin/same.json --curve kin/./same.json
[[ ! -e kin/same.json ]] && pass || fail "force left same.json"
long=$(printf 'x%.0s' $(seq 300))
expect 2 "its name is [0-9]+ characters long" -- "$skjump" force --trial t0/trial.json --out "kin/$long.json"
expect 2 "already exists.*--force" -- "$skjump" analyze t0/trial.json --out base/r

# --- Hostile input ---------------------------------------------------------------------------
mkdir -p h
variant() {  # NAME PYTHON-EXPRESSION-ON-t: a copy of trial.json beside the trial's files
  $py - "$1" "$2" <<'PY'
import json, sys
t = json.load(open("t0/trial.json"))
exec(sys.argv[2])
json.dump(t, open(f"t0/{sys.argv[1]}.json", "w"))
PY
}
variant hill_number 't["hill"] = 5'
variant equipment_number 't["athlete"]["equipment"] = 5'
variant name_number 't["athlete"]["name"] = 5'
variant protocol_number 't["force"]["protocol"] = 7'
variant columns_number 't["force"]["columns"] = {"Fa": 5}'
variant calibration_list 't["calibration"] = [1, 2]'
for v in hill_number equipment_number name_number protocol_number columns_number calibration_list; do
  expect 2 "t0/$v.json.*(field|wrong type)" -- "$skjump" analyze "t0/$v.json" --out h/r
done
sed 's/"fps": 240.0/"fps": 1e400/' t0/trial.json > t0/overflow.json
expect 2 "t0/overflow.json.*overflow.*1e400" -- "$skjump" analyze t0/overflow.json --out h/r
printf '{"fps": 240,,}' > t0/syntax.json
expect 2 "t0/syntax.json.*not valid JSON" -- "$skjump" analyze t0/syntax.json --out h/r
printf '\xef\xbb\xbf' > t0/bom.json && cat t0/trial.json >> t0/bom.json
expect 0 "" -- "$skjump" force --trial t0/bom.json
$py - <<'PY'
import json
c = json.load(open("base/r/calib.json"))
c["homography_world_to_pixel"][0][0] = "abc"
json.dump(c, open("h/calib_abc.json", "w"))
PY
expect 2 "calib_abc.json.*homography_world_to_pixel" -- "$skjump" kinematics base/r/landmarks.csv --calib h/calib_abc.json \
  --athlete t0/trial.json --out h/k.csv
expect 2 "image-size" -- "$skjump" kinematics base/r/landmarks.csv --calib base/r/calib.json --athlete t0/trial.json \
  --out h/k.csv --image-size 99999999999x1
printf 'scorer,DLC,DLC,DLC\nbodyparts,hipR,hipR,hipR\ncoords,x,y,likelihood\n3000000000,1,2,0.9\n' > h/dlc.csv
expect 2 "h/dlc.csv.*line 4.*too large" -- "$skjump" import-landmarks --dlc h/dlc.csv --map hipR=hip --out h/l.csv
printf 'scorer,DLC,DLC,DLC\nbodyparts,hipR,hipR,hipR\ncoords,x,y,likelihood\n5,1,2,0.9\n' > h/dlc_ok.csv
expect 2 "frame-offset" -- "$skjump" import-landmarks --dlc h/dlc_ok.csv --map hipR=hip --out h/l.csv --frame-offset 2147483647
$py - <<'PY'
lines = open("t0/force.csv").read().splitlines()
cells = lines[200].split(","); cells[1] = "1e308"; lines[200] = ",".join(cells)
open("h/force_huge.csv", "w").write("\n".join(lines) + "\n")
PY
expect 2 "h/force_huge.csv.*line 201.*100 kN" -- "$skjump" force --trial t0/trial.json --out h/f.json h/force_huge.csv
for option in "--sample-rate nan" "--video-takeoff-frame nan" "--latency inf" "--cutoff-exp2 nan"; do
  # shellcheck disable=SC2086
  expect 2 "${option%% *}.*finite" -- "$skjump" force --trial t0/trial.json $option
done
expect 2 "--step.*finite" -- "$skjump" simulate --model hip_large --out h/s.csv --step nan
expect 2 "--mass.*finite" -- "$skjump" simulate --model hip_large --out h/s.csv --mass nan
expect 2 "--fps.*finite" -- "$skjump" kinematics base/r/landmarks.csv --calib base/r/calib.json --athlete t0/trial.json \
  --out h/k.csv --fps nan
expect 2 "--length-tolerance.*finite" -- "$skjump" track t0/trial.json --out h/t.csv --length-tolerance nan
expect 2 "--origin.*finite" -- "$skjump" calibrate --points "$src/tests/data/calib/points_frame.csv" \
  --image-size 640x480 --origin nan,nan --out h/c.json
printf '\xef\xbb\xbf' > t0/bom_points.csv && cat "$src/tests/data/calib/points_world.csv" >> t0/bom_points.csv
expect 0 "" -- "$skjump" calibrate --points t0/bom_points.csv --image-size 640x480 --out t0/bom_calib.json
head -c 5000 t0/video.mp4 > t0/broken.mp4
variant broken_video 't["video"] = "broken.mp4"'
expect 2 "t0/broken.mp4.*cannot be opened as a video" -- "$skjump" analyze t0/broken_video.json --out h/r
grep -q "moov atom\|GStreamer\|OpenCV(" "$work/err.txt" && fail "decoder noise before the message" || pass
[[ -z "$(ls h | grep -v 'calib_abc.json\|dlc\|force_huge')" ]] && pass || fail "hostile inputs left outputs: $(ls h)"

# --- Databases -------------------------------------------------------------------------------
mkdir -p db
$py -c "import sqlite3; c=sqlite3.connect('db/foreign.db'); c.execute('create table trials(x)'); c.commit()"
before=$(sha256sum db/foreign.db)
expect 2 "foreign.db.*another program.*unchanged" -- "$skjump" db add base/r/results.json --db db/foreign.db
[[ "$(sha256sum db/foreign.db)" == "$before" && ! -e db/foreign.db-wal ]] && pass || fail "db add changed a foreign database"
$py - <<'PY'
import json
r = json.load(open("base/r/results.json"))
for i in range(2):
    r["trial"]["id"] = f"concurrent-{i}"
    json.dump(r, open(f"db/r{i}.json", "w"))
r["trial"]["athlete"]["body_mass"] = -5
json.dump(r, open("db/negative_mass.json", "w"))
PY
expect 2 "negative_mass.json.*body_mass" -- "$skjump" db add db/negative_mass.json --db db/mass.db
lost=0
for i in 1 2 3 4 5 6; do  # two first uses of a new database at once: both rows land
  "$skjump" db add db/r0.json --db db/new$i.db >/dev/null 2>db/e0 & p1=$!
  "$skjump" db add db/r1.json --db db/new$i.db >/dev/null 2>db/e1 & p2=$!
  wait $p1; r1=$?; wait $p2; r2=$?
  rows=$($py -c "import sqlite3,sys; print(sqlite3.connect(sys.argv[1]).execute('select count(*) from trials').fetchone()[0])" db/new$i.db)
  [[ $r1 == 0 && $r2 == 0 && $rows == 2 ]] || { lost=$((lost + 1)); cat db/e0 db/e1; }
done
[[ $lost == 0 ]] && pass || fail "concurrent first db add: $lost of 6 pairs lost a row"

[[ "$(echo "$input_files" | xargs sha256sum)" == "$input_sums" ]] && pass ||
  fail "an input file changed"
no_temporaries "$work"
echo "reliability: $cases checks passed, $failures failed"
[[ $failures == 0 ]]
