#!/usr/bin/env bash
# CSV files as labs export them: a synthetic trial's force.csv, its truth landmarks, a DeepLabCut
# file made from them and a control-point file, rewritten semicolon-separated with decimal commas,
# a UTF-8 byte-order mark and CRLF line ends (and tab-separated), give the same force metrics,
# kinematics, imported landmarks, calibration and analyze results as the plain files (within 1e-9
# relative), and the dialect is stated (skjump force's table and JSON, results.json's force and
# analyze's summary, kinematics.json, notes on stderr). An
# ambiguous file (mixed delimiters, mixed decimal separators) exits 2 naming the file and line;
# a column list in a message shows invisible characters escaped.
# Usage: tests/csv_dialect_test.sh path/to/skjump
set -u
SKJUMP=$(realpath "${1:?usage: csv_dialect_test.sh path/to/skjump}")
SRC=${SKJUMP_SOURCE_DIR:-$(cd "$(dirname "$0")/.." && pwd)}
export SKJUMP_DATA=${SKJUMP_DATA:-$SRC/data}
PY=/usr/bin/python3
TMP=$(mktemp -d)
trap 'rm -rf "$TMP"' EXIT
failures=0
fail() { echo "FAIL: $*"; failures=$((failures + 1)); }

# convert.py SRC DST DELIMITER(comma|semicolon|tab) [--decimal-comma] [--bom] [--crlf]
cat > "$TMP/convert.py" <<'PYEOF'
import csv, re, sys
src, dst, name = sys.argv[1:4]
flags = set(sys.argv[4:])
delimiter = {"comma": ",", "semicolon": ";", "tab": "\t"}[name]
number = re.compile(r"^[+-]?\d*\.\d+([eE][+-]?\d+)?$")
lines = open(src, newline="").read().splitlines()
out = []
for line in lines:
    if line.startswith("#") or not line:
        out.append(line)
        continue
    cells = next(csv.reader([line]))
    if "--decimal-comma" in flags:
        cells = [c.replace(".", ",") if number.match(c) else c for c in cells]
    out.append(delimiter.join(cells))
text = ("\r\n" if "--crlf" in flags else "\n").join(out) + ("\r\n" if "--crlf" in flags else "\n")
open(dst, "wb").write((b"\xef\xbb\xbf" if "--bom" in flags else b"") + text.encode())
PYEOF

# same.py A B [IGNORED_KEY...]: every number in two JSON files (or two CSV files) within 1e-9 relative.
cat > "$TMP/same.py" <<'PYEOF'
import csv, json, math, sys
a, b, ignored = sys.argv[1], sys.argv[2], set(sys.argv[3:])
def close(x, y, where):
    if isinstance(x, bool) or not isinstance(x, (int, float)):
        assert x == y, f"{where}: {x!r} != {y!r}"
        return 1
    if math.isnan(x) and math.isnan(y):
        return 1
    assert abs(x - y) <= 1e-9 * max(abs(x), abs(y)) + 1e-300, f"{where}: {x!r} != {y!r}"
    return 1
def walk(x, y, where):
    if isinstance(x, dict):
        assert set(x) - ignored == set(y) - ignored, f"{where}: keys differ: {set(x) ^ set(y)}"
        return sum(walk(x[k], y[k], f"{where}.{k}") for k in x if k not in ignored)
    if isinstance(x, list):
        assert len(x) == len(y), f"{where}: lengths {len(x)} != {len(y)}"
        return sum(walk(p, q, f"{where}[{i}]") for i, (p, q) in enumerate(zip(x, y)))
    return close(x, y, where)
if a.endswith(".csv"):
    ra, rb = list(csv.reader(open(a))), list(csv.reader(open(b)))
    assert ra[0] == rb[0] and len(ra) == len(rb), "headers or row counts differ"
    def to(c):  # numbers as numbers; a label or the units row ("# units", "deg") as text
        try:
            return float(c) if c else float("nan")
        except ValueError:
            return c
    n = sum(close(to(p), to(q), f"line {i + 1}") for i, (x, y) in enumerate(zip(ra[1:], rb[1:]), 1) for p, q in zip(x, y))
