#!/usr/bin/env bash
# The exports and the overlay's layout, end to end on a small synthetic trial (640x480, the
# truth's pixels as the landmark file, so no tracking):
# - analyze writes trial.xlsx (sheets posture, by_distance, force_metrics; read back with zipfile
#   and the XML: a units row under the header, the values of the CSVs), takeoff_posture.csv,
#   by_distance.csv and force_metrics.csv with the trial label in every row, a units row and
#   rounded values (angles 0.1 deg, velocities 0.01 m/s, forces 0.01 N/kg, positions mm);
# - --csv-dialect excel-de --label: every CSV round-trips through Python's csv with delimiter ';'
#   and decimal commas to the plain run's values; kinematics --csv-dialect/--label/--append-posture
#   and force --metrics/--label/--csv-dialect likewise; a wrong dialect exits 2 naming the option;
# - overlay.mp4's take-off frame and the frame 20 later, decoded: no two text boxes of the layout
#   record (overlay_layout.json) overlap, every box holds drawn pixels (it differs from the input
#   video there), every posture value is drawn and equals kinematics.csv's (and, from the take-off
#   on, takeoff_posture.csv's); skjump overlay --results --crop --layout keeps it inside the crop.
# Usage: tests/exports_overlay_test.sh path/to/skjump
set -u
SKJUMP=$(realpath "${1:?usage: exports_overlay_test.sh path/to/skjump}")
SRC=${SKJUMP_SOURCE_DIR:-$(cd "$(dirname "$0")/.." && pwd)}
export SKJUMP_DATA=${SKJUMP_DATA:-$SRC/data}
PY=/usr/bin/python3
TMP=$(mktemp -d)
trap 'rm -rf "$TMP"' EXIT
failures=0
fail() { echo "FAIL: $*"; failures=$((failures + 1)); }

S="$TMP/trial"
"$SKJUMP" synth --out "$S" --seed 7 --width 640 --height 480 > /dev/null 2> "$TMP/synth.err" || { cat "$TMP/synth.err"; echo "FAIL: synth"; exit 1; }
$PY "$SRC/tests/data/analysis/truth_pixel_landmarks.py" "$S" "$S/landmarks.csv" || fail "truth_pixel_landmarks.py"
jq 'del(.seeds) | .landmarks = "landmarks.csv" | .recorded = "2026-01-05 10:31"' "$S/trial.json" > "$S/jump1.json"

"$SKJUMP" analyze "$S/jump1.json" --out "$TMP/plain" --no-report --quiet > "$TMP/plain.txt" || fail "analyze: exit $?"
grep -q "trial.xlsx" "$TMP/plain.txt" || fail "the summary does not name trial.xlsx"
"$SKJUMP" analyze "$S/jump1.json" --out "$TMP/de" --no-report --no-overlay --quiet --csv-dialect excel-de --label "Jump A; run 2" \
  > /dev/null || fail "analyze --csv-dialect excel-de: exit $?"

# ---- CSVs and the workbook ----
$PY - "$TMP/plain" "$TMP/de" <<'PYEOF' || fail "exports"
import csv, io, math, re, sys, zipfile
import xml.etree.ElementTree as ET
plain, de = sys.argv[1:3]
STEPS = {"deg": 0.1, "deg/s": 0.1, "m/s": 0.01, "N/kg": 0.01, "m": 0.001}

def rows(path, delimiter=","):
    raw = open(path, "rb").read()
    if delimiter == ";":
        assert raw.startswith(b"\xef\xbb\xbf") and b"\r\n" in raw, f"{path}: no BOM or CRLF"
    table = list(csv.reader(io.StringIO(raw.decode("utf-8-sig"), newline=""), delimiter=delimiter))
    return table[0], table[1], table[2:]

def number(cell, comma=False):
    if cell == "":
        return math.nan
    if comma:
        assert "." not in cell, f"decimal point in {cell!r}"
        cell = cell.replace(",", ".")
    return float(cell)

