#!/usr/bin/env bash
# Seed-perturbation validation (issue 15): how far the take-off angles move when every seed point
# is moved by up to MAX_SHIFT px (uniformly over the disc, independently per landmark and draw).
# For each generated scene (skjump synth --seed S, with and/or without joint markers) the trial
# is analysed from its exact seeds, then from DRAWS perturbed copies of them; the change of each
# take-off angle against the exact-seed analysis is collected over all scenes and draws and its
# median / 95th percentile / worst printed per angle, with the runs that gave no take-off posture.
#
# Usage: scripts/validate_seeds.sh [--skjump PATH] [--scenes N] [--draws K] [--size WxH]
#          [--markers on|off|both] [--max-shift PX] [--first-seed S] [--scene-option "--scene random"]
#          [--out DIR] [--assert-markers DEG] [--assert-nomarkers DEG] [--summarize-only]
# --summarize-only: print the summary of an existing --out DIR (runs not made yet are skipped).
# --assert-*: exit 1 when the worst change of any angle exceeds DEG (the CI subset's check,
# tests/seed_perturbation_test.sh). The summary is also written to DIR/summary.json.
set -euo pipefail
SOURCE_DIR=$(cd "$(dirname "$0")/.." && pwd)
SKJUMP=$SOURCE_DIR/build/apps/skjump
SCENES=5 DRAWS=10 SIZE=640x360 MARKERS=both MAX_SHIFT=3 FIRST_SEED=101 OUT="" SCENE_OPTION=""
ASSERT_MARKERS="" ASSERT_NOMARKERS="" SUMMARIZE_ONLY=0
while [ $# -gt 0 ]; do
  case $1 in
    --skjump) SKJUMP=$2; shift 2 ;;
    --scenes) SCENES=$2; shift 2 ;;
    --draws) DRAWS=$2; shift 2 ;;
    --size) SIZE=$2; shift 2 ;;
    --markers) MARKERS=$2; shift 2 ;;
    --max-shift) MAX_SHIFT=$2; shift 2 ;;
    --first-seed) FIRST_SEED=$2; shift 2 ;;
    --scene-option) SCENE_OPTION=$2; shift 2 ;;
    --out) OUT=$2; shift 2 ;;
    --assert-markers) ASSERT_MARKERS=$2; shift 2 ;;
    --assert-nomarkers) ASSERT_NOMARKERS=$2; shift 2 ;;
    --summarize-only) SUMMARIZE_ONLY=1; shift ;;
    -h|--help) sed -n '2,16p' "$0"; exit 0 ;;
    *) echo "validate_seeds.sh: unknown option $1 (see --help)" >&2; exit 2 ;;
  esac
done
case $MARKERS in on) modes=(on) ;; off) modes=(off) ;; both) modes=(on off) ;;
  *) echo "validate_seeds.sh: --markers must be on, off or both" >&2; exit 2 ;; esac
