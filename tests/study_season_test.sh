#!/usr/bin/env bash
# A synthetic season (12 athletes x 3 trials) registered from a trial table, stored from results.json
# documents, and `skjump study` over it; every statistic recomputed from the CSV export with scipy
# (tests/data/study/check_study.py) to 1e-6. Re-storing a trial replaces it, never duplicates.
set -euo pipefail
SKJUMP=$1
DATA="${SKJUMP_SOURCE_DIR:-$(cd "$(dirname "$0")/.." && pwd)}/tests/data/study"
PY=/usr/bin/python3
TMP=$(mktemp -d)
trap 'rm -rf "$TMP"' EXIT
fail() { echo "FAIL: $*" >&2; exit 1; }

$PY "$DATA/make_season.py" "$TMP/season"
DB="$TMP/season/skjump.db"
"$SKJUMP" db import-trials "$TMP/season/trials.csv" --json > "$TMP/import.json"   # default DB next to the CSV
[ -f "$DB" ] || fail "default database not created next to the trial table"
"$SKJUMP" db add "$TMP"/season/*/results.json --db "$DB" > /dev/null
"$SKJUMP" db info --db "$DB" --json > "$TMP/info.json"
$PY - "$TMP/info.json" <<'PYEOF'
import json, sys
info = json.load(open(sys.argv[1]))
rows = info["rows"]
assert info["schema_version"] == 3 and info["journal_mode"] == "wal" and info["integrity_check"] == "ok", info
assert rows["trials"] == 36 and rows["athletes"] == 12 and rows["takeoff_posture"] == 36, rows
assert rows["by_distance"] == 216 and rows["force_curves"] == 36 * 101 and rows["sessions"] == 3, rows
PYEOF

# re-storing the same documents (and one changed) replaces, never duplicates
$PY - "$TMP/season/03_r2/results.json" <<'PYEOF'
import json, sys
doc = json.load(open(sys.argv[1]))
doc["takeoff_posture"]["tau"] = 77.125
json.dump(doc, open(sys.argv[1], "w"))
PYEOF
"$SKJUMP" db add "$TMP"/season/*/results.json --db "$DB" > /dev/null
"$SKJUMP" db info --db "$DB" --json > "$TMP/info2.json"
cmp <($PY -c "import json;print(json.load(open('$TMP/info.json'))['rows'])") \
    <($PY -c "import json;print(json.load(open('$TMP/info2.json'))['rows'])") || fail "re-storing changed the row counts"
"$SKJUMP" db export --db "$DB" --table takeoff_posture --out "$TMP/posture.csv"
grep -q ",77.125," "$TMP/posture.csv" || fail "the re-stored value is not in the database"

# the study report
"$SKJUMP" study --db "$DB" --out "$TMP/study" --xlsx --json > "$TMP/summary.json"
for f in trials correlations groups_longest_shortest groups_top_next athlete_means anova plsd split_groups \
         split_comparison regressions force_curves; do
  [ -s "$TMP/study/$f.csv" ] || fail "missing $f.csv"
done
[ "$(head -c 2 "$TMP/study/study.xlsx")" = "PK" ] || fail "study.xlsx is not an xlsx (zip) file"
$PY "$DATA/check_study.py" "$TMP/study" --tolerance 1e-6 || fail "statistics differ from scipy"
$PY - "$TMP/study" "$TMP/summary.json" <<'PYEOF'
import csv, json, sys
out = sys.argv[1]
summary = json.load(open(sys.argv[2]))
groups = summary["split_groups"]
assert len(groups["Hip_Large"]["athletes"]) == 6 and len(groups["Hip_Small"]["athletes"]) == 6, groups
assert groups["Hip_Large"]["mean"] > groups["Hip_Small"]["mean"]
rows = list(csv.DictReader(open(out + "/regressions.csv")))
fig20 = [r for r in rows if r["x"] == "epsilon_0m" and r["y"] == "delta_tau" and r["unit"] == "athletes"][0]
assert int(float(fig20["n"])) == 12 and float(fig20["r"]) > 0.5, fig20  # the season is built with this relation
t5 = list(csv.DictReader(open(out + "/athlete_means.csv")))
assert len(t5) == 13 and t5[-1]["athlete"] == "Total" and int(float(t5[-1]["n"])) == 36
f21 = [float(r["F2_F1_mean"]) for r in t5[:-1]]
assert min(f21) < 1.12 and max(f21) > 1.42, f21
curves = list(csv.DictReader(open(out + "/force_curves.csv")))
assert len(curves) == 36 * 101
html = open(out + "/report.html").read()
assert "T.O&#39;&lt;b&gt;&amp;Co" in html and "<b>&" not in html, "athlete name not escaped"
assert "T.O'\\u003cb>&Co" in html, "athlete name not script-safe in the chart data"
print("season checks ok:", fig20["r"], min(f21), max(f21))
PYEOF
# report.html: self-contained (checked element by element), >= 10 Vega-Lite charts, every one
# rendered in headless Chromium; the athlete's name intact in the chart data.
ARTIFACTS="${SKJUMP_ARTIFACTS:-$(pwd)/artifacts}"
mkdir -p "$ARTIFACTS"
$PY "$DATA/../../report_check.py" "$TMP/study/report.html" --min-charts 10 --render --data-out "$TMP/report_data.json" \
  --screenshot "$ARTIFACTS/study_report.png" || fail "study report"
$PY - "$TMP/report_data.json" <<'PYEOF'
import json, sys
page = json.load(open(sys.argv[1]))
ids = [c["id"] for c in page["charts"]]
for want in ("chart-correlations", "chart-groups_longest_shortest", "chart-athlete-means"):
    assert want in ids, (want, ids)
assert any(r["athlete"] == "T.O'<b>&Co" for r in page["data"]["athlete_means"]), "athlete name changed in the chart data"
print(f"study report: {len(ids)} charts")
PYEOF
# an existing report is not overwritten without --force
if "$SKJUMP" study --db "$DB" --out "$TMP/study" 2> /dev/null; then fail "overwrote without --force"; fi
"$SKJUMP" study --db "$DB" --out "$TMP/study" --force --unequal-variance welch --split-by tau_0m > /dev/null
grep -q "tau_0m_Large" "$TMP/study/split_groups.csv" || fail "--split-by not used"
"$SKJUMP" db export --db "$DB" --xlsx "$TMP/all.xlsx"
[ "$(head -c 2 "$TMP/all.xlsx")" = "PK" ] || fail "db export --xlsx"
echo "study season test passed"