label = "jump1 2026-01-05 10:31"
for name in ("takeoff_posture", "by_distance", "force_metrics"):
    header, units, body = rows(f"{plain}/{name}.csv")
    assert units[0].startswith("# units"), (name, units)
    assert header[0] == "trial" and all(r[0] == label for r in body), (name, [r[0] for r in body])
    for c, unit in enumerate(units[1:], 1):  # rounded to at most the unit's step (core/quantities.h): no 17-digit numbers
        for r in body:
            if r[c] and unit in STEPS:
                decimals = len(r[c].split(".")[1]) if "." in r[c] else 0
                assert 10 ** -decimals >= STEPS[unit] - 1e-12, (name, header[c], r[c], unit)  # no finer than the step
    h2, u2, b2 = rows(f"{de}/{name}.csv", ";")
    assert h2 == header and u2 == units and len(b2) == len(body), name
    assert all(r[0] == "Jump A; run 2" for r in b2), name
    for r, s in zip(body, b2):
        for c in range(1, len(header)):
            x, y = number(r[c]), number(s[c], comma=True)
            assert (math.isnan(x) and math.isnan(y)) or x == y, (name, header[c], r[c], s[c])
    print(f"ok  {name}.csv: {len(body)} row(s), {len(header)} columns, units row, excel-de equal")
h, u, b = rows(f"{plain}/takeoff_posture.csv")
p = dict(zip(h, b[0]))
for q in ("epsilon", "hip", "knee", "tau", "kappa", "theta", "gamma", "alpha"):
    assert re.fullmatch(r"-?\d+\.\d", p[q]), (q, p[q])
kin_plain = list(csv.reader(open(f"{plain}/kinematics.csv")))
kin_de = list(csv.reader(io.StringIO(open(f"{de}/kinematics.csv", encoding="utf-8-sig", newline="").read()), delimiter=";"))
assert kin_plain[0] == kin_de[0] and len(kin_plain) == len(kin_de)
assert all(number(a, False) == number(b, True) or (a == b == "") for ra, rb in zip(kin_plain[1:], kin_de[1:]) for a, b in zip(ra, rb))
print(f"ok  kinematics.csv excel-de: {len(kin_de) - 1} rows equal")

# trial.xlsx: zipfile + the sheets' XML, shared strings resolved.
ns = {"m": "http://schemas.openxmlformats.org/spreadsheetml/2006/main"}
z = zipfile.ZipFile(f"{plain}/trial.xlsx")
names = [s.get("name") for s in ET.fromstring(z.read("xl/workbook.xml")).find("m:sheets", ns)]
assert names == ["posture", "by_distance", "force_metrics"], names
shared = [si.findtext(".//m:t", "", ns) for si in ET.fromstring(z.read("xl/sharedStrings.xml")).findall("m:si", ns)]
for k, name in enumerate(names, 1):
    sheet = ET.fromstring(z.read(f"xl/worksheets/sheet{k}.xml"))
    grid = []
    for row in sheet.find("m:sheetData", ns):
        cells = {}
        for c in row:  # placed by their reference ("B2"): blank cells may be left out
            v = c.findtext("m:v", None, ns)
            column = sum((ord(ch) - 64) * 26 ** i for i, ch in enumerate(reversed(re.match(r"[A-Z]+", c.get("r")).group())))
            cells[column - 1] = shared[int(v)] if c.get("t") == "s" else (float(v) if v is not None else "")
        grid.append([cells.get(i, "") for i in range(max(cells) + 1)])
    csv_name = {"posture": "takeoff_posture"}.get(name, name)
    header, units, body = rows(f"{plain}/{csv_name}.csv")
    assert grid[0] == header, (name, grid[0])
    units_row = grid[1] + [""] * (len(header) - len(grid[1]))
    assert units_row[0] == "units" and units_row[1:] == units[1:], (name, grid[1], units)
    for r_x, r_c in zip(grid[2:], body):
        assert r_x[0] == label
        for c in range(1, len(header)):
            if r_c[c]:
                assert abs(r_x[c] - float(r_c[c])) < 1e-9, (name, header[c], r_x[c], r_c[c])
    print(f"ok  trial.xlsx sheet {name}: header, units row {grid[1][1:4]}..., {len(grid) - 2} row(s) equal to the CSV")
