#!/usr/bin/env bash
# The quality section (analysis/quality.h) and `skjump overlay --results DIR`, end to end, on one
# synthetic trial with lens distortion (synth --k1 -0.08):
#  a. analysed with the calibration's distortion forced off (trial.json "calibration":
#     {"distortion": "none"}): the lens-distortion warning is in the summary's quality section,
#     in results.json's "quality" (code lens_distortion) and in the report's quality box;
#  b. landmarks from a file made of the truth's pixels with every point cut where it leaves the
#     picture of a narrower set-up (X -7 .. +5 m, the 12 m view; ski tip and shoulder in the early
#     flight) or is hidden: the missing frames per landmark and the
#     by-distance rows without values are listed with the landmark's name;
#  a'. the same calibration made beforehand (skjump calibrate) and named by calibration.file: its
#     report's warnings still reach the quality section;
#  c. the report in headless Chromium: the quality box is at the top, holds every item of
#     results.json in order and is visible in a screenshot;
#  d. tracked from the seeds (the same trial): the tracker's losses per landmark are listed;
#  e. overlay --results DIR: the video of the folder's landmarks (a copy whose hip is moved 6 px
#     is drawn with the moved hip, found by decoding the take-off frame: the landmarks were read,
#     not tracked again), as many frames as the input; the trial found from the folder; a
#     missing folder, a folder without landmarks.csv or one calibrated for another image size
#     exits 2 naming it; `overlay TRIAL.json` still works.
set -euo pipefail
skjump="$1"
src="${SKJUMP_SOURCE_DIR:-$(cd "$(dirname "$0")/.." && pwd)}"
py=/usr/bin/python3
checks="$src/tests/data/analysis"
schema="$src/data/schema/results.schema.json"
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
artifacts="${SKJUMP_ARTIFACTS:-$(pwd)/artifacts}"
mkdir -p "$artifacts"
fail() { echo "FAIL: $*"; exit 1; }
T="$work/trial"

"$skjump" synth --out "$T" --k1 -0.08 >/dev/null 2>&1 || fail "synth --k1 -0.08"
$py - "$T" <<'PY'
import csv, json, sys
T = sys.argv[1]
trial = json.load(open(f"{T}/trial.json"))
trial["calibration"]["distortion"] = "none"
json.dump(trial, open(f"{T}/tracked.json", "w"), indent=1)
cut = json.loads(json.dumps(trial)); cut.pop("seeds")
cut["landmarks"] = "cut.csv"
json.dump(cut, open(f"{T}/cut.json", "w"), indent=1)
names = ["shoulder", "hip", "knee", "ankle", "toe", "ski_tip", "ski_tail"]
with open(f"{T}/truth/frames.csv") as f, open(f"{T}/cut.csv", "w", newline="") as out:
    w = csv.writer(out)
    w.writerow(["frame"] + [f"{n}_{c}" for n in names for c in "uvq"])
    for row in csv.DictReader(f):
        cells = [int(row["frame"])]
        for n in names:
            u, v = float(row[f"{n}_u"]), float(row[f"{n}_v"])
            x = float(row[f"{n}_x"])  # the 12 m picture of a narrower set-up: X -7 .. +5 m
            cells += [u, v, 1] if -7 <= x <= 5 and row[f"{n}_visible"] == "1" else ["", "", ""]
        w.writerow(cells)
PY

echo "== a, b: distortion not fitted, landmarks cut at the picture's border"
"$skjump" analyze "$T/cut.json" --out "$work/cut" --quiet --no-overlay > "$work/cut.txt" || fail "analyze cut.json: exit $?"
cat "$work/cut.txt"
sed -n '/^Quality: /,$p' "$work/cut.txt" > "$work/cut_quality.txt"
[ -s "$work/cut_quality.txt" ] || fail "no quality section in the summary"
tail -n +2 "$work/cut_quality.txt" | grep -qv "^  \(warning\|note\) " && fail "the quality section is not the summary's end"
grep -Eq "^  warning lens_distortion +the control points show lens distortion" "$work/cut_quality.txt" \
  || fail "summary: no lens-distortion warning"
grep -Eq "^  warning landmark_missing +ski_tip missing in [0-9]+ of" "$work/cut_quality.txt" || fail "summary: ski_tip losses not listed"
grep -Eq "^  warning landmark_missing +shoulder missing in [0-9]+ of" "$work/cut_quality.txt" || fail "summary: shoulder losses not listed"
grep -Eq "^  warning by_distance_missing +no values at [45] m: the " "$work/cut_quality.txt" \
  || fail "summary: the by-distance rows without values are not listed with their reason"
