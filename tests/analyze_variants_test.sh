#!/usr/bin/env bash
# skjump analyze on variants of one synthetic trial (seed 3, --barrier off):
#  1. video only: trial.json without a force file; results.json says so (force and sync null with
#     their reasons, t = 0 at the video's take-off), no force.json, the report still renders;
#  2. landmarks from a DeepLabCut CSV (made from truth/frames.csv pixels + 0.1 px white noise by
#     tests/data/analysis/make_dlc_csv.py, body parts renamed through "landmark_names") instead
#     of tracking; the force protocol "both" and the 10 m photocell as the camera trigger (with the
#     latency that keeps the true video clock): the trial's force options and trigger cell are used;
#  3. no take-off posture (a landmark file whose ankle, toe and skis are lost 20 frames before the
#     edge): exit 0, a clear message in the summary, results.json and the report;
#  4. no joint markers (the default trial drawn as limbs only): tracked by the limb model, the feet
#     first seen a fraction of a frame after the take-off (the instant is extrapolated to).
# Each: the posture and force bounds of check_results.py, results.json against the schema.
set -euo pipefail
skjump="$1"
src="${SKJUMP_SOURCE_DIR:-$(cd "$(dirname "$0")/.." && pwd)}"
py=/usr/bin/python3
checks="$src/tests/data/analysis"
schema="$src/data/schema/results.schema.json"
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
fail() { echo "FAIL: $*"; exit 1; }
T="$work/trial"

"$skjump" synth --out "$T" --seed 3 --barrier off >/dev/null 2>&1 || fail "synth"

# The variants' trial files, next to the original (their paths are relative to it).
$py - "$T" <<'PY'
import json, sys
T = sys.argv[1]
trial = json.load(open(f"{T}/trial.json"))
truth = json.load(open(f"{T}/truth/takeoff.json"))
video_only = dict(trial); video_only.pop("force")
json.dump(video_only, open(f"{T}/video_only.json", "w"), indent=1)
dlc = json.loads(json.dumps(trial)); dlc.pop("seeds")
dlc["landmarks"] = "dlc.csv"
dlc["landmark_names"] = {f"r_{n}": n for n in ["shoulder", "hip", "knee", "ankle", "toe", "ski_tip", "ski_tail"]}
cells = truth["force"]["photocells"]
dlc["force"]["protocol"] = "both"
dlc["force"]["trigger_photocell"] = 10
dlc["trigger_latency"] = trial["trigger_latency"] + cells["pc12"] - cells["pc10"]
json.dump(dlc, open(f"{T}/dlc.json", "w"), indent=1)
lost = json.loads(json.dumps(trial)); lost.pop("seeds")
lost["landmarks"] = "lost_ankle.csv"
json.dump(lost, open(f"{T}/lost_ankle.json", "w"), indent=1)
# The landmark file with the lower body lost from 20 frames before the take-off on.
import csv
names = ["shoulder", "hip", "knee", "ankle", "toe", "ski_tip", "ski_tail"]
cut = int(truth["takeoff"]["frame"]) - 20
with open(f"{T}/truth/frames.csv") as f, open(f"{T}/lost_ankle.csv", "w", newline="") as out:
    w = csv.writer(out)
    w.writerow(["frame"] + [f"{n}_{c}" for n in names for c in "uvq"])
    for row in csv.DictReader(f):
        frame = int(row["frame"])
        cells = [frame]
        for n in names:
            u, v = float(row[f"{n}_u"]), float(row[f"{n}_v"])
            outside = not (0 <= u <= 639 and 0 <= v <= 479)  # entering the picture
            lost_here = frame >= cut and n in ("ankle", "toe", "ski_tip", "ski_tail")
            cells += ["", "", ""] if lost_here or outside else [u, v, 1]
        w.writerow(cells)
PY
# 0.1 px: the athlete is about 90 px tall here (13 mm/px), and white jitter of 0.3 px puts the one-sided
# take-off estimates past the posture bounds (Vy 0.08 m/s, epsilon 1.2 deg off): a noise floor.
$py "$checks/make_dlc_csv.py" "$T/truth/frames.csv" "$T/dlc.csv" --noise 0.1 --seed 7 \
  --size "$(jq -r '.image_size | join("x")' "$T/truth/camera.json")"

chrome=(chromium --headless --no-sandbox --disable-gpu --disable-quic --no-first-run --disable-background-networking
        --disable-component-update --disable-sync --virtual-time-budget=30000)
