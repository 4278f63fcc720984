#!/usr/bin/env bash
# Coverage of the 95 % intervals (issue 17, docs/uncertainty.md): randomised synthetic trials
# (the scenes cycle through --scenes, by default the named ones and random; postures cycled, joint
# markers on and off alternately, lens distortion k1, sensor noise (1-5 grey levels) and the
# athlete's plane offset drawn per trial) analysed with --uncertainty DRAWS; for every take-off quantity, by-distance value and
# force metric, the share of trials whose interval holds the synthetic truth, the median
# half-width and the number of trials. The athlete's true plane offset is drawn from N(0, 5 cm)
# and the trial declares 0 (as a user who does not know it). The seeds are the synthetic exact
# ones and declared so (seed_error_px 0): the seed source is not part of this validation.
#
# Usage: scripts/validate_uncertainty.sh [--skjump PATH] [--trials N] [--first-seed S] [--size WxH]
#          [--draws D] [--fps F] [--barrier on|off] [--scenes a,b,...] [--out DIR] [--summarize-only] [--assert-coverage LO,HI]
# --fps: the frame rate of every trial (default 240: the random scenes' 1000 fps clips take
# minutes each to track without markers); the postures cycle hip_large, hip_small, mh.
# --barrier on|off: the side barrier that hides the feet (default off: with it most random scenes
# lose the feet at the edge and have no take-off posture to cover).
# --summarize-only: the summary of an existing --out DIR (trials not analysed yet are skipped).
# --assert-coverage: exit 1 when a take-off posture angle's coverage lies outside [LO, HI]
# (fractions; the CI subset uses a wide band, its few trials cannot measure 95 %).
# The summary is also written to DIR/summary.json and DIR/summary.txt.
set -euo pipefail
SOURCE_DIR=$(cd "$(dirname "$0")/.." && pwd)
SKJUMP=$SOURCE_DIR/build/apps/skjump
TRIALS=100 FIRST_SEED=1 SIZE=640x480 DRAWS=200 FPS=240 BARRIER="--barrier off" SCENES=(plain cluttered dark_suit light_suit flicker cloud shake h264 far left random) OUT="" SUMMARIZE_ONLY=0 ASSERT=""
while [ $# -gt 0 ]; do
  case $1 in
    --skjump) SKJUMP=$2; shift 2 ;;
    --trials) TRIALS=$2; shift 2 ;;
    --first-seed) FIRST_SEED=$2; shift 2 ;;
    --size) SIZE=$2; shift 2 ;;
    --draws) DRAWS=$2; shift 2 ;;
    --fps) FPS=$2; shift 2 ;;
    --barrier) BARRIER="--barrier $2"; shift 2 ;;
    --scenes) read -r -a SCENES <<<"${2//,/ }"; shift 2 ;;
    --out) OUT=$2; shift 2 ;;
    --summarize-only) SUMMARIZE_ONLY=1; shift ;;
    --assert-coverage) ASSERT=$2; shift 2 ;;
    -h|--help) sed -n '2,22p' "$0"; exit 0 ;;
    *) echo "validate_uncertainty.sh: unknown option $1 (see --help)" >&2; exit 2 ;;
  esac
