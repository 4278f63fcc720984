#!/usr/bin/env bash
# skjump import-landmarks end to end: a DeepLabCut CSV and plain frame,x,y per-point CSVs made
# from a synthetic trial's truth (tests/data/vision/make_dlc_csv.py) are imported and compared
# with that truth: u, v to 1e-4 px, likelihood -> q exactly, missing labels stay missing, an
# unmapped body part is skipped and reported. Bad names exit 2 and write nothing.
set -euo pipefail
SKJUMP=${1:?usage: import_landmarks_test.sh path/to/skjump}
SRC=${SKJUMP_SOURCE_DIR:-$(cd "$(dirname "$0")/.." && pwd)}
PY=/usr/bin/python3
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
fail() { echo "FAIL: $*"; exit 1; }

"$SKJUMP" synth --out "$tmp/trial" >"$tmp/synth.log" 2>&1 || { cat "$tmp/synth.log"; fail "synth"; }
$PY "$SRC/tests/data/vision/make_dlc_csv.py" "$tmp/trial/truth/frames.csv" "$tmp/ext"

# compare IMPORTED EXPECTED_FILTER: every expected (frame, name) of the filter against the file.
compare() {
  $PY - "$@" <<'PY'
import csv, math, sys
imported, expected_path, which = sys.argv[1], sys.argv[2], sys.argv[3]
rows = {int(float(r["frame"])): r for r in csv.DictReader(open(imported))}
header = next(csv.reader(open(imported)))
checked = missing_ok = 0
worst = 0.0
problems = []
for e in csv.DictReader(open(expected_path)):
    frame, name = int(e["frame"]), e["name"]
    if which == "points":
        if name not in ("hip", "knee") or frame % 2 != (0 if name == "hip" else 1):
            continue
    r = rows.get(frame)
    if r is None:
        problems.append(f"frame {frame} missing"); continue
    u, v, q = r.get(name + "_u", ""), r.get(name + "_v", ""), r.get(name + "_q", "")
    if e["u"] == "":
        if which == "points":
            continue  # unlabelled in the DeepLabCut file only; the point files have every frame
        if u != "": problems.append(f"{name} frame {frame}: unlabelled in the source, imported as {u},{v}")
        missing_ok += 1
        continue
    if u == "":
        problems.append(f"{name} frame {frame}: not imported"); continue
    err = math.hypot(float(u) - float(e["u"]), float(v) - float(e["v"]))
    worst = max(worst, err)
    if err > 1e-4: problems.append(f"{name} frame {frame}: {err:.2e} px off")
    if abs(float(q) - float(e["q"])) > 1e-9: problems.append(f"{name} frame {frame}: q {q}, likelihood {e['q']}")
    checked += 1
if which == "points":
    # Frames of one file only: the other landmark is empty there.
    for f, r in rows.items():
        if (f % 2 == 0 and r["knee_u"] != "") or (f % 2 == 1 and r["hip_u"] != ""):
            problems.append(f"frame {f}: a point from the other file's frames")
    if [h for h in header if h != "frame"] != ["hip_u", "hip_v", "hip_q", "knee_u", "knee_v", "knee_q"]:
        problems.append(f"header {header}")
print(f"  {which}: {checked} points equal to truth (max {worst:.1e} px), {missing_ok} unlabelled kept empty, "
      f"{len(rows)} frames")
for p in problems[:10]: print("  FAIL:", p)
sys.exit(1 if problems or checked == 0 else 0)
PY
}

echo "DeepLabCut CSV"
"$SKJUMP" import-landmarks --dlc "$tmp/ext/dlc.csv" --map RShoulder=shoulder,RHip=hip,RKnee=knee \
  --map RAnkle=ankle,RToe=toe --out "$tmp/dlc_imported.csv" --json >"$tmp/dlc.json" || fail "DLC import"
