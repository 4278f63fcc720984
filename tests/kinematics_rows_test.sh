#!/usr/bin/env bash
# Kinematics memory on a long landmark file (issue 18: 10^6 frames under 1 GB, linear): 2x10^5
# frames must stay under 300 MB peak (a fifth of the bound plus the program's fixed part) and
# give every frame; scripts/bench_kinematics_rows.sh measures 10^6 frames and the time.
set -euo pipefail
skjump="$1"
src="${SKJUMP_SOURCE_DIR:-$(cd "$(dirname "$0")/.." && pwd)}"
work=$(mktemp -d); trap 'rm -rf "$work"' EXIT
rows=200000
"$skjump" athlete init "$work/athlete.json" --name rows --height 1.75 --body-mass 61.6 >/dev/null
/usr/bin/python3 "$src/tests/data/kinematics/make_long_landmarks.py" $rows "$work/l.csv"
/usr/bin/time -v "$skjump" kinematics "$work/l.csv" --world --athlete "$work/athlete.json" --out "$work/k.csv" \
  --allow-missing-takeoff >/dev/null 2>"$work/time.txt" || { cat "$work/time.txt"; exit 1; }
rss=$(awk -F': ' '/Maximum resident/ {printf "%.0f", $2 / 1024}' "$work/time.txt")
lines=$(wc -l <"$work/k.csv")
echo "kinematics on $rows frames: peak memory $rss MB, $((lines - 1)) rows written"
[[ $lines == $((rows + 1)) ]] || { echo "FAIL: $((lines - 1)) rows written, wanted $rows"; exit 1; }
[[ $rss -lt 300 ]] || { echo "FAIL: peak memory $rss MB (bound 300 MB for $rows frames)"; exit 1; }
