#!/usr/bin/env bash
# kill -9 during a write (a `db add` batch, then `analyze --db`): the database stays consistent
# (integrity_check ok) and the previous results are intact; readers work while the writer holds its
# transaction (WAL).
set -euo pipefail
SKJUMP=$1
DATA="${SKJUMP_SOURCE_DIR:-$(cd "$(dirname "$0")/.." && pwd)}/tests/data/study"
PY=/usr/bin/python3
TMP=$(mktemp -d)
WRITER=""
cleanup() { [ -n "$WRITER" ] && kill -9 "$WRITER" 2> /dev/null || true; rm -rf "$TMP"; }
trap cleanup EXIT
fail() { echo "FAIL: $*" >&2; exit 1; }

$PY "$DATA/make_season.py" "$TMP/first" --athletes 4 --trials 2
$PY "$DATA/make_season.py" "$TMP/second" --athletes 12 --trials 3 --seed 99   # same ids for the first 4 athletes
DB="$TMP/s.db"
"$SKJUMP" db add "$TMP"/first/*/results.json --db "$DB" > /dev/null
"$SKJUMP" db export --db "$DB" --table takeoff_posture --out "$TMP/before_posture.csv"
"$SKJUMP" db export --db "$DB" --table study_trials --out "$TMP/before_trials.csv"

# a slow batch (test hook: 300 ms per document inside the transaction), killed mid-write
SKJUMP_TEST_STORE_DELAY_MS=300 "$SKJUMP" db add "$TMP"/second/*/results.json --db "$DB" > /dev/null 2> "$TMP/writer.err" &
WRITER=$!
for _ in $(seq 1 200); do
  grep -q "stored 8/36" "$TMP/writer.err" 2> /dev/null && break
  sleep 0.05
done
grep -q "stored 8/36" "$TMP/writer.err" || fail "the writer did not start"
# uncommitted pages of the open transaction are on disk (spilled to the WAL), not only in memory
for _ in $(seq 1 100); do
  wal_bytes=$(stat -c %s "$DB-wal" 2> /dev/null || echo 0)
  [ "$wal_bytes" -gt 100000 ] && break
  sleep 0.05
done
[ "$wal_bytes" -gt 100000 ] || fail "no uncommitted pages in the WAL ($wal_bytes bytes): the test would not test a crash"
# readers while the writer holds the write lock: they see the committed state
"$SKJUMP" db info --db "$DB" --json > "$TMP/during.json" || fail "a reader failed during the write"
"$SKJUMP" study --db "$DB" --out "$TMP/study_during" > /dev/null || fail "study failed during the write"
$PY -c "import json,sys; r=json.load(open('$TMP/during.json'))['rows']; sys.exit(0 if r['trials']==8 else 1)" \
  || fail "a reader saw uncommitted rows"
echo "killing the writer with $wal_bytes bytes of uncommitted WAL"
kill -9 "$WRITER"
wait "$WRITER" 2> /dev/null || true
WRITER=""
grep -q "stored 36/36" "$TMP/writer.err" && fail "the writer finished before it was killed"

"$SKJUMP" db info --db "$DB" --json > "$TMP/after.json"
$PY - "$TMP/after.json" <<'PYEOF'
import json, sys
info = json.load(open(sys.argv[1]))
assert info["integrity_check"] == "ok", info
assert info["rows"]["trials"] == 8 and info["rows"]["by_distance"] == 48, info["rows"]
PYEOF
"$SKJUMP" db export --db "$DB" --table takeoff_posture --out "$TMP/after_posture.csv"
"$SKJUMP" db export --db "$DB" --table study_trials --out "$TMP/after_trials.csv"
cmp "$TMP/before_posture.csv" "$TMP/after_posture.csv" || fail "previous take-off results changed"
cmp "$TMP/before_trials.csv" "$TMP/after_trials.csv" || fail "previous trials changed"
# and the database still takes writes
"$SKJUMP" db add "$TMP"/second/*/results.json --db "$DB" > /dev/null 2>&1
"$SKJUMP" db info --db "$DB" --json > "$TMP/final.json"
$PY -c "import json,sys; i=json.load(open('$TMP/final.json')); sys.exit(0 if i['rows']['trials']==36 and i['integrity_check']=='ok' else 1)" \
  || fail "the database does not take writes after the crash"

# kill -9 during `skjump analyze --db`, after the results are written inside the transaction
"$SKJUMP" synth --out "$TMP/trial" --barrier off > /dev/null 2>&1 || fail "synth"
"$SKJUMP" db export --db "$DB" --table study_trials --out "$TMP/before_analyze.csv"
SKJUMP_TEST_STORE_DELAY_MS=30000 "$SKJUMP" analyze "$TMP/trial/trial.json" --out "$TMP/analysis" --db "$DB" \
  --no-overlay --no-report > /dev/null 2> "$TMP/analyze.err" &
WRITER=$!
for _ in $(seq 1 1200); do
  grep -q "results written, committing" "$TMP/analyze.err" 2> /dev/null && break
  kill -0 "$WRITER" 2> /dev/null || break
  sleep 0.05
done
grep -q "results written, committing" "$TMP/analyze.err" || fail "analyze did not reach the database: $(cat "$TMP/analyze.err")"
kill -9 "$WRITER"
wait "$WRITER" 2> /dev/null || true
WRITER=""
[ -e "$TMP/analysis" ] && fail "the killed analyze left a results folder"
"$SKJUMP" db info --db "$DB" --json > "$TMP/after_analyze.json"
$PY -c "import json,sys; i=json.load(open('$TMP/after_analyze.json')); sys.exit(0 if i['rows']['trials']==36 and i['integrity_check']=='ok' else 1)" \
  || fail "the database changed or is damaged after the killed analyze"
"$SKJUMP" db export --db "$DB" --table study_trials --out "$TMP/after_analyze.csv"
cmp "$TMP/before_analyze.csv" "$TMP/after_analyze.csv" || fail "the killed analyze changed the stored trials"
echo "study crash test passed"
