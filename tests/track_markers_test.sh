#!/usr/bin/env bash
# skjump track on a synthetic trial with joint markers (default 1280x720, the study's view): against the
# truth, RMS <= 0.3 px and max <= 1.0 px over every visible landmark and frame, and no visible
# point flagged (points within 1 px of the image border, i.e. markers more than half cut off,
# are not counted either way, nor the frame where the ankle comes out from behind the barrier,
# part of its marker already seen), from the seeds file and from automatic seeds (--auto-seed: the
# frame where the seven markers are seen is found); a seed 15 px off its marker is reported with
# low quality, not tracked with confidence.
set -euo pipefail
SKJUMP=${1:?usage: track_markers_test.sh path/to/skjump}
HERE=$(cd "$(dirname "$0")" && pwd)
COMPARE="/usr/bin/python3 $HERE/vision/compare_landmarks.py"
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT

"$SKJUMP" synth --out "$tmp/trial" >"$tmp/synth.log"
"$SKJUMP" track "$tmp/trial/video.mp4" --seeds "$tmp/trial/seeds.csv" --out "$tmp/lm.csv" --json >"$tmp/track.json" 2>"$tmp/track.log"
echo "markers on, default view:"
$COMPARE "$tmp/lm.csv" "$tmp/trial/truth/frames.csv" --rms 0.3 --max 1.0 --no-flag-visible --flag-hidden ankle --hidden-margin 1 \
  --border 1.0 --camera "$tmp/trial/truth/camera.json"

# Automatic seeds: the frame where the seven markers are seen is found (no --seed-frame); the
# same bounds.
"$SKJUMP" track "$tmp/trial/video.mp4" --auto-seed --out "$tmp/auto.csv" --json >"$tmp/auto.json" 2>"$tmp/auto.log"
echo "markers on, automatic seeds (seed frame $(/usr/bin/python3 -c "import json,sys; print(json.load(open(sys.argv[1]))['seed_frame'])" "$tmp/auto.json")):"
$COMPARE "$tmp/auto.csv" "$tmp/trial/truth/frames.csv" --rms 0.3 --max 1.0 --no-flag-visible --flag-hidden ankle --hidden-margin 1 \
  --border 1.0 --camera "$tmp/trial/truth/camera.json"
# Restricted to a frame without the athlete: refused, naming the frame.
if "$SKJUMP" track "$tmp/trial/video.mp4" --auto-seed --seed-frame 0 --out "$tmp/none.csv" 2>"$tmp/none.log"; then
  echo "FAIL: --auto-seed --seed-frame 0 accepted"; exit 1
fi
grep -q "frame 0: the frame examined does not show the seven joint markers" "$tmp/none.log" || { cat "$tmp/none.log"; echo "FAIL: no reason for frame 0"; exit 1; }
[ ! -e "$tmp/none.csv" ] || { echo "FAIL: none.csv written"; exit 1; }

# A seed 15 px off (the knee moved 12 px right and 9 px up).
/usr/bin/python3 - "$tmp/trial/seeds.csv" "$tmp/bad_seeds.csv" <<'PY'
import csv, sys
rows = list(csv.DictReader(open(sys.argv[1])))
r = rows[0]
r["knee_u"] = str(float(r["knee_u"]) + 12.0)
r["knee_v"] = str(float(r["knee_v"]) - 9.0)
w = csv.DictWriter(open(sys.argv[2], "w", newline=""), fieldnames=list(r.keys()))
w.writeheader()
w.writerow(r)
PY
"$SKJUMP" track "$tmp/trial/video.mp4" --seeds "$tmp/bad_seeds.csv" --out "$tmp/bad.csv" --json >"$tmp/bad.json" 2>/dev/null
echo "seed 15 px off:"
$COMPARE "$tmp/bad.csv" "$tmp/trial/truth/frames.csv" --names shoulder,hip,ski_tip,ski_tail --rms 0.3 --low-quality knee
/usr/bin/python3 - "$tmp/bad.json" <<'PY'
import json, sys
points = {p["name"]: p for p in json.load(open(sys.argv[1]))["points"]}
assert points["knee"]["seed_problem"], "the bad seed is not reported"
assert points["knee"]["seed_quality"] < 0.5, points["knee"]
print("bad seed reported:", points["knee"]["seed_problem"])
PY
echo "track markers test passed"
