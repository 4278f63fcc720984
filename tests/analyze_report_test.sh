#!/usr/bin/env bash
# End to end: skjump synth (the default trial: the barrier hides the feet until the edge), then
# skjump analyze on the trial: the take-off posture and force metrics against the synthetic truth,
# the sync check on the trial's trigger photocell, results.json against the committed schema
# (data/schema/results.schema.json, and mutated copies refused), overlay.mp4 (frame count, rate,
# browser-playable H.264, the drawn hip marker within 1 px of the landmark in the take-off frame,
# found by decoding the frame), and the report in headless Chromium (every plot rendered, the
# video element loaded with the right duration, a screenshot kept as an artefact); the report's
# names, units, rounding and time axis (tests/report_names.py) and its linked player driven over
# the DevTools protocol (tests/report_drive.py: seeking moves every cursor, a click on a plot seeks
# the video; screenshots kept); then `skjump compare` of this analysis with a second one of the
# same trial (6 Hz filter, overlay at half speed): the compare page checked and driven the same
# way (two videos at the same instant), and its bad inputs.
# Checks: tests/data/analysis/*.py, tests/report_*.py.
set -euo pipefail
skjump="$1"
src="${SKJUMP_SOURCE_DIR:-$(cd "$(dirname "$0")/.." && pwd)}"
py=/usr/bin/python3
checks="$src/tests/data/analysis"
schema="$src/data/schema/results.schema.json"
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
artifacts="${SKJUMP_ARTIFACTS:-$(pwd)/artifacts}"
mkdir -p "$artifacts"
fail() { echo "FAIL: $*"; exit 1; }

"$skjump" synth --out "$work/trial" >/dev/null 2>&1 || fail "synth"
"$skjump" analyze "$work/trial/trial.json" --out "$work/results" --quiet > "$work/summary.txt" || fail "analyze exit $?"
cat "$work/summary.txt"
for f in results.json kinematics.csv by_distance.csv takeoff_posture.csv force.json force_curve.csv overlay.mp4 report.html calib.json landmarks.csv; do
  [ -s "$work/results/$f" ] || fail "missing $f"
done
grep -q "^Time per stage: calibration .* decode .* landmarks .* force .* kinematics .* overlay .* report" "$work/summary.txt" \
  || fail "the summary does not give the time per stage"

$py "$checks/check_results.py" "$work/results" "$work/trial/trial.json" "$work/trial/truth" || fail "results against the truth"
$py "$checks/validate_results.py" "$schema" "$work/results/results.json" --mutations || fail "results.json against the schema"

# overlay.mp4: as many frames as the input, the same rate, H.264 in yuv420p (what browsers play).
probe() { ffprobe -v error -select_streams v:0 "$@"; }
in_frames=$(probe -count_frames -show_entries stream=nb_read_frames -of csv=p=0 "$work/trial/video.mp4")
out_frames=$(probe -count_frames -show_entries stream=nb_read_frames -of csv=p=0 "$work/results/overlay.mp4")
in_rate=$(probe -show_entries stream=r_frame_rate -of csv=p=0 "$work/trial/video.mp4")
out_rate=$(probe -show_entries stream=r_frame_rate -of csv=p=0 "$work/results/overlay.mp4")
codec=$(probe -show_entries stream=codec_name,pix_fmt,profile -of csv=p=0 "$work/results/overlay.mp4")
echo "overlay.mp4: $out_frames frames at $out_rate fps ($codec); input $in_frames frames at $in_rate fps"
[ "$in_frames" = "$out_frames" ] || fail "overlay has $out_frames frames, input $in_frames"
[ "$out_rate" = "$in_rate" ] && [ "$out_rate" = "240/1" ] || fail "overlay rate $out_rate, input $in_rate"
case "$codec" in h264,*yuv420p*) ;; *) fail "overlay is not H.264 yuv420p: $codec" ;; esac
$py "$checks/check_hip_marker.py" "$work/results" "$work/trial/video.mp4" || fail "hip marker in the take-off frame"

# The report in headless Chromium: every plot rendered, the video element loaded and playable.
chrome=(chromium --headless --no-sandbox --disable-gpu --disable-quic --no-first-run --disable-background-networking
        --disable-component-update --disable-sync --virtual-time-budget=30000)
