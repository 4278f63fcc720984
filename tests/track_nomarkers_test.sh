#!/usr/bin/env bash
# skjump track without joint markers (the athlete drawn as limbs only), seeded on one frame:
# shoulder, hip, knee, ski tip and ski tail RMS <= 2 px against the truth; the ankle is
# flagged (q < 0.5 or missing) in every frame where the in-run barrier hides it (but the last, where
# it comes out and is partly seen).
set -euo pipefail
SKJUMP=${1:?usage: track_nomarkers_test.sh path/to/skjump}
HERE=$(cd "$(dirname "$0")" && pwd)
COMPARE="/usr/bin/python3 $HERE/vision/compare_landmarks.py"
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT

"$SKJUMP" synth --out "$tmp/trial" --markers off >/dev/null
"$SKJUMP" track "$tmp/trial/video.mp4" --seeds "$tmp/trial/seeds.csv" --out "$tmp/lm.csv" --quiet >/dev/null
$COMPARE "$tmp/lm.csv" "$tmp/trial/truth/frames.csv" --names shoulder,hip,knee,ski_tip,ski_tail --rms 2.0
$COMPARE "$tmp/lm.csv" "$tmp/trial/truth/frames.csv" --names ankle --flag-hidden ankle --hidden-margin 1
echo "track without markers test passed"
