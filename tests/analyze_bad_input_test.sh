#!/usr/bin/env bash
# skjump analyze on bad input: a trial naming a missing file (video, calibration image, force
# file, landmark file), a landmark file for another video (frames beyond this video's; pixels of
# a larger image), a calibration for another image size (calib.png resized; a calib.json for
# 1920x1080). Each: exit 2, the message names the offending file, the results folder is not
# created, and an existing results folder given with --force is left exactly as it was.
set -euo pipefail
skjump="$1"
py=/usr/bin/python3
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
fail() { echo "FAIL: $*"; exit 1; }
T="$work/trial"

"$skjump" synth --out "$T" --seed 3 --barrier off >/dev/null 2>&1 || fail "synth"
$py - "$T" <<'PY'
import csv, json, sys
import cv2
T = sys.argv[1]
trial = json.load(open(f"{T}/trial.json"))
def variant(name, change):
    t = json.loads(json.dumps(trial)); change(t)
    json.dump(t, open(f"{T}/{name}.json", "w"), indent=1)
variant("missing_video", lambda t: t.__setitem__("video", "missing_video.mp4"))
variant("missing_calib", lambda t: t["calibration"].__setitem__("image", "missing_calib.png"))
variant("missing_force", lambda t: t["force"].__setitem__("file", "missing_force.csv"))
variant("missing_landmarks", lambda t: (t.pop("seeds"), t.__setitem__("landmarks", "missing_landmarks.csv")))
names = ["shoulder", "hip", "knee", "ankle", "toe", "ski_tip", "ski_tail"]
rows = list(csv.DictReader(open(f"{T}/truth/frames.csv")))
def landmark_file(path, frame_shift, scale):
    with open(path, "w", newline="") as out:
        w = csv.writer(out)
        w.writerow(["frame"] + [f"{n}_{c}" for n in names for c in "uvq"])
        for row in rows:
            cells = [int(row["frame"]) + frame_shift]
            for n in names:
                u, v = float(row[f"{n}_u"]), float(row[f"{n}_v"])
                inside = 0 <= u <= 1279 and 0 <= v <= 719  # of this 1280x720 video: not yet in the picture otherwise
                cells += [u * scale, v * scale, 1] if inside else ["", "", ""]
            w.writerow(cells)
landmark_file(f"{T}/this_video.csv", 0, 1.0)                    # the control: accepted
landmark_file(f"{T}/other_video_frames.csv", len(rows), 1.0)   # the frames of a longer clip
landmark_file(f"{T}/other_video_size.csv", 0, 2.0)              # pixels of a 2560x1440 video
variant("this_video", lambda t: (t.pop("seeds"), t.__setitem__("landmarks", "this_video.csv")))
variant("other_video_frames", lambda t: (t.pop("seeds"), t.__setitem__("landmarks", "other_video_frames.csv")))
variant("other_video_size", lambda t: (t.pop("seeds"), t.__setitem__("landmarks", "other_video_size.csv")))
image = cv2.imread(f"{T}/calib.png")
cv2.imwrite(f"{T}/calib_800x600.png", cv2.resize(image, (800, 600)))
variant("calib_image_size", lambda t: t["calibration"].__setitem__("image", "calib_800x600.png"))
PY

# The control: this trial's own landmark file is accepted (so the refusals below are about the
# mismatch), and its calib.json is the one made for another image size below.
"$skjump" analyze "$T/this_video.json" --out "$work/control" --quiet --no-overlay --no-report > /dev/null 2> "$work/err_control.txt" \
  || fail "control: this video's own landmark file refused: $(cat "$work/err_control.txt")"
$py - "$T" "$work/control/calib.json" <<'PY'
import json, sys
T, calib = sys.argv[1:3]
trial = json.load(open(f"{T}/trial.json"))
c = json.load(open(calib))
if "width" in c:
    c["width"], c["height"] = 1920, 1080
elif "image_size" in c:
    c["image_size"] = [1920, 1080]
else:
    sys.exit(f"calib.json has no image size field: {sorted(c)}")
json.dump(c, open(f"{T}/calib_1920x1080.json", "w"), indent=1)
trial["calibration"]["file"] = "calib_1920x1080.json"
json.dump(trial, open(f"{T}/calib_file_size.json", "w"), indent=1)
PY

# A results folder from an earlier run, to be left as it was.
existing="$work/existing"
mkdir -p "$existing/sub"
echo "earlier results" > "$existing/results.json"
echo "keep" > "$existing/sub/note.txt"
fingerprint() { (cd "$1" && find . -type f -exec sha256sum {} + | sort; find . | sort) | sha256sum; }
before=$(fingerprint "$existing")

cases=0
bad() {  # TRIAL_NAME FILE_NAMED: exit 2, message names the file, nothing created or changed
  local trial="$T/$1.json" named="$2" code
  set +e
  "$skjump" analyze "$trial" --out "$work/out_$1" --quiet > /dev/null 2> "$work/err_$1.txt"
  code=$?
  "$skjump" analyze "$trial" --out "$existing" --force --quiet > /dev/null 2> "$work/err2_$1.txt"
  code2=$?
  set -e
  echo "$1: exit $code / $code2: $(head -c 300 "$work/err_$1.txt" | tr '\n' ' ')"
  [ "$code" = 2 ] || fail "$1: exit $code, expected 2"
  [ "$code2" = 2 ] || fail "$1 (existing folder, --force): exit $code2, expected 2"
  grep -q "$named" "$work/err_$1.txt" || fail "$1: the message does not name $named"
  grep -q "$named" "$work/err2_$1.txt" || fail "$1 (existing folder): the message does not name $named"
  [ ! -e "$work/out_$1" ] || fail "$1: results folder created on error"
  [ "$(fingerprint "$existing")" = "$before" ] || fail "$1: the existing results folder was changed"
  [ -z "$(find "$work" -maxdepth 1 -name '*.staging*' -o -maxdepth 1 -name '.*out_*' -o -maxdepth 1 -name '.existing*')" ] \
    || fail "$1: a staging folder was left behind: $(ls -a "$work")"
  cases=$((cases + 1))
}
bad missing_video missing_video.mp4
bad missing_calib missing_calib.png
bad missing_force missing_force.csv
bad missing_landmarks missing_landmarks.csv
bad other_video_frames other_video_frames.csv
bad other_video_size other_video_size.csv
bad calib_image_size calib_800x600.png
bad calib_file_size calib_1920x1080.json
echo "analyze bad input: $cases cases refused with exit 2, nothing created or changed"