status=$(timeout 120 "${chrome[@]}" --user-data-dir="$work/chrome1" --dump-dom "file://$work/results/report.html" 2>/dev/null |
         grep -o 'charts rendered [0-9]*/[0-9]*; video [A-Za-z0-9 .x]*' | head -1) || true
echo "report: $status"
read -r done total <<< "$(echo "$status" | sed -E 's/charts rendered ([0-9]+)\/([0-9]+).*/\1 \2/')"
[ -n "${done:-}" ] && [ "$done" = "$total" ] && [ "$done" -ge 8 ] || fail "not every plot rendered: $status"
echo "$status" | grep -Eq 'video loaded 1280x720 readyState [234] duration' || fail "the video did not load: $status"
duration=$(echo "$status" | sed -E 's/.*duration ([0-9.]+).*/\1/')
$py -c "import sys; d, n = float('$duration'), $in_frames; sys.exit(0 if abs(d - n / 240) < 2 / 240 else 1)" \
  || fail "the browser's video lasts $duration s, expected $in_frames frames / 240 fps"
timeout 120 "${chrome[@]}" --user-data-dir="$work/chrome2" --window-size=1000,3000 --screenshot="$artifacts/report.png" \
  "file://$work/results/report.html" >/dev/null 2>&1 || true
[ -s "$artifacts/report.png" ] || fail "no screenshot"

# Names, units, rounding and the time axis; the player driven as a user would.
$py "$src/tests/report_names.py" "$work/results/report.html" || fail "the report's names and units"
timeout 300 $py "$src/tests/report_drive.py" "$work/results/report.html" --shots "$artifacts" --prefix report --min-time-charts 9 \
  || fail "the report's linked video and plots"

# skjump compare: this analysis and a second one of the same trial (another filter, the overlay at
# half speed, so that the two videos' clocks differ); --help; bad inputs exit 2 naming the folder.
grep -q "DIR_A DIR_B\|two or more" <<<"$("$skjump" compare --help)" || fail "compare --help"
"$skjump" analyze "$work/trial/trial.json" --out "$work/results6" --cutoff 6 --slow-motion 2 --no-report --quiet >/dev/null \
  || fail "second analysis"
"$skjump" compare "$work/results" "$work/results6" --out "$work/compare" --quiet > "$work/compare.txt" || fail "compare exit $?"
cat "$work/compare.txt"
[ -s "$work/compare/compare.html" ] || fail "no compare.html"
$py "$src/tests/report_check.py" "$work/compare/compare.html" --min-charts 15 || fail "compare.html is not self-contained"
$py "$src/tests/report_names.py" "$work/compare/compare.html" --compare 2 || fail "compare.html's names and differences"
timeout 300 $py "$src/tests/report_drive.py" "$work/compare/compare.html" --shots "$artifacts" --prefix compare --min-time-charts 15 \
  --videos 2 || fail "compare.html's synchronised videos and plots"
set +e
"$skjump" compare "$work/results" --out "$work/compare1" 2> "$work/err1.txt"; code1=$?
"$skjump" compare "$work/results" "$work/trial" --out "$work/compare2" 2> "$work/err2.txt"; code2=$?
"$skjump" compare "$work/results" "$work/results6" --out "$work/compare" --quiet 2> "$work/err3.txt"; code3=$?
set -e
[ "$code1" = 2 ] && grep -q "two or more.*$work/results" "$work/err1.txt" || fail "one folder: exit $code1: $(cat "$work/err1.txt")"
[ "$code2" = 2 ] && grep -q "$work/trial.*not a results folder.*skjump analyze" "$work/err2.txt" \
  || fail "a trial folder: exit $code2: $(cat "$work/err2.txt")"
[ "$code3" = 2 ] || fail "an existing --out: exit $code3"
[ ! -e "$work/compare1" ] && [ ! -e "$work/compare2" ] || fail "a refused compare wrote its folder"
echo "compare: $(head -c 200 "$work/err2.txt")"

# An existing results folder is not replaced without --force.
set +e
"$skjump" analyze "$work/trial/trial.json" --out "$work/results" --quiet 2>/dev/null
code=$?
set -e
[ "$code" = 2 ] || fail "existing --out: exit $code"
echo "analyze end-to-end: all checks passed"
