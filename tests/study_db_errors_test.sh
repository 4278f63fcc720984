#!/usr/bin/env bash
# Bad input to the study database commands: clear errors, exit code 2, the database untouched.
set -euo pipefail
SKJUMP=$1
DATA="${SKJUMP_SOURCE_DIR:-$(cd "$(dirname "$0")/.." && pwd)}/tests/data/study"
PY=/usr/bin/python3
TMP=$(mktemp -d)
trap 'rm -rf "$TMP"' EXIT
fail() { echo "FAIL: $*" >&2; exit 1; }
# expect_exit2 MESSAGE-PATTERN command...: exit code 2 and the pattern in stderr
expect_exit2() {
  local pattern=$1; shift
  set +e; "$@" > "$TMP/out.txt" 2> "$TMP/err.txt"; local rc=$?; set -e
  [ $rc -eq 2 ] || { cat "$TMP/err.txt"; fail "exit $rc (expected 2): $*"; }
  grep -q -- "$pattern" "$TMP/err.txt" || { cat "$TMP/err.txt"; fail "message lacks '$pattern': $*"; }
}
checksum() { sha256sum "$1" | cut -d' ' -f1; }

$PY "$DATA/make_season.py" "$TMP/season" --athletes 4 --trials 2
DB="$TMP/s.db"
"$SKJUMP" db add "$TMP"/season/*/results.json --db "$DB" > /dev/null
"$SKJUMP" db info --db "$DB" > /dev/null
before=$(checksum "$DB")

# a trial table with an unknown (misspelt) athlete column
printf 'athlet,round,distance\nK.F.,1,95\n' > "$TMP/bad.csv"
expect_exit2 "did you mean 'athlete'" "$SKJUMP" db import-trials "$TMP/bad.csv" --db "$DB"
printf 'round,distance\n1,95\n' > "$TMP/noathlete.csv"
expect_exit2 "no 'athlete' column" "$SKJUMP" db import-trials "$TMP/noathlete.csv" --db "$DB"
printf 'athlete,round,distance\nK.F.,1,95\nN.K.,1,far\n' > "$TMP/badnumber.csv"
expect_exit2 "line 3" "$SKJUMP" db import-trials "$TMP/badnumber.csv" --db "$DB"
[ "$(checksum "$DB")" = "$before" ] || fail "a bad trial table changed the database"
expect_exit2 "no 'athlete' column" "$SKJUMP" db import-trials "$TMP/noathlete.csv" --db "$TMP/new.db"
[ ! -e "$TMP/new.db" ] || fail "a bad trial table created a database"

# a study metric name that does not exist
expect_exit2 "no study metric named 'epsilon_9m'" "$SKJUMP" study --db "$DB" --out "$TMP/r1" --split-by epsilon_9m
expect_exit2 "no study metric named 'F2F1'" "$SKJUMP" study --db "$DB" --out "$TMP/r2" --metrics tau,F2F1
expect_exit2 "expected X:Y" "$SKJUMP" study --db "$DB" --out "$TMP/r3" --regress epsilon_0m
expect_exit2 "no athlete named" "$SKJUMP" study --db "$DB" --out "$TMP/r4" --anova-athletes Nobody
[ ! -e "$TMP/r1" ] && [ ! -e "$TMP/r4" ] || fail "an output folder was left after an error"
expect_exit2 "no table 'nope'" "$SKJUMP" db export --db "$DB" --table nope --out "$TMP/x.csv"
[ "$(checksum "$DB")" = "$before" ] || fail "a bad study call changed the database"

# a bad results document: nothing of the batch is stored
cp "$TMP/season/00_r1/results.json" "$TMP/bad_results.json"
$PY - "$TMP/bad_results.json" <<'PYEOF'
import json, sys
d = json.load(open(sys.argv[1])); d["trial"]["id"] = "new/one"; d["force"]["F2_F1"] = "high"
json.dump(d, open(sys.argv[1], "w"))
PYEOF
expect_exit2 "force.F2_F1" "$SKJUMP" db add "$TMP/season/01_r1/results.json" "$TMP/bad_results.json" --db "$DB"
printf '{"trial": ' > "$TMP/truncated.json"
expect_exit2 "truncated.json" "$SKJUMP" db add "$TMP/truncated.json" --db "$DB"
"$SKJUMP" db info --db "$DB" --json > "$TMP/info.json"
$PY -c "import json,sys; r=json.load(open('$TMP/info.json'))['rows']; sys.exit(0 if r['trials']==8 else 1)" \
  || fail "a failed batch left trials behind"

# a database of a newer schema version: refused, untouched
$PY -c "import sqlite3; c=sqlite3.connect('$TMP/future.db'); c.execute('create table t(x)'); c.execute('pragma user_version=7'); c.commit()"
future=$(checksum "$TMP/future.db")
expect_exit2 "newer than this skjump" "$SKJUMP" db add "$TMP/season/00_r1/results.json" --db "$TMP/future.db"
expect_exit2 "newer than this skjump" "$SKJUMP" study --db "$TMP/future.db" --out "$TMP/r5"
expect_exit2 "newer than this skjump" "$SKJUMP" db import-trials "$TMP/season/trials.csv" --db "$TMP/future.db"
[ "$(checksum "$TMP/future.db")" = "$future" ] || fail "the newer database was changed"

# not a database / no database
echo "not a database, just some text in a file that is long enough" > "$TMP/text.db"
expect_exit2 "not a sound SQLite database" "$SKJUMP" study --db "$TMP/text.db" --out "$TMP/r6"
expect_exit2 "no such study database" "$SKJUMP" study --db "$TMP/missing.db" --out "$TMP/r7"
[ ! -e "$TMP/missing.db" ] || fail "study created a database"
echo "study db error test passed"
