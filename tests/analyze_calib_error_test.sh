#!/usr/bin/env bash
# analyze's calibration error: calib_error.png in the results folder and in report.html, and the
# quality section's calibration_error_field item (the predicted 1-sigma error at the tracked hip
# at X = -5, 0, +5 m), with the trial's single calibration image and with its calibration clip
# (calibration.image = calib_clip.mp4: the joint field fit). Landmarks from the truth (no tracking).
set -u
SKJUMP="$1"
PY=/usr/bin/python3
TMP=$(mktemp -d)
trap 'rm -rf "$TMP"' EXIT
fail() { echo "FAIL: $*"; exit 1; }

T="$TMP/t"
"$SKJUMP" synth --out "$T" --width 640 --height 480 --k1 -0.05 --calib-clip on > /dev/null 2>&1 || fail "synth"
$PY - "$T" <<'PY'
import csv, json, sys
T = sys.argv[1]
trial = json.load(open(f"{T}/trial.json"))
trial.pop("seeds")
trial["landmarks"] = "truth_landmarks.csv"
json.dump(trial, open(f"{T}/image.json", "w"), indent=1)
trial["calibration"]["image"] = "calib_clip.mp4"
json.dump(trial, open(f"{T}/clip.json", "w"), indent=1)
names = ["shoulder", "hip", "knee", "ankle", "toe", "ski_tip", "ski_tail"]
with open(f"{T}/truth/frames.csv") as f, open(f"{T}/truth_landmarks.csv", "w", newline="") as out:
    w = csv.writer(out)
    w.writerow(["frame"] + [f"{n}_{c}" for n in names for c in "uv"])
    for row in csv.DictReader(f):
        cells = [int(row["frame"])]
        for n in names:
            ok = row[f"{n}_visible"] == "1" and 0 <= float(row[f"{n}_u"]) <= 639 and 0 <= float(row[f"{n}_v"]) <= 479
            cells += [row[f"{n}_u"], row[f"{n}_v"]] if ok else ["", ""]
        w.writerow(cells)
PY
for kind in image clip; do
  "$SKJUMP" analyze "$T/$kind.json" --out "$TMP/r_$kind" --no-overlay > "$TMP/$kind.txt" 2>&1 || fail "analyze $kind: $(tail -20 "$TMP/$kind.txt")"
  [ -s "$TMP/r_$kind/calib_error.png" ] || fail "$kind: no calib_error.png"
  grep -q 'id="calibration-error"' "$TMP/r_$kind/report.html" || fail "$kind: report.html has no calibration error figure"
  line=$(grep "predicted 1-sigma position error at the athlete" "$TMP/$kind.txt" | head -1)
  [ -n "$line" ] || fail "$kind: the console summary lacks the error at the athlete: $(tail -20 "$TMP/$kind.txt")"
  $PY -c "
import json, sys
q = [i for i in json.load(open('$TMP/r_$kind/results.json'))['quality'] if i['code'] == 'calibration_error_field']
assert len(q) == 1, q
print(q[0]['severity'] + ': ' + q[0]['message'])" > "$TMP/q.txt" || fail "$kind: results.json quality has no single calibration_error_field"
  echo "$kind: $(cat "$TMP/q.txt")"
done
grep -q "joint field fit" "$TMP/r_clip/calib.json" || fail "clip: calib.json is not the joint field fit"
echo "analyze_calib_error_test: all passed"
