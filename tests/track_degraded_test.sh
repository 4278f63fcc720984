#!/usr/bin/env bash
# skjump track on a harder synthetic view: lens distortion k1 = -0.15 (in the study's 16.5 m wide
# view the corners are at r 0.95, so this moves them by 13.5 % of r, as -0.25 did in the former
# 12 m view; -0.25 would fold the corners over), sensor noise sigma 6 grey levels, motion blur on
# (1/1000 s exposure), markers on: RMS <= 0.6 px over visible points.
# Also 1280x1024 (faster motion in pixels): RMS <= 0.6 px.
set -euo pipefail
SKJUMP=${1:?usage: track_degraded_test.sh path/to/skjump}
HERE=$(cd "$(dirname "$0")" && pwd)
COMPARE="/usr/bin/python3 $HERE/vision/compare_landmarks.py"
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT

"$SKJUMP" synth --out "$tmp/hard" --k1 -0.15 --noise 6 --blur on >/dev/null
"$SKJUMP" track "$tmp/hard/video.mp4" --seeds "$tmp/hard/seeds.csv" --out "$tmp/hard.csv" --quiet >/dev/null
echo "k1 -0.15, noise 6, blur on:"
$COMPARE "$tmp/hard.csv" "$tmp/hard/truth/frames.csv" --rms 0.6

"$SKJUMP" synth --out "$tmp/big" --width 1280 --height 1024 >/dev/null
"$SKJUMP" track "$tmp/big/video.mp4" --seeds "$tmp/big/seeds.csv" --out "$tmp/big.csv" --quiet >/dev/null
echo "1280x1024:"
$COMPARE "$tmp/big.csv" "$tmp/big/truth/frames.csv" --rms 0.6
echo "track degraded test passed"