$py "$checks/validate_results.py" "$schema" "$work/cut/results.json" --mutations || fail "results.json against the schema"
$py - "$work/cut/results.json" "$work/cut_quality.txt" "$T/cut.csv" <<'PY' || fail "results.json's quality section"
import json, sys
r = json.load(open(sys.argv[1]))
q = r["quality"]
codes = [i["code"] for i in q]
print("quality codes:", codes)
def one(code, **match):
    found = [i for i in q if i["code"] == code and all(i.get(k) == v for k, v in match.items())]
    if not found:
        sys.exit(f"no {code} item with {match}")
    return found[0]
d = one("lens_distortion", stage="calibration", severity="warning")
assert d["message"] in r["calibration"]["report"]["warnings"], "the item is not the calibration's own warning"
# Every frame the file lacks a landmark is counted: the truth's frames outside the picture.
frames = {n: 0 for n in ["ski_tip", "shoulder"]}
import csv
for row in csv.DictReader(open(sys.argv[3])):
    for n in frames:
        frames[n] += row[f"{n}_u"] == ""
for n, count in frames.items():
    assert count > 0, f"{n} never leaves the picture: the check would see nothing"
    item = one("landmark_missing", landmark=n, stage="landmarks")
    assert item["frames"] == count, f"{n}: {item['frames']} frames listed, the file lacks {count}"
rows = {row["distance"] for row in r["by_distance"]}
missing = [i for i in q if i["code"] == "by_distance_missing"]
assert missing, "no by-distance row listed as missing"
for d in [4, 5]:
    if d not in rows:
        item = [i for i in missing if i["message"].startswith(f"no values at {d} m")]
        assert item and item[0]["landmark"] in ("shoulder", "ski_tip", "ankle"), f"{d} m row: {item}"
assert len(missing) == 6 - len(rows), f"{len(missing)} missing rows listed, results hold {len(rows)} of 6"
# The summary lists every item, in the same order.
lines = open(sys.argv[2]).read().splitlines()
assert len(lines) == len(q) + 1, f"summary lists {len(lines) - 1} items, results.json {len(q)}"
for line, item in zip(lines[1:], q):
    assert line.split(None, 2) == [item["severity"], item["code"], item["message"]], f"{line!r} != {item}"
print(f"quality: {len(q)} items, lens distortion, landmark losses {frames}, {len(missing)} by-distance rows without values")
PY

echo "== a': the same calibration made beforehand (skjump calibrate), named by calibration.file"
"$skjump" calibrate --trial "$T/cut.json" --distortion none --out "$T/calib_none.json" >/dev/null 2>&1 || fail "calibrate"
$py - "$T" <<'PY'
import json, sys
T = sys.argv[1]
trial = json.load(open(f"{T}/cut.json"))
trial["calibration"] = {"file": "calib_none.json"}
json.dump(trial, open(f"{T}/calib_file.json", "w"), indent=1)
PY
"$skjump" analyze "$T/calib_file.json" --out "$work/calib_file" --quiet --no-overlay --no-report > "$work/calib_file.txt" \
  || fail "analyze calib_file.json: exit $?"
grep -Eq "^  warning lens_distortion +the control points show lens distortion" "$work/calib_file.txt" \
  || fail "calibration.file: the calibration's lens-distortion warning is not listed"
$py "$checks/validate_results.py" "$schema" "$work/calib_file/results.json" || fail "calibration.file: schema"

echo "== c: the quality box in the report, in headless Chromium"
$py "$src/tests/report_check.py" "$work/cut/report.html" --min-charts 6 --render --screenshot "$artifacts/quality_report.png" \
  --quality "$work/cut/results.json" || fail "the report's quality box"

echo "== d: tracked from the seeds"
start=$(date +%s.%N)
"$skjump" analyze "$T/tracked.json" --out "$work/tracked" --quiet --no-overlay --no-report > "$work/tracked.txt" \
  || fail "analyze tracked.json: exit $?"
analyze_s=$($py -c "import sys; print(f'{float(sys.argv[2]) - float(sys.argv[1]):.2f}')" "$start" "$(date +%s.%N)")
sed -n '/^Quality: /,$p' "$work/tracked.txt"
$py "$checks/validate_results.py" "$schema" "$work/tracked/results.json" || fail "tracked: schema"
$py - "$work/tracked/results.json" <<'PY' || fail "tracked: the tracker's losses are not listed"
import json, sys
r = json.load(open(sys.argv[1]))
lost = {i["landmark"]: i["frames"] for i in r["quality"] if i["code"] == "tracking_lost"}
points = {p["name"]: p["frames_lost"] for p in r["tracking"]["points"] if p["frames_lost"] > 0}
print("tracking_lost:", lost, "tracker:", points)
assert points, "the tracker lost nothing: the check would see nothing"
assert lost == points, "the quality section does not list the tracker's losses per landmark"
assert any(i["code"] == "lens_distortion" for i in r["quality"])
PY

