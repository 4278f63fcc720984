#!/usr/bin/env bash
# The installed copy (`cmake --install BUILD --prefix PREFIX`), moved as a whole to another
# folder and run from a folder outside the source tree with no SKJUMP_DATA or SKJUMP_JS: it uses
# its own data and plotting libraries (PREFIX/share/skjump, docs/install.md), and the smoke test
# (Table 6's equipment, Winter's segment table, a small synthetic trial analysed into a report) passes.
set -euo pipefail
skjump="$1"
build="$(cd "$(dirname "$skjump")/.." && pwd)"
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
fail() { echo "FAIL: $*"; exit 1; }

cmake --install "$build" --prefix "$work/prefix" >"$work/install.txt" 2>&1 || { cat "$work/install.txt"; fail "cmake --install"; }
[ -x "$work/prefix/bin/skjump" ] || fail "no PREFIX/bin/skjump"
for f in share/skjump/data/equipment/thesis_table6.json share/skjump/data/anthropometry/winter1990.json \
         share/skjump/js/vega/build/vega.min.js share/skjump/js/vega-lite/build/vega-lite.min.js \
         share/skjump/js/vega-embed/build/vega-embed.min.js; do
  [ -s "$work/prefix/$f" ] || fail "the install lacks $f"
done
mv "$work/prefix" "$work/moved"
installed="$work/moved/bin/skjump"
mkdir "$work/elsewhere"
cd "$work/elsewhere"
unset SKJUMP_DATA SKJUMP_JS SKJUMP_SOURCE_DIR

version=$("$installed" --version)
grep -q "^data: $work/moved/share/skjump/data$" <<<"$version" || fail "the moved copy does not use its own data: $version"
grep -q "^plotting libraries: $work/moved/share/skjump/js$" <<<"$version" || fail "the moved copy does not use its own plotting libraries: $version"

"$installed" athlete init athlete.json --name A --height 1.75 --body-mass 61.6 >athlete.txt || fail "athlete init"
grep -q "10.5 kg equipment (7 items, thesis Table 6) = 72.1 kg" athlete.txt || fail "Table 6 not read from the install: $(cat athlete.txt)"
"$installed" segments --height 1.75 --body-mass 61.6 --json >segments.json || fail "segments (Winter's table)"
"$installed" synth --out trial --width 480 --height 270 >/dev/null || fail "synth"
"$installed" analyze trial/trial.json --out results --quiet >summary.txt || { cat summary.txt; fail "analyze"; }
[ -s results/report.html ] && grep -q "vega" results/report.html || fail "no report with the plotting libraries inlined"
[ -s results/results.json ] || fail "no results.json"
echo "PASS: installed copy moved to another folder runs from outside the tree"
