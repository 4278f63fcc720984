#!/usr/bin/env bash
# End to end: skjump synth, then skjump analyze on the trial; results against the synthetic truth,
# the report in headless Chromium (every plot rendered, the video loaded, a screenshot kept), and
# bad input (exit 2, results folder not created).
set -euo pipefail
skjump="$1"
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
artifacts="${SKJUMP_ARTIFACTS:-$(pwd)/artifacts}"
mkdir -p "$artifacts"

"$skjump" synth --out "$work/trial" --seed 3 --barrier off >/dev/null 2>&1
"$skjump" analyze "$work/trial/trial.json" --out "$work/results" --quiet > "$work/summary.txt"
for f in results.json kinematics.csv by_distance.csv takeoff_posture.csv force.json force_curve.csv overlay.mp4 report.html calib.json; do
  [ -s "$work/results/$f" ] || { echo "missing $f"; exit 1; }
done

/usr/bin/python3 - "$work" <<'PY'
import json, sys
work = sys.argv[1]
r = json.load(open(f"{work}/results/results.json"))
t = json.load(open(f"{work}/trial/truth/takeoff.json"))
fails = []
def check(name, got, want, tol):
    ok = abs(got - want) <= tol
    print(f"{name:10s} got {got:10.4f} truth {want:10.4f} err {got - want:+.4f} (tol {tol}) {'ok' if ok else 'FAIL'}")
    if not ok: fails.append(name)
p, tp = r["takeoff_posture"], t["takeoff"]
# Through the tracker and the study's 6 Hz filter (the filter's own bias at the edge included).
for k, tol in [("epsilon", 1.0), ("tau", 1.0), ("kappa", 1.0), ("theta", 2.0), ("gamma", 2.0), ("Vx", 0.05), ("CGx", 0.01), ("CGy", 0.01)]:
    check(k, p[k], tp[k], tol)
f, tf = r["force"], t["force"]["method"]
for k, tol in [("Fmax1", 0.2), ("Fmax2", 0.2), ("F2_F1", 0.01), ("Vmax", 0.03), ("DCG_min", 0.005), ("DCG_0m", 0.005), ("T1", 0.005), ("Ts_s", 0.05), ("I_6_0", 0.02)]:
    check(k, f[k], tf[k], tol)
if r["sync"]["flagged"]: fails.append("sync flagged")
for key in ["software_version", "trial", "inputs", "takeoff_posture", "by_distance", "force", "sync", "calibration"]:
    if key not in r: fails.append("results.json lacks " + key)
if len(r["inputs"]["video"]["sha256"]) != 64: fails.append("video checksum")
if fails: print("FAILED:", fails); sys.exit(1)
PY

# overlay.mp4: as many frames as the input, the same rate.
in_frames=$(ffprobe -v error -count_frames -select_streams v:0 -show_entries stream=nb_read_frames -of csv=p=0 "$work/trial/video.mp4")
out_frames=$(ffprobe -v error -count_frames -select_streams v:0 -show_entries stream=nb_read_frames -of csv=p=0 "$work/results/overlay.mp4")
out_rate=$(ffprobe -v error -select_streams v:0 -show_entries stream=r_frame_rate -of csv=p=0 "$work/results/overlay.mp4")
[ "$in_frames" = "$out_frames" ] || { echo "overlay has $out_frames frames, input $in_frames"; exit 1; }
[ "$out_rate" = "240/1" ] || { echo "overlay rate $out_rate"; exit 1; }

# The report in headless Chromium: every plot rendered and the video loaded.
chrome=(chromium --headless --no-sandbox --disable-gpu --disable-quic --no-first-run --disable-background-networking
        --disable-component-update --disable-sync --virtual-time-budget=30000)
status=$(timeout 120 "${chrome[@]}" --user-data-dir="$work/chrome1" --dump-dom "file://$work/results/report.html" 2>/dev/null |
         grep -o 'charts rendered [0-9]*/[0-9]*; video [a-z0-9 x]*' | head -1)
echo "report: $status"
rendered=$(echo "$status" | sed -E 's/charts rendered ([0-9]+)\/([0-9]+).*/\1 \2/')
set -- $rendered
[ -n "${1:-}" ] && [ "$1" = "$2" ] && [ "$1" -ge 8 ] || { echo "not every plot rendered: $status"; exit 1; }
echo "$status" | grep -q 'video loaded 640x480' || { echo "the video did not load: $status"; exit 1; }
timeout 120 "${chrome[@]}" --user-data-dir="$work/chrome2" --window-size=1000,3000 --screenshot="$artifacts/report.png" \
  "file://$work/results/report.html" >/dev/null 2>&1
[ -s "$artifacts/report.png" ] || { echo "no screenshot"; exit 1; }

# Bad input: a trial naming a missing file; the results folder is not created.
sed 's/"video.mp4"/"missing.mp4"/' "$work/trial/trial.json" > "$work/trial/bad_trial.json"
set +e
"$skjump" analyze "$work/trial/bad_trial.json" --out "$work/bad" --quiet 2> "$work/err.txt"
code=$?
set -e
[ "$code" = 2 ] || { echo "missing video: exit $code"; cat "$work/err.txt"; exit 1; }
grep -q "missing.mp4" "$work/err.txt" || { echo "message does not name the file"; cat "$work/err.txt"; exit 1; }
[ ! -e "$work/bad" ] || { echo "results folder created on error"; exit 1; }
# An existing results folder is not replaced without --force.
set +e
"$skjump" analyze "$work/trial/trial.json" --out "$work/results" --quiet 2>/dev/null
code=$?
set -e
[ "$code" = 2 ] || { echo "existing --out: exit $code"; exit 1; }
echo "analyze end-to-end: all checks passed"
