#!/usr/bin/env bash
# The cost of the 95 % intervals (issue 17's bench: N = 200 adds at most the time of one analyze
# without them, on 2 cores): one synthetic trial (scene random, seed 4, 640x480 unless --size)
# analysed side by side with --uncertainty off and --uncertainty 200, REPEAT times each,
# alternating; prints the median wall and CPU time of both, the uncertainty stage's own time and
# the ratio (added time / analyze without). Exit 1 with --assert when the ratio exceeds 1.
# Usage: bench/bench_uncertainty.sh [--skjump PATH] [--size WxH] [--repeat K] [--draws N] [--assert]
set -euo pipefail
SOURCE_DIR=$(cd "$(dirname "$0")/.." && pwd)
SKJUMP=$SOURCE_DIR/build/apps/skjump SIZE=640x480 REPEAT=3 DRAWS=200 ASSERT=0
while [ $# -gt 0 ]; do
  case $1 in
    --skjump) SKJUMP=$2; shift 2 ;;
    --size) SIZE=$2; shift 2 ;;
    --repeat) REPEAT=$2; shift 2 ;;
    --draws) DRAWS=$2; shift 2 ;;
    --assert) ASSERT=1; shift ;;
    -h|--help) sed -n '2,7p' "$0"; exit 0 ;;
    *) echo "bench_uncertainty.sh: unknown option $1" >&2; exit 2 ;;
  esac
done
export SKJUMP_DATA=${SKJUMP_DATA:-$SOURCE_DIR/data}
TMP=$(mktemp -d)
trap 'rm -rf "$TMP"' EXIT
"$SKJUMP" synth --out "$TMP/t" --seed 4 --scene random --markers on --width "${SIZE%x*}" --height "${SIZE#*x}" > /dev/null 2>&1
for ((i = 0; i < REPEAT; i++)); do
  for mode in off "$DRAWS"; do
    "$SKJUMP" analyze "$TMP/t/trial.json" --out "$TMP/r_${mode}_$i" --no-overlay --no-report --quiet --force --uncertainty "$mode" > /dev/null
  done
done
/usr/bin/python3 - "$TMP" "$REPEAT" "$DRAWS" "$ASSERT" <<'EOF'
import json, statistics, sys
tmp, repeat, draws, check = sys.argv[1], int(sys.argv[2]), sys.argv[3], sys.argv[4] == "1"
def totals(mode):
    wall, cpu, unc_wall, unc_cpu = [], [], [], []
    for i in range(repeat):
        r = json.load(open(f"{tmp}/r_{mode}_{i}/results.json"))
        wall.append(sum(r["stage_seconds"].values())); cpu.append(sum(r["stage_cpu_seconds"].values()))
        unc_wall.append(r["stage_seconds"].get("uncertainty", 0)); unc_cpu.append(r["stage_cpu_seconds"].get("uncertainty", 0))
    return [statistics.median(v) for v in (wall, cpu, unc_wall, unc_cpu)]
off, on = totals("off"), totals(draws)
ratio = on[2] / off[0]
print(f"analyze without intervals: wall {off[0]:.2f} s, CPU {off[1]:.2f} s (median of {repeat})")
print(f"analyze --uncertainty {draws}: wall {on[0]:.2f} s, CPU {on[1]:.2f} s; the uncertainty stage wall {on[2]:.2f} s, CPU {on[3]:.2f} s")
print(f"added wall time / analyze without: {ratio:.2f} (goal <= 1); added CPU / CPU without: {on[3] / off[1]:.2f}")
if check and ratio > 1: sys.exit(1)
EOF