PYEOF

# ---- overlay: the layout record against the decoded frames ----
$PY - "$TMP/plain" "$S/video.mp4" <<'PYEOF' || fail "overlay layout"
import csv, json, sys
import cv2
import numpy as np
results, video = sys.argv[1:3]
layout = {f["frame"]: f["texts"] for f in json.load(open(f"{results}/overlay_layout.json"))["frames"]}
posture = [r for r in csv.DictReader(open(f"{results}/takeoff_posture.csv")) if not r["trial"].startswith("#")][0]
kin = {int(r["frame"]): r for r in csv.DictReader(open(f"{results}/kinematics.csv"))}
takeoff = round(float(posture["frame"]))
QUANTITIES = ["epsilon", "hip", "knee", "tau", "kappa", "theta", "gamma", "alpha", "beta", "sigma"]

def frames(path, wanted):
    cap, out, n = cv2.VideoCapture(path), {}, 0
    while len(out) < len(wanted):
        ok, image = cap.read()
        assert ok, f"{path}: frame {n} not decoded"
        if n in wanted:
            out[n] = image
        n += 1
    return out

wanted = {takeoff, takeoff + 20}
drawn, source = frames(f"{results}/overlay.mp4", wanted), frames(video, wanted)
for n in sorted(wanted):
    texts = layout[n]
    boxes = [(x, y, w, h) for x, y, w, h, *_ in texts]
    for i, (a, ta) in enumerate(zip(boxes, texts)):
        x, y, w, h = a
        assert x >= 0 and y >= 0 and x + w <= 640 and y + h <= 480, ta
        changed = np.abs(drawn[n][y:y + h, x:x + w].astype(int) - source[n][y:y + h, x:x + w].astype(int)).max(axis=2) > 60
        assert changed.sum() >= 4, f"frame {n}: {ta[6]!r} not drawn in its box"
        for b, tb in zip(boxes[i + 1:], texts[i + 1:]):
            overlap = max(0, min(x + w, b[0] + b[2]) - max(x, b[0])) * max(0, min(y + h, b[1] + b[3]) - max(y, b[1]))
            assert overlap == 0, f"frame {n}: {ta[6]!r} overlaps {tb[6]!r}"
    by_key = {t[5]: t[6] for t in texts if t[5]}
    for q in QUANTITIES:
        now = by_key.get(q, "(missing)")
        assert now == "%.1f\u00b0" % float(kin[n][q]), (n, q, now, kin[n][q])
        at = by_key.get(q + "@takeoff", "(missing)")
        assert at == posture[q] + "\u00b0", (n, q, at, posture[q])
    assert any(t[4] == "banner" for t in texts) == (n == takeoff), n
    roles = sorted({t[4] for t in texts})
    print(f"ok  overlay frame {n}: {len(texts)} strings ({', '.join(roles)}), none overlapping, all drawn, "
          f"{len(QUANTITIES)} posture values now and at take-off")
PYEOF

"$SKJUMP" overlay --results "$TMP/plain" --out "$TMP/crop.mp4" --crop 480x360 --layout "$TMP/crop_layout.json" > /dev/null 2>&1 \
  || fail "overlay --results --crop --layout: exit $?"
$PY - "$TMP/crop_layout.json" <<'PYEOF' || fail "cropped overlay layout"
import json, sys
doc = json.load(open(sys.argv[1]))
assert (doc["width"], doc["height"]) == (480, 360), doc["width"]
worst = 0
for f in doc["frames"]:
    b = [t[:4] for t in f["texts"]]
    assert all(x >= 0 and y >= 0 and x + w <= 480 and y + h <= 360 for x, y, w, h in b), f["frame"]
    for i, (x, y, w, h) in enumerate(b):
        for u, v, s, t in b[i + 1:]:
            assert min(x + w, u + s) <= max(x, u) or min(y + h, v + t) <= max(y, v), (f["frame"], f["texts"][i])
    worst = max(worst, len(b))
