#!/usr/bin/env bash
# skjump analyze TRIAL.json with "seeds": "auto" (the joint markers of the frame where all seven
# are seen; the default synthetic trial): the take-off posture and force within check_results.py's
# bounds of the truth; a trial with an unknown "markers" value is refused naming the field.
set -euo pipefail
skjump="$1"
src="${SKJUMP_SOURCE_DIR:-$(cd "$(dirname "$0")/.." && pwd)}"
py=/usr/bin/python3
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
fail() { echo "FAIL: $*"; exit 1; }
T="$work/trial"

"$skjump" synth --out "$T" >/dev/null 2>&1 || fail "synth"
$py - "$T" <<'PY'
import json, sys
T = sys.argv[1]
trial = json.load(open(f"{T}/trial.json"))
trial["seeds"] = "auto"
json.dump(trial, open(f"{T}/auto.json", "w"), indent=1)
trial["markers"] = "maybe"
json.dump(trial, open(f"{T}/bad_markers.json", "w"), indent=1)
PY
"$skjump" analyze "$T/auto.json" --out "$work/auto" --no-overlay --no-report > "$work/auto.txt" 2> "$work/auto.err" ||
  { cat "$work/auto.err"; fail "analyze auto.json"; }
grep "analyze: seeds" "$work/auto.err"
grep -q "the joint markers on frame [0-9]*" "$work/auto.err" || fail "the seed frame is not reported"
$py "$src/tests/data/analysis/check_results.py" "$work/auto" "$T/auto.json" "$T/truth" || fail "auto seeds: results"

status=0
"$skjump" analyze "$T/bad_markers.json" --out "$work/bad" --no-overlay --no-report > "$work/bad.txt" 2>&1 || status=$?
[ "$status" = 2 ] || { cat "$work/bad.txt"; fail "bad markers: exit $status"; }
grep -q "field 'markers'" "$work/bad.txt" || { cat "$work/bad.txt"; fail "bad markers: the field is not named"; }
[ ! -e "$work/bad" ] || fail "bad markers: results written"
echo "analyze auto seeds: all checks passed"