compare "$tmp/dlc_imported.csv" "$tmp/ext/expected.csv" dlc || fail "DLC import differs from truth"
$PY - "$tmp/dlc.json" "$tmp/trial/truth/frames.csv" <<'PY' || fail "DLC import summary"
import json, sys
d = json.load(open(sys.argv[1]))
frames = sum(1 for _ in open(sys.argv[2])) - 1
assert d["skipped"] == ["nose"], d["skipped"]
assert d["frames"] == frames, (d["frames"], frames)
assert set(d["points"]) == {"shoulder", "hip", "knee", "ankle", "toe", "ski_tip", "ski_tail"}, d["points"]
assert d["points"]["hip"] == frames and d["points"]["knee"] == frames - len(range(0, frames, 17)), d["points"]
print(f"  summary: {frames} frames, skipped {d['skipped']}")
PY
# The imported file is a landmark file (docs/file_formats.md §4) with the landmarks in the standard order.
head -n 2 "$tmp/dlc_imported.csv" >"$tmp/seed_row.csv"
grep -q "^frame,shoulder_u,shoulder_v,shoulder_q,hip_u" "$tmp/seed_row.csv" || fail "imported header: $(head -n1 "$tmp/seed_row.csv")"

echo "per-point frame,x,y CSVs with a name map"
"$SKJUMP" import-landmarks --point "$tmp/ext/points/RHip.csv" --point "$tmp/ext/points/RKnee.csv" \
  --map RHip=hip,RKnee=knee --out "$tmp/points_imported.csv" >/dev/null || fail "point import with --map"
compare "$tmp/points_imported.csv" "$tmp/ext/expected.csv" points || fail "point import differs from truth"
"$SKJUMP" import-landmarks --point hip="$tmp/ext/points/RHip.csv" --point knee="$tmp/ext/points/RKnee.csv" \
  --out "$tmp/points_named.csv" >/dev/null || fail "point import with NAME=FILE"
cmp -s "$tmp/points_imported.csv" "$tmp/points_named.csv" || fail "NAME=FILE and --map give different files"

echo "bad input"
expect_exit2() {  # expect_exit2 NAME PATTERN COMMAND...
  local name=$1 pattern=$2 code=0
  shift 2
  "$@" >"$tmp/out.txt" 2>"$tmp/err.txt" || code=$?
  [ "$code" -eq 2 ] || { cat "$tmp/err.txt"; fail "$name: exit $code, expected 2"; }
  grep -qi -- "$pattern" "$tmp/err.txt" || { cat "$tmp/err.txt"; fail "$name: message lacks '$pattern'"; }
  [ ! -e "$tmp/bad.csv" ] || fail "$name: an output was written"
  echo "  ok: $name -> $(head -n1 "$tmp/err.txt")"
}
expect_exit2 "map to an unknown landmark" "elbow" \
  "$SKJUMP" import-landmarks --dlc "$tmp/ext/dlc.csv" --map RHip=elbow --out "$tmp/bad.csv"
expect_exit2 "point file without a landmark name" "RKnee" \
  "$SKJUMP" import-landmarks --point "$tmp/ext/points/RKnee.csv" --out "$tmp/bad.csv"
expect_exit2 "two files for one landmark" "knee" \
  "$SKJUMP" import-landmarks --point "$tmp/ext/points/RKnee.csv" --point knee="$tmp/ext/points/RHip.csv" \
  --map RKnee=knee --out "$tmp/bad.csv"
printf 'frame,x,y\n0,1,2\n' >"$tmp/ext/notdlc.csv"
expect_exit2 "not a DeepLabCut CSV" "notdlc.csv" \
  "$SKJUMP" import-landmarks --dlc "$tmp/ext/notdlc.csv" --out "$tmp/bad.csv"
expect_exit2 "existing output without --force" "exists" \
  "$SKJUMP" import-landmarks --dlc "$tmp/ext/dlc.csv" --map RHip=hip --out "$tmp/dlc_imported.csv"
echo "import-landmarks test passed"