else:
    n = walk(json.load(open(a)), json.load(open(b)), "")
print(f"{n} values equal")
PYEOF

# expect_exit2 DESCRIPTION PATTERN command...: exit 2 and PATTERN (grep -E) in stderr.
expect_exit2() {
  local what=$1 pattern=$2; shift 2
  "$@" > "$TMP/out.txt" 2> "$TMP/err.txt"
  local got=$?
  [ "$got" = 2 ] || { fail "$what: exit $got, expected 2"; sed 's/^/    /' "$TMP/err.txt" | head -5; return; }
  grep -Eq -- "$pattern" "$TMP/err.txt" || fail "$what: message lacks '$pattern': $(cat "$TMP/err.txt")"
}

S="$TMP/trial"
"$SKJUMP" synth --out "$S" --seed 11 > /dev/null 2> "$TMP/synth.err" || { cat "$TMP/synth.err"; echo "FAIL: synth"; exit 1; }
EU="semicolon-separated, decimal comma, UTF-8 BOM, CRLF"

# ---- force.csv ----
$PY "$TMP/convert.py" "$S/force.csv" "$TMP/force_eu.csv" semicolon --decimal-comma --bom --crlf
$PY "$TMP/convert.py" "$S/force.csv" "$TMP/force_tab.csv" tab --decimal-comma
grep -q ',' "$TMP/force_eu.csv" && head -c 3 "$TMP/force_eu.csv" | od -An -tx1 | grep -q "ef bb bf" || fail "conversion did not make a BOM file with decimal commas"
"$SKJUMP" force "$S/force.csv" --trial "$S/trial.json" --json > "$TMP/force_plain.json" || fail "force, plain: exit $?"
"$SKJUMP" force "$TMP/force_eu.csv" --trial "$S/trial.json" --json > "$TMP/force_eu.json" || fail "force, $EU: exit $?"
"$SKJUMP" force "$TMP/force_tab.csv" --trial "$S/trial.json" --json > "$TMP/force_tab.json" || fail "force, tab: exit $?"
for variant in eu tab; do
  echo -n "force metrics, $variant: "
  $PY "$TMP/same.py" "$TMP/force_plain.json" "$TMP/force_$variant.json" source file_dialect || fail "force metrics differ ($variant)"
done
[ "$(jq -r .file_dialect "$TMP/force_plain.json")" = "comma-separated" ] || fail "plain force file_dialect: $(jq -r .file_dialect "$TMP/force_plain.json")"
[ "$(jq -r .file_dialect "$TMP/force_eu.json")" = "$EU" ] || fail "force file_dialect: $(jq -r .file_dialect "$TMP/force_eu.json")"
[ "$(jq -r .file_dialect "$TMP/force_tab.json")" = "tab-separated, decimal comma" ] || fail "tab file_dialect: $(jq -r .file_dialect "$TMP/force_tab.json")"
jq -e '.F2_F1 > 0 and .Vmax > 0' "$TMP/force_eu.json" > /dev/null || fail "no force metrics from the converted file"
"$SKJUMP" force "$TMP/force_eu.csv" --trial "$S/trial.json" > "$TMP/force_table.txt" || fail "force table: exit $?"
grep -qx "file dialect: $EU" "$TMP/force_table.txt" || fail "force table does not state the dialect: $(head -3 "$TMP/force_table.txt")"

# ---- truth landmarks (metres) through skjump kinematics ----
$PY "$TMP/convert.py" "$S/truth/frames.csv" "$TMP/frames_eu.csv" semicolon --decimal-comma --bom --crlf
t0=$(jq '.sync.frame0_time' "$S/truth/takeoff.json")
mkdir -p "$TMP/k_plain" "$TMP/k_eu"
"$SKJUMP" kinematics "$S/truth/frames.csv" --world --athlete "$S/trial.json" --t0 "$t0" --photocell-time 0 --label truth \
  --out "$TMP/k_plain/kinematics.csv" > /dev/null 2> "$TMP/k_plain.err" || fail "kinematics, plain: exit $?"