[[ $SIZE =~ ^[0-9]+x[0-9]+$ ]] || { echo "validate_seeds.sh: --size must be WxH, e.g. 640x360" >&2; exit 2; }
export SKJUMP_DATA=${SKJUMP_DATA:-$SOURCE_DIR/data}
PY=/usr/bin/python3
[ "$SUMMARIZE_ONLY" = 1 ] && [ -z "$OUT" ] && { echo "validate_seeds.sh: --summarize-only needs --out DIR" >&2; exit 2; }
if [ -z "$OUT" ]; then OUT=$(mktemp -d); trap 'rm -rf "$OUT"' EXIT; fi
mkdir -p "$OUT"
W=${SIZE%x*} H=${SIZE#*x}
start=$SECONDS

analyze() {  # TRIAL_JSON RESULTS_DIR: analyse, take-off posture only (a run without one is recorded)
  "$SKJUMP" analyze "$1" --out "$2" --no-overlay --no-report --quiet --force > "$2.txt" 2>&1 || echo "analyze failed" >> "$2.txt"
}
[ "$SUMMARIZE_ONLY" = 1 ] && modes=()
for markers in "${modes[@]}"; do
  for ((i = 0; i < SCENES; i++)); do
    seed=$((FIRST_SEED + 2 * i))
    scene=$OUT/m${markers}_s$seed
    # shellcheck disable=SC2086  # the scene option is words on purpose
    "$SKJUMP" synth --out "$scene" --force --seed "$seed" --width "$W" --height "$H" --markers "$markers" $SCENE_OPTION \
      > /dev/null 2> "$scene.synth.txt" || { cat "$scene.synth.txt"; echo "synth --seed $seed failed" >&2; exit 1; }
    analyze "$scene/trial.json" "$scene/base"
    # DRAWS perturbed copies of the seeds and trial.json (deterministic: seeded by scene and draw).
    $PY - "$scene" "$DRAWS" "$MAX_SHIFT" "$seed" "$W" "$H" <<'PY'
import csv, json, math, random, sys
scene, draws, shift, seed, w, h = sys.argv[1], int(sys.argv[2]), float(sys.argv[3]), int(sys.argv[4]), int(sys.argv[5]), int(sys.argv[6])
rows = list(csv.DictReader(open(f"{scene}/seeds.csv")))
trial = json.load(open(f"{scene}/trial.json"))
for d in range(draws):
    rng = random.Random(seed * 1000 + d)
    out = []
    for row in rows:
        row = dict(row)
        for key in [k for k in row if k.endswith("_u")]:
            base = key[:-2]
            if not row[key]:
                continue
            r, a = shift * math.sqrt(rng.random()), rng.uniform(0, 2 * math.pi)  # uniform over the disc
            row[key] = min(max(float(row[key]) + r * math.cos(a), 0), w - 1)
            row[base + "_v"] = min(max(float(row[base + "_v"]) + r * math.sin(a), 0), h - 1)
        out.append(row)
    with open(f"{scene}/seeds_{d}.csv", "w", newline="") as f:
        writer = csv.DictWriter(f, fieldnames=list(rows[0].keys()))
        writer.writeheader()
        writer.writerows(out)
    t = dict(trial, seeds=f"seeds_{d}.csv")
    json.dump(t, open(f"{scene}/trial_{d}.json", "w"), indent=1)
PY
    for ((d = 0; d < DRAWS; d++)); do analyze "$scene/trial_$d.json" "$scene/draw_$d"; done
    echo "scene seed $seed markers $markers: $DRAWS draws analysed ($((SECONDS - start)) s so far)" >&2
  done
done

$PY - "$OUT" "$DRAWS" "$MAX_SHIFT" "$SIZE" "${ASSERT_MARKERS:-nan}" "${ASSERT_NOMARKERS:-nan}" <<'PY'
import csv, glob, json, math, os, sys
out, draws, shift, size = sys.argv[1], int(sys.argv[2]), float(sys.argv[3]), sys.argv[4]
limits = {"on": float(sys.argv[5]), "off": float(sys.argv[6])}
angles = ["epsilon", "theta", "tau", "kappa", "gamma", "alpha", "beta", "sigma", "knee", "hip"]
def posture(d):  # full precision (takeoff_posture.csv rounds angles to 0.1 deg)
    try:
        return json.load(open(f"{d}/results.json"))["takeoff_posture"]
    except (OSError, KeyError, ValueError):
        return None
def pct(values, q):
    s = sorted(values)
    return s[min(len(s) - 1, int(math.ceil(q * len(s))) - 1)] if s else float("nan")
summary, failed = {}, False
for mode in ("on", "off"):
    scenes = sorted(d for d in glob.glob(f"{out}/m{mode}_s*/") if ".tmp-" not in d and os.path.exists(f"{d}draw_0.txt"))
    if not scenes:
        continue
    changes = {a: [] for a in angles}
    missing, base_missing, runs = 0, 0, 0
    for scene in scenes:
        base = posture(f"{scene}base")
        if base is None:
            base_missing += 1
            continue
        for d in range(draws):
            if not os.path.exists(f"{scene}draw_{d}.txt"):
                continue  # not run (yet)
            runs += 1
            p = posture(f"{scene}draw_{d}")
            if p is None or any(p.get(a) in (None, "") for a in angles):
                missing += 1
                continue
            for a in angles:
                changes[a].append(float(p[a]) - float(base[a]))
    print(f"markers {mode}: {len(scenes)} scenes x {draws} draws at {size}, seeds moved by up to {shift:g} px; "
          f"{missing} of {runs} runs without a take-off posture, {base_missing} scenes without one from the exact seeds")
    print(f"  {'angle':8s} {'median':>8s} {'95th':>8s} {'worst':>8s}  (|change| in deg against the exact seeds)")
    table = {}
    for a in angles:
        v = [abs(x) for x in changes[a]]
        worst = max(changes[a], key=abs) if v else float("nan")
        table[a] = {"median": pct(v, 0.5), "p95": pct(v, 0.95), "worst": worst, "n": len(v)}
        print(f"  {a:8s} {pct(v, 0.5):8.3f} {pct(v, 0.95):8.3f} {worst:+8.3f}")
    worst_all = max((abs(t["worst"]) for t in table.values() if t["n"]), default=float("nan"))
    summary[mode] = {"scenes": len(scenes), "draws": draws, "runs": runs, "no_posture": missing,
                     "base_no_posture": base_missing, "angles": table, "worst_deg": worst_all}
    limit = limits[mode]
    if not math.isnan(limit):
        ok = missing == 0 and base_missing == 0 and worst_all <= limit
        print(f"  check: worst {worst_all:.3f} deg <= {limit:g} deg, every run with a posture: {'ok' if ok else 'FAILED'}")
        failed |= not ok
json.dump({"size": size, "max_shift_px": shift, "modes": summary}, open(f"{out}/summary.json", "w"), indent=1)
sys.exit(1 if failed else 0)
PY