echo "== e: overlay --results"
cp -r "$work/cut" "$work/moved"
$py - "$work/moved/landmarks.csv" <<'PY'
import csv, sys
rows = list(csv.DictReader(open(sys.argv[1])))
with open(sys.argv[1], "w", newline="") as f:
    w = csv.DictWriter(f, fieldnames=rows[0].keys())
    w.writeheader()
    for row in rows:
        if row["hip_u"] != "":
            row["hip_u"] = f"{float(row['hip_u']) + 6:.3f}"
        w.writerow(row)
PY
start=$(date +%s.%N)
"$skjump" overlay --results "$work/moved" --out "$work/moved/overlay.mp4" 2> "$work/overlay.err" || { cat "$work/overlay.err"; fail "overlay --results: exit"; }
overlay_s=$($py -c "import sys; print(f'{float(sys.argv[2]) - float(sys.argv[1]):.2f}')" "$start" "$(date +%s.%N)")
cat "$work/overlay.err"
grep -q "landmarks from $work/moved/landmarks.csv ([0-9]* frames, not tracked again)" "$work/overlay.err" \
  || fail "overlay --results does not say it read the folder's landmarks"
grep -q "overlay: track" "$work/overlay.err" && fail "overlay --results tracked again"
probe() { ffprobe -v error -select_streams v:0 -count_frames -show_entries stream=nb_read_frames -of csv=p=0 "$1"; }
in_frames=$(probe "$T/video.mp4")
out_frames=$(probe "$work/moved/overlay.mp4")
# Timing is no proof here (markers make tracking about as fast as decoding; the encoding
# dominates): the moved hip below is.
echo "overlay --results: $out_frames frames (input $in_frames) in $overlay_s s (encoding included); the tracked analysis took $analyze_s s"
[ "$in_frames" = "$out_frames" ] || fail "overlay --results has $out_frames frames, input $in_frames"
$py "$checks/check_hip_marker.py" "$work/moved" "$T/video.mp4" || fail "the hip is not drawn where the folder's landmarks.csv puts it"
# The same video against the unmoved landmarks: 6 px off, so the check can fail.
cp "$work/moved/overlay.mp4" "$work/cut/overlay.mp4"
$py "$checks/check_hip_marker.py" "$work/cut" "$T/video.mp4" >/dev/null && fail "the hip marker check passes 6 px off"

# The trial given explicitly; the documented form without --results.
"$skjump" overlay "$T/cut.json" --results "$work/cut" --out "$work/given.mp4" 2>/dev/null || fail "overlay TRIAL --results: exit"
"$skjump" overlay "$T/cut.json" --out "$work/plain.mp4" 2>/dev/null || fail "overlay TRIAL.json: exit"
for f in given plain; do
  n=$(probe "$work/$f.mp4")
  [ "$n" = "$in_frames" ] || fail "overlay ($f): $n frames, input $in_frames"
done

# Bad folders: exit 2 naming what is missing, nothing written.
set +e
"$skjump" overlay --results "$work/no_such_folder" --out "$work/bad1.mp4" 2> "$work/bad1.err"; code1=$?
mkdir "$work/partial" && cp "$work/cut/results.json" "$work/cut/calib.json" "$work/cut/kinematics.json" "$work/partial/"
"$skjump" overlay --results "$work/partial" --out "$work/bad2.mp4" 2> "$work/bad2.err"; code2=$?
"$skjump" overlay --out "$work/bad3.mp4" 2> "$work/bad3.err"; code3=$?
cp -r "$work/cut" "$work/other"  # as if of another camera setting
$py -c "import json, sys; c = json.load(open(sys.argv[1])); c['image_size'] = [320, 240]; json.dump(c, open(sys.argv[1], 'w'))" \
  "$work/other/calib.json"
"$skjump" overlay --results "$work/other" --out "$work/bad4.mp4" 2> "$work/bad4.err"; code4=$?
set -e
cat "$work/bad1.err" "$work/bad2.err" "$work/bad3.err" "$work/bad4.err"
[ "$code1" = 2 ] && grep -q "no_such_folder" "$work/bad1.err" || fail "missing folder: exit $code1"
[ "$code2" = 2 ] && grep -q "partial/landmarks.csv" "$work/bad2.err" || fail "folder without landmarks.csv: exit $code2"
[ "$code3" = 2 ] || fail "neither trial nor --results: exit $code3"
[ "$code4" = 2 ] && grep -q "other/calib.json: is for 320x240 pixel images" "$work/bad4.err" || fail "another camera's folder: exit $code4"
for f in bad1 bad2 bad3 bad4; do [ ! -e "$work/$f.mp4" ] || fail "$f.mp4 written"; done
echo "analyze quality and overlay --results: all checks passed"