print(f"ok  overlay --crop 480x360 --layout: {len(doc['frames'])} frames, up to {worst} strings, none overlapping or outside")
PYEOF

# ---- skjump kinematics and skjump force with the dialect and the label ----
t0=$(jq '.sync.frame0_time' "$S/truth/takeoff.json")
mkdir -p "$TMP/k1" "$TMP/k2" "$TMP/k3"
K=(kinematics "$S/truth/frames.csv" --world --athlete "$S/trial.json" --t0 "$t0" --photocell-time 0)
"$SKJUMP" "${K[@]}" --out "$TMP/k1/kinematics.csv" --csv-dialect excel-de --label "jump 1" --append-posture "$TMP/season.csv" \
  > /dev/null 2>&1 || fail "kinematics --csv-dialect excel-de: exit $?"
"$SKJUMP" "${K[@]}" --out "$TMP/k2/kinematics.csv" --csv-dialect excel-de --label "jump 2" --append-posture "$TMP/season.csv" \
  > /dev/null 2>&1 || fail "kinematics, second jump appended: exit $?"
"$SKJUMP" "${K[@]}" --out "$TMP/k3/kinematics.csv" --label "jump 3" --append-posture "$TMP/season.csv" > /dev/null 2> "$TMP/err.txt"
[ $? = 2 ] && grep -q "season.csv.*not --csv-dialect plain" "$TMP/err.txt" || fail "a plain row appended to an excel-de file: $(cat "$TMP/err.txt")"
[ -e "$TMP/k3/kinematics.csv" ] && fail "outputs written although the append was refused"
"$SKJUMP" force "$S/force.csv" --trial "$S/jump1.json" --metrics "$TMP/fm.csv" --csv-dialect excel-de --label "jump 1" > /dev/null \
  || fail "force --metrics: exit $?"
"$SKJUMP" force "$S/force.csv" --trial "$S/jump1.json" --metrics "$TMP/fm_default.csv" > /dev/null || fail "force --metrics (default label)"
$PY - "$TMP" <<'PYEOF' || fail "kinematics/force exports"
import csv, io, sys
tmp = sys.argv[1]
def table(path, delimiter=";"):
    return list(csv.reader(io.StringIO(open(path, encoding="utf-8-sig", newline="").read()), delimiter=delimiter))
season = table(f"{tmp}/season.csv")
assert [r[0] for r in season] == ["trial", "# units", "jump 1", "jump 2"], [r[0] for r in season]
assert season[2][1:] == season[3][1:] and "," in season[2][season[0].index("epsilon")]
by = table(f"{tmp}/k1/by_distance.csv")
assert by[0][:2] == ["trial", "distance"] and all(r[0] == "jump 1" for r in by[2:]) and len(by) == 8, by[0][:3]
fm = table(f"{tmp}/fm.csv")
assert fm[0][:3] == ["trial", "F_mean_6_0", "Fz_peak"] and fm[1][0] == "# units" and fm[2][0] == "jump 1", fm
assert float(fm[2][fm[0].index("Vmax")].replace(",", ".")) > 0
fd = table(f"{tmp}/fm_default.csv", ",")
assert fd[2][0] == "jump1 2026-01-05 10:31", fd[2][0]
print(f"ok  kinematics --append-posture excel-de: 2 labelled rows; by_distance.csv labelled; force --metrics: Vmax {fm[2][fm[0].index('Vmax')]} m/s")
PYEOF

"$SKJUMP" analyze "$S/jump1.json" --out "$TMP/bad" --csv-dialect excel --quiet > /dev/null 2> "$TMP/err.txt"
[ $? = 2 ] && grep -q -- "--csv-dialect must be 'plain'.*'excel-de'" "$TMP/err.txt" || fail "a wrong --csv-dialect: $(cat "$TMP/err.txt")"
[ -e "$TMP/bad" ] && fail "a results folder written for a wrong --csv-dialect"

[ "$failures" = 0 ] || { echo "$failures failure(s)"; exit 1; }
echo "exports and overlay layout test passed"