done
[[ $SIZE =~ ^[0-9]+x[0-9]+$ ]] || { echo "validate_uncertainty.sh: --size must be WxH, e.g. 640x480" >&2; exit 2; }
[[ $TRIALS =~ ^[0-9]+$ && $DRAWS =~ ^[0-9]+$ ]] || { echo "validate_uncertainty.sh: --trials and --draws must be numbers" >&2; exit 2; }
export SKJUMP_DATA=${SKJUMP_DATA:-$SOURCE_DIR/data}
PY=/usr/bin/python3
[ "$SUMMARIZE_ONLY" = 1 ] && [ -z "$OUT" ] && { echo "validate_uncertainty.sh: --summarize-only needs --out DIR" >&2; exit 2; }
if [ -z "$OUT" ]; then OUT=$(mktemp -d); trap 'rm -rf "$OUT"' EXIT; fi
mkdir -p "$OUT"
W=${SIZE%x*} H=${SIZE#*x}
start=$SECONDS
if [ "$SUMMARIZE_ONLY" = 0 ]; then
  for ((i = 0; i < TRIALS; i++)); do
    seed=$((FIRST_SEED + i))
    trial=$OUT/t$seed
    [ -f "$trial/results/results.json" ] && continue
    markers=$([ $((i % 2)) = 0 ] && echo on || echo off)
    # Per trial: k1 in [-0.08, 0.08] on every second pair, the true plane offset ~ N(0, 0.05) m.
    read -r k1 offset noise < <($PY -c "import random; r = random.Random($seed); k = r.uniform(-0.08, 0.08) if ($seed // 2) % 2 else 0.0; print(f'{k:.4f} {r.gauss(0, 0.05):.4f} {r.uniform(1, 5):.2f}')")
    postures=(hip_large hip_small mh)
    scene=${SCENES[$((i % ${#SCENES[@]}))]}
    "$SKJUMP" synth --out "$trial" --force --seed "$seed" --scene "$scene" --width "$W" --height "$H" --markers "$markers" \
      --k1 "$k1" --noise "$noise" --plane-offset "$offset" --posture "${postures[$((seed % 3))]}" --fps "$FPS" $BARRIER > /dev/null 2> "$trial.synth.txt" || { echo "synth --seed $seed failed" >> "$OUT/failures.txt"; continue; }
    $PY - "$trial/trial.json" <<'EOF'
import json, sys
path = sys.argv[1]
trial = json.load(open(path))
trial["calibration"]["plane_offset"] = 0.0  # declared: the user does not know the athlete's offset
json.dump(trial, open(path, "w"), indent=2)
# The synthetic seeds are exact (the tracker refuses most seeds moved a pixel or two off a small
# marker in these scenes): declared so, the seed source is left out of this set.
trial["seed_error_px"] = 0.0
json.dump(trial, open(path, "w"), indent=2)
EOF
    "$SKJUMP" analyze "$trial/trial.json" --out "$trial/results" --no-overlay --no-report --quiet --force \
      --uncertainty "$DRAWS" --uncertainty-seed "$seed" > "$trial.analyze.txt" 2>&1 || echo "analyze --seed $seed failed: $(tail -1 "$trial.analyze.txt")" >> "$OUT/failures.txt"
    echo "validate_uncertainty: trial $((i + 1))/$TRIALS (seed $seed, markers $markers) $((SECONDS - start)) s" >&2
  done
fi
$PY - "$OUT" "$ASSERT" <<'EOF'
import glob, json, math, os, statistics, sys
out, assert_band = sys.argv[1], sys.argv[2]

def truth_values(truth):
    """Truth by the results' quantity names."""
    t = {}
    for k, v in truth["takeoff"].items():
        t["takeoff_posture." + k] = v
    pc = truth.get("photocell_0m") or {}
    for k in ("knee_0m", "hip_0m"):
        if k in pc: t["takeoff_posture." + k] = pc[k]
    for k in ("delta_kappa", "delta_tau"):
        if truth.get(k) is not None: t["takeoff_posture." + k] = truth[k]
    for row in truth.get("by_distance", []):
        d = row["distance"]
        name = str(int(d)) if float(d).is_integer() else f"{d:.2f}"
        for k, v in row.items():
            if k != "distance": t[f"by_distance.{name}.{k}"] = v
    for k, v in ((truth.get("force") or {}).get("method") or {}).items():
        t["force." + k] = v
    return t

skip = {"t", "frame"}  # the clock's origin and the frame number: not measured quantities
rows = {}
trials, markers_of = 0, {}
for results_path in sorted(glob.glob(os.path.join(out, "t*/results/results.json"))):
    trial_dir = os.path.dirname(os.path.dirname(results_path))
    results = json.load(open(results_path))
    unc = results.get("uncertainty")
    if not unc: continue
    truth = truth_values(json.load(open(os.path.join(trial_dir, "truth/takeoff.json"))))
    marked = json.load(open(os.path.join(trial_dir, "truth/takeoff.json")))["synthetic"]["markers"]
    trials += 1
    for name, q in unc["quantities"].items():
        if name.split(".")[-1] in skip or name not in truth or q["lo"] is None or truth[name] is None: continue
        r = rows.setdefault(name, {"hit": 0, "n": 0, "half": [], "half_on": [], "half_off": []})
        r["n"] += 1
        r["hit"] += q["lo"] <= truth[name] <= q["hi"]
        half = (q["hi"] - q["lo"]) / 2
        r["half"].append(half)
        r["half_on" if marked else "half_off"].append(half)

failures = open(os.path.join(out, "failures.txt")).read().splitlines() if os.path.exists(os.path.join(out, "failures.txt")) else []
med = lambda v: statistics.median(v) if v else float("nan")
lines = [f"{trials} trials with intervals ({len(failures)} synth/analyze failures)",
         f"{'quantity':34s} {'n':>4s} {'coverage':>9s} {'median half-width':>18s} {'markers on':>11s} {'off':>9s}"]
summary = {"trials": trials, "failures": failures, "quantities": {}}
for name in sorted(rows, key=lambda n: (not n.startswith("takeoff_posture"), not n.startswith("force"), n)):
    r = rows[name]
    cov = r["hit"] / r["n"]
    summary["quantities"][name] = {"n": r["n"], "coverage": cov, "median_half_width": med(r["half"]),
                                   "median_half_width_markers_on": med(r["half_on"]), "median_half_width_markers_off": med(r["half_off"])}
    if name.startswith("by_distance") and not any(name.endswith("." + k) for k in ("epsilon", "tau", "kappa", "theta", "hip", "knee", "Vx", "Vy", "dVx", "dVy", "DCGy")):
        continue  # the by-distance landmark coordinates are in summary.json only
    lines.append(f"{name:34s} {r['n']:4d} {100 * cov:8.1f}% {med(r['half']):18.4f} {med(r['half_on']):11.4f} {med(r['half_off']):9.4f}")
text = "\n".join(lines)
print(text)
open(os.path.join(out, "summary.txt"), "w").write(text + "\n")
json.dump(summary, open(os.path.join(out, "summary.json"), "w"), indent=1)
if assert_band:
    lo, hi = (float(x) for x in assert_band.split(","))
    bad = [n for n, q in summary["quantities"].items() if n.startswith("takeoff_posture.") and
           n.split(".")[-1] in ("epsilon", "theta", "tau", "kappa", "gamma", "alpha", "knee", "hip") and not lo <= q["coverage"] <= hi]
    if trials == 0 or bad:
        print("validate_uncertainty: coverage outside [%s, %s]: %s" % (lo, hi, ", ".join(bad) or "no trials"), file=sys.stderr)
        sys.exit(1)
EOF
