#!/usr/bin/env bash
# Kinematics on a landmark file of N frames (default 10^6; issue 18: under 5 s and under 1 GB):
# prints the wall and CPU time and the peak memory (/usr/bin/time -v), and the time per 10^5
# frames at N/10 frames beside it (linear: the two agree). Not CI; tests/kinematics_rows_test.sh
# checks the memory on 2x10^5 frames. Usage: bash scripts/bench_kinematics_rows.sh [N] [SKJUMP]
set -euo pipefail
cd "$(dirname "$0")/.."
rows="${1:-1000000}"
skjump="${2:-$PWD/build/apps/skjump}"
work=$(mktemp -d); trap 'rm -rf "$work"' EXIT
"$skjump" athlete init "$work/athlete.json" --name bench --height 1.75 --body-mass 61.6 >/dev/null
for n in $((rows / 10)) "$rows"; do
  /usr/bin/python3 tests/data/kinematics/make_long_landmarks.py "$n" "$work/l$n.csv"
  /usr/bin/time -v "$skjump" kinematics "$work/l$n.csv" --world --athlete "$work/athlete.json" --out "$work/k$n.csv" \
    --allow-missing-takeoff >/dev/null 2>"$work/time$n.txt"
  wall=$(grep "Elapsed (wall" "$work/time$n.txt" | awk '{print $NF}')
  cpu=$(awk -F': ' '/User time|System time/ {s += $2} END {printf "%.2f", s}' "$work/time$n.txt")
  rss=$(awk -F': ' '/Maximum resident/ {printf "%.0f", $2 / 1024}' "$work/time$n.txt")
  echo "kinematics, $n frames: wall $wall, CPU $cpu s ($(awk -v c="$cpu" -v n="$n" 'BEGIN {printf "%.3f", c / n * 1e5}') s per 10^5 frames), peak memory $rss MB"
done