"$SKJUMP" kinematics "$TMP/frames_eu.csv" --world --athlete "$S/trial.json" --t0 "$t0" --photocell-time 0 --label truth \
  --out "$TMP/k_eu/kinematics.csv" > /dev/null 2> "$TMP/k_eu.err" || fail "kinematics, $EU: exit $?: $(cat "$TMP/k_eu.err")"
for f in kinematics.csv by_distance.csv; do
  echo -n "kinematics $f: "
  $PY "$TMP/same.py" "$TMP/k_plain/$f" "$TMP/k_eu/$f" || fail "kinematics $f differs"
done
echo -n "kinematics.json: "
$PY "$TMP/same.py" "$TMP/k_plain/kinematics.json" "$TMP/k_eu/kinematics.json" landmarks_file_dialect source || fail "kinematics.json differs"
[ "$(jq -r .landmarks_file_dialect "$TMP/k_eu/kinematics.json")" = "$EU" ] || fail "kinematics.json does not state the dialect"
grep -q "is $EU" "$TMP/k_eu.err" || fail "kinematics does not note the dialect: $(cat "$TMP/k_eu.err")"
grep -q "is comma-separated" "$TMP/k_plain.err" && fail "kinematics notes the plain dialect"

# ---- DeepLabCut CSV (made from the truth) through import-landmarks ----
$PY "$SRC/tests/data/vision/make_dlc_csv.py" "$S/truth/frames.csv" "$TMP/ext" > /dev/null || fail "make_dlc_csv.py"
$PY "$TMP/convert.py" "$TMP/ext/dlc.csv" "$TMP/dlc_eu.csv" semicolon --decimal-comma --bom --crlf
MAP=(--map RShoulder=shoulder,RHip=hip,RKnee=knee --map RAnkle=ankle,RToe=toe)
"$SKJUMP" import-landmarks --dlc "$TMP/ext/dlc.csv" "${MAP[@]}" --out "$TMP/dlc_plain_out.csv" > /dev/null || fail "DLC, plain: exit $?"
"$SKJUMP" import-landmarks --dlc "$TMP/dlc_eu.csv" "${MAP[@]}" --out "$TMP/dlc_eu_out.csv" > /dev/null 2> "$TMP/dlc.err" \
  || fail "DLC, $EU: exit $?: $(cat "$TMP/dlc.err")"
echo -n "DeepLabCut import: "
$PY "$TMP/same.py" "$TMP/dlc_plain_out.csv" "$TMP/dlc_eu_out.csv" || fail "DLC import differs"

# ---- control points through skjump calibrate ----
POINTS="$SRC/tests/data/calib/points_world.csv"
$PY "$TMP/convert.py" "$POINTS" "$TMP/points_eu.csv" semicolon --decimal-comma --bom --crlf
"$SKJUMP" calibrate --points "$POINTS" --image-size 640x480 --out "$TMP/calib_plain.json" > /dev/null || fail "calibrate, plain: exit $?"
"$SKJUMP" calibrate --points "$TMP/points_eu.csv" --image-size 640x480 --out "$TMP/calib_eu.json" > /dev/null 2> "$TMP/calib.err" \
  || fail "calibrate, $EU: exit $?: $(cat "$TMP/calib.err")"
echo -n "calibration: "
$PY "$TMP/same.py" "$TMP/calib_plain.json" "$TMP/calib_eu.json" source points_file created || fail "calibration differs"
grep -q "points_eu.csv is $EU" "$TMP/calib.err" || fail "calibrate does not note the dialect: $(cat "$TMP/calib.err")"