report_status() {
  timeout 120 "${chrome[@]}" --user-data-dir="$work/chrome_$2" --dump-dom "file://$1/report.html" 2>/dev/null |
    grep -o 'charts rendered [0-9]*/[0-9]*; video [A-Za-z0-9 .x]*' | head -1 || true
}
check_report() {  # DIR NAME: every plot rendered, the video loaded
  local status
  status=$(report_status "$1" "$2")
  echo "$2 report: $status"
  read -r done total <<< "$(echo "$status" | sed -E 's/charts rendered ([0-9]+)\/([0-9]+).*/\1 \2/')"
  [ -n "${done:-}" ] && [ "$done" = "$total" ] && [ "$done" -ge 6 ] || fail "$2: not every plot rendered: $status"
  echo "$status" | grep -Eq 'video loaded 1280x720 readyState [234]' || fail "$2: the video did not load: $status"
}

echo "== 1. video only"
"$skjump" analyze "$T/video_only.json" --out "$work/video_only" --quiet > "$work/video_only.txt" || fail "video only: exit $?"
cat "$work/video_only.txt"
grep -q "Force plate: no force recording" "$work/video_only.txt" || fail "video only: the summary does not say so"
$py "$checks/check_results.py" "$work/video_only" "$T/video_only.json" "$T/truth" || fail "video only: results"
$py "$checks/validate_results.py" "$schema" "$work/video_only/results.json" --mutations || fail "video only: schema"
grep -q "No force recording (video only)" "$work/video_only/report.html" || fail "video only: the report does not say so"
check_report "$work/video_only" video_only

echo "== 2. DeepLabCut landmarks, protocol both, trigger pc10"
"$skjump" analyze "$T/dlc.json" --out "$work/dlc" --quiet --no-report > "$work/dlc.txt" || fail "DLC: exit $?"
cat "$work/dlc.txt"
grep -q "Take-off posture at the edge (DeepLabCut)" "$work/dlc.txt" || fail "DLC: landmark source not DeepLabCut"
$py "$checks/check_results.py" "$work/dlc" "$T/dlc.json" "$T/truth" || fail "DLC: results"
$py "$checks/validate_results.py" "$schema" "$work/dlc/results.json" --mutations || fail "DLC: schema"
$py "$checks/check_hip_marker.py" "$work/dlc" "$T/video.mp4" || fail "DLC: hip marker in the take-off frame"

echo "== 3. no take-off posture"
"$skjump" analyze "$T/lost_ankle.json" --out "$work/lost" --quiet > "$work/lost.txt" || fail "lost ankle: exit $?"
cat "$work/lost.txt"
grep -q "not computed: the take-off posture cannot be computed" "$work/lost.txt" || fail "lost ankle: no message in the summary"
grep -q "Sync check: not done: no video take-off instant" "$work/lost.txt" || fail "lost ankle: no sync message in the summary"
[ ! -e "$work/lost/takeoff_posture.csv" ] || fail "lost ankle: takeoff_posture.csv written without a posture"
$py "$checks/validate_results.py" "$schema" "$work/lost/results.json" --mutations || fail "lost ankle: schema"
$py - "$work/lost/results.json" <<'PY' || fail "lost ankle: results.json does not say why"
import json, sys
r = json.load(open(sys.argv[1]))
print("takeoff_posture_error:", r.get("takeoff_posture_error"))
print("sync_error:", r.get("sync_error"))
ok = r["takeoff_posture"] is None and "ankle" in r.get("takeoff_posture_error", "") and r["sync"] is None \
     and "take-off" in r.get("sync_error", "") and isinstance(r["force"], dict)
sys.exit(0 if ok else 1)
PY
grep -q "the take-off posture cannot be computed" "$work/lost/report.html" || fail "lost ankle: no message in the report"
grep -q "Sync not checked" "$work/lost/report.html" || fail "lost ankle: no sync message in the report"
check_report "$work/lost" lost

echo "== 4. no joint markers (limbs only, the default barrier)"
"$skjump" synth --out "$work/limbs_trial" --markers off >/dev/null 2>&1 || fail "synth --markers off"
"$skjump" analyze "$work/limbs_trial/trial.json" --out "$work/limbs" --quiet --no-report > "$work/limbs.txt" || fail "limbs: exit $?"
cat "$work/limbs.txt"
$py "$checks/check_results.py" "$work/limbs" "$work/limbs_trial/trial.json" "$work/limbs_trial/truth" || fail "limbs: results"
$py "$checks/validate_results.py" "$schema" "$work/limbs/results.json" || fail "limbs: schema"
echo "analyze variants: all checks passed"
