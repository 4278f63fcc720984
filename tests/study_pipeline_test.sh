#!/usr/bin/env bash
# A synthetic season through the whole pipeline: `skjump synth` for 12 athletes x 3 rounds with
# varied take-off postures and force-production styles (tests/data/study/season_plan.py), each
# analysed with `skjump analyze --db` into one database, then `skjump study`; the statistics are
# recomputed from the study's CSV export with scipy (check_study.py) to 1e-6, and the season's
# design is visible in them (Hip_Large/Hip_Small split, F2/F1 range, measured vs generated F2/F1).
# The trials are 960x540 (58 px/m in the study's view; the 1280x720 default would double the time
# of 36 trials). Extra synth options (e.g. --barrier off) can be given after the skjump path.
set -euo pipefail
SKJUMP=$1; shift
DATA="${SKJUMP_SOURCE_DIR:-$(cd "$(dirname "$0")/.." && pwd)}/tests/data/study"
PY=/usr/bin/python3
TMP=$(mktemp -d)
trap 'rm -rf "$TMP"' EXIT
fail() { echo "FAIL: $*" >&2; exit 1; }

DB="$TMP/season.db"
$PY "$DATA/season_plan.py" > "$TMP/plan.csv"
n=0
while IFS=, read -r folder id athlete round date seed posture f2_f1 vmax speed height body_mass distance; do
  n=$((n + 1))
  T="$TMP/$folder"
  "$SKJUMP" synth --out "$T" --seed "$seed" --posture "$posture" --f2-f1 "$f2_f1" --vmax "$vmax" --speed "$speed" \
    --athlete-height "$height" --body-mass "$body_mass" --width 960 --height 540 "$@" > /dev/null 2> "$TMP/synth.err" \
    || fail "synth $folder: $(cat "$TMP/synth.err")"
  jq --arg id "$id" --arg name "$athlete" --argjson round "$round" --arg date "$date" --argjson distance "$distance" \
     --argjson speed "$speed" \
     '.id = $id | .athlete.name = $name | .round = $round | .distance = $distance | .speed = $speed
      | .session = {date: $date, hill: "hakuba_k90", conditions: "synthetic, calm"}' \
     "$T/trial.json" > "$T/trial.tmp" && mv "$T/trial.tmp" "$T/trial.json"
  "$SKJUMP" analyze "$T/trial.json" --out "$T/results" --db "$DB" --no-overlay --no-report --quiet \
    > /dev/null 2> "$TMP/analyze.err" || fail "analyze $folder: $(cat "$TMP/analyze.err")"
  echo "analysed $n/36: $folder ($athlete, $posture, F2/F1 $f2_f1)"
done < <(tail -n +2 "$TMP/plan.csv")

"$SKJUMP" db info --db "$DB" --json > "$TMP/info.json"
$PY - "$TMP/info.json" "$TMP" <<'PYEOF'
import glob, json, sys
info = json.load(open(sys.argv[1]))
rows = info["rows"]
assert info["integrity_check"] == "ok", info
assert rows["trials"] == 36 and rows["athletes"] == 12 and rows["takeoff_posture"] == 36, rows
# The database holds every by-distance row of the trials' results.json: 0..5 m in each (the
# synthetic camera has the study's view, the whole athlete until the ankle is 6 m past the edge).
distances = [[row["distance"] for row in json.load(open(f))["by_distance"]]
             for f in sorted(glob.glob(sys.argv[2] + "/*/results/results.json"))]
assert len(distances) == 36 and all(d == [0, 1, 2, 3, 4, 5] for d in distances), distances
assert rows["by_distance"] == sum(map(len, distances)) and rows["sessions"] == 3, rows
print("by-distance rows:", rows["by_distance"])
PYEOF

# re-analysing a trial replaces its results, never duplicates them
T="$TMP/04_r2"
"$SKJUMP" analyze "$T/trial.json" --out "$T/results" --force --db "$DB" --no-overlay --no-report --quiet > /dev/null
"$SKJUMP" db info --db "$DB" --json > "$TMP/info2.json"
cmp <(jq -c .rows "$TMP/info.json") <(jq -c .rows "$TMP/info2.json") || fail "re-analysing changed the row counts"

"$SKJUMP" study --db "$DB" --out "$TMP/study" --json > "$TMP/summary.json"
$PY "$DATA/check_study.py" "$TMP/study" --tolerance 1e-6 || fail "statistics differ from scipy"
$PY - "$TMP/study" "$TMP/summary.json" "$TMP/plan.csv" "$TMP" <<'PYEOF'
import csv, json, sys
out, summary, plan = sys.argv[1], json.load(open(sys.argv[2])), list(csv.DictReader(open(sys.argv[3])))
trials_dir = sys.argv[4]
groups = summary["split_groups"]
large, small = set(groups["Hip_Large"]["athletes"]), set(groups["Hip_Small"]["athletes"])
assert len(large) == 6 and len(small) == 6, groups
style = {r["athlete"]: r["posture"] for r in plan}
# epsilon at 0 m: hip_small 113.7 < hip_large 126.0 < mh 133.0 (4 athletes each), so the median
# split puts every hip_small athlete in Hip_Small and every mh athlete in Hip_Large
assert all(style[a] != "hip_small" for a in large) and all(style[a] != "mh" for a in small), (large, small)
trials = {r["trial"]: r for r in csv.DictReader(open(out + "/trials.csv"))}
# the stored F2/F1 is the analysis of each trial: within the force issue's 0.01 of its noise-free
# truth (the method's value, which differs from the generated physical style by the method's biases)
worst = worst_style = 0
for r in plan:
    measured = float(trials[r["id"]]["F2_F1"])
    truth = json.load(open(f"{trials_dir}/{r['folder']}/truth/takeoff.json"))["force"]["method"]["F2_F1"]
    worst = max(worst, abs(measured - truth))
    worst_style = max(worst_style, abs(measured - float(r["f2_f1"])))
assert worst < 0.01, f"stored F2/F1 differs from the trial's truth by {worst:.4f}"
t5 = list(csv.DictReader(open(out + "/athlete_means.csv")))
f21 = [float(r["F2_F1_mean"]) for r in t5[:-1]]
assert min(f21) < 1.1 and max(f21) > 1.45, f21
print(f"season through the pipeline: Hip_Large {sorted(large)}; stored F2/F1 within {worst:.4f} of the truth "
      f"({worst_style:.3f} of the generated physical styles); athlete means {min(f21):.3f}..{max(f21):.3f}")
PYEOF
echo "study pipeline test passed"
