#!/usr/bin/env bash
# Runner of the hostile-input suite (issue 18): every line of cases.txt runs one skjump command on
# hostile input made from ONE small synthetic trial (make_fixtures.py) and checks the README's
# promise: the exit code (2 for bad input), a message naming the file/field/option (the case's
# pattern) that says what to do, no raw library text, and no output appeared or changed (the
# checksums of the whole scratch folder before and after each case).
# Usage: run_cases.sh SKJUMP [SHARD NSHARDS]  (runs the cases i with i % NSHARDS == SHARD;
# HOSTILE_ONLY=REGEX: only the lines matching it)
set -uo pipefail
skjump="$1" shard="${2:-0}" nshards="${3:-1}"
here="$(cd "$(dirname "$0")" && pwd)"
src="${SKJUMP_SOURCE_DIR:-$(cd "$here/../.." && pwd)}"
work=$(mktemp -d) logs=$(mktemp -d)
trap 'rm -rf "$work" "$logs"' EXIT
cd "$work" || exit 1
unset DISPLAY WAYLAND_DISPLAY  # digitize and --pick-origin must refuse, never open a window

"$skjump" synth --out t0 --width 320 --height 240 >/dev/null 2>"$logs/synth" || { cat "$logs/synth"; exit 1; }
"$skjump" analyze t0/trial.json --out r --no-overlay --no-report --quiet >/dev/null 2>"$logs/analyze" ||
  { cat "$logs/analyze"; exit 1; }
mkdir -p db o && "$skjump" db add r/results.json --db db/study.db >/dev/null 2>&1 || { echo "FAIL: db add"; exit 1; }
/usr/bin/python3 "$here/make_fixtures.py" "$src" || exit 1

checksums() {  # every path and the checksum of every file of the scratch folder (but db/: study and
  # db commands that read it may checkpoint it; the per-case snapshots list those as open cases)
  { find . -path ./db -prune -o -printf '%y %p\n' | sort; find . -path ./db -prune -o -type f -print0 | sort -z | xargs -0 sha256sum; } | sha256sum
}
snapshot() {  # per case, cheaper: every path, and every file's size and change times (any write
  # shows; a folder's own times do not count: a staging folder made and removed again leaves nothing)
  find . \( -type f -printf '%p %s %T@ %C@\n' \) -o -printf '%y %p\n' | sort | sha256sum
}
# A message says what to do: a parenthesised fix, an option to use, or the usage hint.
fix_pattern='at least |\(.+\)|--[a-z]|Run with --help|(use|give|write|check|remove|choose|rename|add|set|pass|delete|move|expected|must|should|needs?) '
failures=0 cases=0 index=0
start_sums=$(checksums)
while IFS= read -r line; do
  [[ -z "${line// }" || "$line" == \#* ]] && continue
  index=$((index + 1))
  (( (index - 1) % nshards == shard )) || continue
  [[ -n "${HOSTILE_ONLY:-}" && ! "$line" =~ $HOSTILE_ONLY ]] && continue  # by hand: the cases matching a regex
  # Fields end at " | " (a pattern's own alternatives are written without spaces: a|b).
  code="${line%% | *}" rest="${line#* | }"
  pattern="${rest%% | *}" command="${rest#* | }"
  code="${code// }" pattern="${pattern# }"
  open=0
  [[ "$code" == !* ]] && open=1 code="${code#!}"
  command="${command//SRC/$src}"
  read -ra args <<<"$command"
  before=$(snapshot)
  rc=0
  timeout 120 "$skjump" "${args[@]}" >"$logs/out" 2>"$logs/err" </dev/null || rc=$?
  after=$(snapshot)
  problem=""
  if [[ $rc != "$code" ]]; then problem="exit $rc, wanted $code"
  elif [[ $code == 2 ]] && ! grep -Eq -e "$pattern" "$logs/err"; then problem="message lacks /$pattern/"
  elif [[ $code == 2 ]] && ! grep -Eq -e "$fix_pattern" "$logs/err"; then problem="message says no fix"
  elif grep -q "json.exception\|terminate called\|internal error\|what():\|OpenCV(\|GStreamer\|moov atom" "$logs/err"; then
    problem="raw library text"
  elif [[ $code != 0 && "$before" != "$after" ]]; then problem="outputs appeared or changed"
  fi
  # "!" before the exit code: a known open bug (listed, not counted as passed, not failing the
  # suite); when it passes, the mark is to be removed.
  if [[ $open == 1 ]]; then
    [[ -n "$problem" ]] && result=open || result=fixed
    echo "${result^^} [$index] skjump $command: ${problem:-passes now: remove the '!'}"
  elif [[ -n "$problem" ]]; then
    result=fail failures=$((failures + 1))
    echo "FAIL [$index] skjump $command: $problem :: $(head -c 500 "$logs/err" | tr '\n' ' ')"
  else
    result=pass cases=$((cases + 1))
  fi
  rm -rf o && mkdir o
  echo "${args[0]} $result" >>"$logs/tally"
done <"$here/cases.txt"
rm -rf o && mkdir o
if [[ "$(checksums)" != "$start_sums" ]]; then failures=$((failures + 1)); echo "FAIL: the scratch folder's checksums changed"; fi
tally=$(sort "$logs/tally" | uniq -c | tr -s ' ' | tr '\n' ';')
echo "hostile cases (shard $shard of $nshards): $cases passed, $failures failed; per command: $tally"
[[ $failures == 0 ]]