# ---- skjump analyze with a lab's force and landmark files (the truth's pixels inside the image) ----
$PY "$SRC/tests/data/analysis/truth_pixel_landmarks.py" "$S" "$S/landmarks.csv" || fail "truth_pixel_landmarks.py"
jq 'del(.seeds) | .landmarks = "landmarks.csv"' "$S/trial.json" > "$S/trial_plain.json"
jq 'del(.seeds) | .landmarks = "landmarks_eu.csv" | .force.file = "force_eu.csv"' "$S/trial.json" > "$S/trial_eu.json"
$PY "$TMP/convert.py" "$S/landmarks.csv" "$S/landmarks_eu.csv" semicolon --decimal-comma --bom --crlf
cp "$TMP/force_eu.csv" "$S/force_eu.csv"
for name in plain eu; do
  "$SKJUMP" analyze "$S/trial_$name.json" --out "$TMP/r_$name" --no-overlay --no-report --quiet > "$TMP/r_$name.txt" \
    || fail "analyze, $name: exit $?"
done
echo -n "analyze results.json: "
$PY "$TMP/same.py" "$TMP/r_plain/results.json" "$TMP/r_eu/results.json" \
  inputs id file source file_dialect stage_seconds stage_cpu_seconds label seconds cpu_seconds || fail "analyze results differ"
[ "$(jq -r .force.file_dialect "$TMP/r_eu/results.json")" = "$EU" ] || fail "results.json force.file_dialect"
[ "$(jq -r .force.file_dialect "$TMP/r_plain/results.json")" = "comma-separated" ] || fail "results.json plain force.file_dialect"
grep -qx "  Force file: $EU" "$TMP/r_eu.txt" || fail "analyze's summary does not state the force file's dialect"
grep -q "Force file:" "$TMP/r_plain.txt" && fail "analyze's summary states a plain force file's dialect"
$PY "$SRC/tests/data/analysis/validate_results.py" "$SRC/data/schema/results.schema.json" "$TMP/r_eu/results.json" \
  > /dev/null || fail "results.json of the converted files against the schema"

# ---- ambiguous files and messages ----
printf 't,Fa;pc0\n0,1;2\n' > "$TMP/mixed.csv"
expect_exit2 "mixed delimiters" "mixed.csv:line 1 \(the header\).*mixes delimiters" \
  "$SKJUMP" force "$TMP/mixed.csv" --trial "$S/trial.json"
{ head -1 "$TMP/force_eu.csv"; printf '0,5;600.5;1;1;1;1\r\n0,6;600,5;1;1;1;1\r\n'; } > "$TMP/mixed_decimal.csv"
expect_exit2 "mixed decimal separators" "mixed_decimal.csv:line 2: mixes decimal commas .* and decimal points" \
  "$SKJUMP" force "$TMP/mixed_decimal.csv" --trial "$S/trial.json"
# A header with a no-break space glued to a name, in a BOM + CRLF file: the column list shows it
# escaped and carries no BOM, CR or other control bytes.
$PY - "$TMP/force_eu.csv" "$TMP/nbsp.csv" <<'PYEOF'
import sys
data = open(sys.argv[1], "rb").read()
head, rest = data.split(b"\r\n", 1)
open(sys.argv[2], "wb").write(head.replace(b";Fa;", b";Fa\xc2\xa0;") + b"\r\n" + rest)
PYEOF
expect_exit2 "column with a no-break space" "no column 'Fa' \(columns: t,Fa\\\\u\{00A0\},pc" \
  "$SKJUMP" force "$TMP/nbsp.csv" --trial "$S/trial.json"
$PY - "$TMP/err.txt" <<'PYEOF' || fail "the message holds invisible characters"
import sys
data = open(sys.argv[1], "rb").read()
bad = [b for b in data if (b < 0x20 and b != 0x0a) or b == 0x7f]
assert not bad and b"\xef\xbb\xbf" not in data and b"\xc2\xa0" not in data, data
PYEOF

[ "$failures" = 0 ] || { echo "$failures failure(s)"; exit 1; }
echo "csv dialect test passed"
