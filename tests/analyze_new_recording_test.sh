#!/usr/bin/env bash
# skjump analyze's new-recording form only (--video, --calib-image, --athlete, ... and no
# trial.json), as a user with their own files types it, on fresh synthetic trials:
#  1. joint markers (the default trial): seeds found automatically (no seeds file given);
#  2. no joint markers (synth --markers off): --seeds FILE;
#  3. a DeepLabCut CSV (tests/data/analysis/make_dlc_csv.py, from truth) with --landmarks and
#     --landmark-names;
#  4. lens distortion k1 = -0.08 (synth --k1 -0.08) with the default --distortion auto (with
#     --distortion k1 while calibrate does not know "auto").
# Each: the take-off posture within 1.0 deg (epsilon, theta, tau, kappa, gamma), 1.5 deg (alpha,
# knee, hip), 0.05 m/s (Vx, Vy) of truth/takeoff.json, the force metrics and sync
# (check_results.py, reading the trial.json analyze wrote), and that trial.json names what was
# used (absolute paths, the seeds and how they were found).
# Errors: missing --athlete, a missing --seeds file, no seeds with --markers off (and no markers
# found), an origin outside the image, a calibration image of another size, force-file options
# that do not fit the file: exit 2, the option named, nothing written (the results folder absent).
set -euo pipefail
skjump="$1"
src="${SKJUMP_SOURCE_DIR:-$(cd "$(dirname "$0")/.." && pwd)}"
py=/usr/bin/python3
checks="$src/tests/data/analysis"
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
fail() { echo "FAIL: $*"; exit 1; }
cd "$work"

"$skjump" synth --out markers >/dev/null 2>&1 || fail "synth"
"$skjump" synth --out limbs --markers off >/dev/null 2>&1 || fail "synth --markers off"
"$skjump" synth --out lens --k1 -0.08 >/dev/null 2>&1 || fail "synth --k1 -0.08"
# What a user has: the athlete's file, the origin they read off the calibration image.
for t in markers limbs lens; do
  $py - "$t" <<'PY'
import json, sys
t = sys.argv[1]
trial = json.load(open(f"{t}/trial.json"))
json.dump(trial["athlete"], open(f"{t}/athlete.json", "w"), indent=1)
u, v = trial["calibration"]["origin_px"]
open(f"{t}/origin.txt", "w").write(f"{u},{v}")
PY
done
$py "$checks/make_dlc_csv.py" markers/truth/frames.csv markers/dlc.csv --noise 0.1 --seed 7 --size "$(jq -r '.image_size | join("x")' markers/truth/camera.json)"

files() {  # TRIAL: the new-recording options of that synthetic trial
  echo --video "$1/video.mp4" --calib-image "$1/calib.png" --athlete "$1/athlete.json" --force-csv "$1/force.csv" \
    --origin "$(cat "$1/origin.txt")"
}
run() {  # NAME TRIAL [options]: analyze, timed; the results' own trial.json checked against truth
  local name=$1 trial=$2 status=0
  shift 2
  local start=$SECONDS
  # shellcheck disable=SC2046
  "$skjump" analyze $(files "$trial") "$@" --out "$name" --no-overlay --no-report > "$name.txt" 2> "$name.err" || status=$?
  [ "$status" = 0 ] || { cat "$name.err"; fail "$name: exit $status"; }
  echo "== $name: $((SECONDS - start)) s"
  grep "analyze: seeds" "$name.err" || true
  $py "$checks/check_results.py" "$name" "$name/trial.json" "$trial/truth" || fail "$name: results"
}

run r_auto markers --trigger pc12 --sample-rate 2000
run r_seeds limbs --seeds limbs/seeds.csv --markers off --label "round 1, limbs"
run r_dlc markers --landmarks markers/dlc.csv \
  --landmark-names r_shoulder=shoulder,r_hip=hip,r_knee=knee,r_ankle=ankle,r_toe=toe --landmark-names r_ski_tip=ski_tip,r_ski_tail=ski_tail
# The default distortion setting, auto: the model chosen from the frame's corners (k1 here).
run r_lens lens --hill hakuba_k90_takeoff
# The origin placed by the frame's position relative to the edge instead of a pixel: tag 2's
# centre where the synthetic truth has it.
frame_position=$($py -c "import json, sys; print('%.6f,%.6f' % tuple(json.load(open(sys.argv[1]))['truth']['frame_tag_centres_m'][2]))" markers/trial.json)
# shellcheck disable=SC2046
"$skjump" analyze $(files markers | sed 's/--origin [^ ]*//') --frame-position "$frame_position" --frame-position-tag 2 \
  --out r_frame_position --no-overlay --no-report >r_frame_position.txt 2>r_frame_position.err \
  || { cat r_frame_position.err; fail "r_frame_position: exit"; }
$py "$checks/check_results.py" r_frame_position r_frame_position/trial.json markers/truth || fail "r_frame_position: results"
# The remaining calibration and force options at once: control points across the field (posts
# and the edge, truth pixels), the truth intrinsics with the athlete's plane on the frame's, the
# frame's geometry stated, a force file in volts with its factor (N per V), both protocols.
calib_check="$src/tests/data/calib/check_synth.py"
posts="-5.8995,1.0934;-5.8995,2.5934;-2.9498,0.5467;-2.9498,2.0467;0,0;4,-1.5"
{
  echo "u,v,x,y"
  paste -d' ' <($py "$calib_check" pixels markers/truth/camera.json "$posts") <(echo "$posts" | tr ';' '\n') \
    | awk '{split($3, w, ","); print $1 "," $2 "," w[1] "," w[2]}'
} > posts.csv
$py "$calib_check" intrinsics markers/truth/camera.json K.yml
$py - <<'PY'
import csv
rows = list(csv.reader(open("markers/force.csv")))
fa = rows[0].index("Fa")
with open("force_volts.csv", "w", newline="") as out:
    w = csv.writer(out)
    w.writerow(rows[0])
    for r in rows[1:]:
        r[fa] = repr(float(r[fa]) / 250.0)
        w.writerow(r)
PY
# shellcheck disable=SC2046
"$skjump" analyze $(files markers | sed 's/--force-csv [^ ]*//') --force-csv force_volts.csv --unit Fa=V --factor Fa=250 \
  --protocol both --points posts.csv --intrinsics K.yml --plane-offset 0 --rotation 0 --tag-size 0.5 --frame-size 2.0 \
  --fps 240 --latency 0 --out r_options --no-overlay --no-report >r_options.txt 2>r_options.err \
  || { cat r_options.err; fail "r_options: exit"; }
$py "$checks/check_results.py" r_options r_options/trial.json markers/truth || fail "r_options: results"
$py - <<'PY' || fail "r_options: trial.json"
import json, os
t = json.load(open("r_options/trial.json"))
c, f = t["calibration"], t["force"]
assert os.path.isabs(c["points"]) and os.path.isabs(c["intrinsics"]), c
assert (c["plane_offset"], c["rotation_deg"], c["tag_size"], c["frame_size"]) == (0, 0, 0.5, 2.0), c
assert f["units"] == {"Fa": "V"} and f["factors"] == {"Fa": 250} and f["protocol"] == "both", f
r = json.load(open("r_options/results.json"))
assert r["calibration"]["points"] > 16, r["calibration"]["points"]  # tags and the posts
print(f"options: {r['calibration']['points']} control points, force in V x 250 N/V, protocol both")
PY

$py - "$work" auto <<'PY' || fail "the results' trial.json"
import csv, json, os, sys
w = sys.argv[1]
def trial(name):
    return json.load(open(f"{w}/{name}/trial.json"))
for name in ["r_auto", "r_seeds", "r_dlc", "r_lens"]:
    t = trial(name)
    for path in [t["video"], t["calibration"]["image"], t["athlete"], t["force"]["file"]]:
        assert os.path.isabs(path) and os.path.isfile(path), (name, path)
    r = json.load(open(f"{w}/{name}/results.json"))
    assert r["trial"]["file"] == f"{w}/{name}/trial.json", r["trial"]["file"]
    assert r["inputs"]["trial"]["path"] == f"{w}/{name}/trial.json", r["inputs"]["trial"]
# 1: seeds found on the markers, written beside trial.json, the frame stated.
t = trial("r_auto")
source = t["seeds_source"]
assert t["seeds"] == "seeds.csv" and source["method"] == "auto" and t["markers"] == "auto", t
seeds = list(csv.DictReader(open(f"{w}/r_auto/seeds.csv")))
assert len(seeds) == 1 and int(seeds[0]["frame"]) == source["frame"], (seeds, source)
truth = {int(r["frame"]): r for r in csv.DictReader(open(f"{w}/markers/truth/frames.csv"))}[source["frame"]]
worst = max(abs(float(seeds[0][f"{n}_{c}"]) - float(truth[f"{n}_{c}"]))
            for n in ["shoulder", "hip", "knee", "ankle", "toe", "ski_tip", "ski_tail"] for c in "uv")
assert worst < 0.5, worst
r = json.load(open(f"{w}/r_auto/results.json"))
assert r["inputs"]["landmarks"]["path"] == f"{w}/r_auto/seeds.csv", r["inputs"]["landmarks"]
print(f"auto seeds: {source['detail']}; worst seed {worst:.3f} px from truth")
assert t["force"]["trigger_photocell"] == 12 and t["force"]["sample_rate"] == 2000, t["force"]
# 2: the seeds file named, absolute; the label is the trial's id.
t = trial("r_seeds")
assert t["id"] == "round 1, limbs", t["id"]
assert json.load(open(f"{w}/r_seeds/results.json"))["trial"]["id"] == "round 1, limbs"
assert t["seeds"] == f"{w}/limbs/seeds.csv" and t["seeds_source"]["method"] == "file" and t["markers"] == "off", t
# 3: the landmark file and its names, no seeds.
t = trial("r_dlc")
assert t["landmarks"] == f"{w}/markers/dlc.csv" and "seeds" not in t and t["landmark_names"]["r_ski_tail"] == "ski_tail", t
# 4: the distortion model asked for (the default "auto" passed on once calibrate knows it).
assert trial("r_lens")["calibration"]["distortion"] in (sys.argv[2],), trial("r_lens")["calibration"]
assert trial("r_lens")["hill"] == "hakuba_k90_takeoff"
chosen = json.load(open(f"{w}/r_lens/results.json"))["calibration"]["report"]["distortion"]
assert chosen["requested"] == "auto" and chosen["model"] == "k1", chosen
c = trial("r_frame_position")["calibration"]
assert "origin_px" not in c and c["frame_position_tag"] == 2 and len(c["frame_position"]) == 2, c
print("trial.json of each: absolute paths, seeds and their source, landmarks, distortion")
PY

refused() {  # NAME PATTERN [analyze options]: exit 2, the message matches, nothing written
  local name=$1 pattern=$2
  shift 2
  local status=0
  "$skjump" analyze "$@" --out "err_$name" --no-overlay --no-report > "err_$name.txt" 2>&1 || status=$?
  [ "$status" = 2 ] || { cat "err_$name.txt"; fail "$name: exit $status, not 2"; }
  grep -Eq -- "$pattern" "err_$name.txt" || { cat "err_$name.txt"; fail "$name: the message does not match '$pattern'"; }
  [ ! -e "err_$name" ] || fail "$name: err_$name written"
  ls | grep -q "^err_$name\.tmp" && fail "$name: a staging folder left"
  echo "refused ($name): $(grep -m1 error "err_$name.txt")"
}
origin=$(cat markers/origin.txt)
refused no_athlete "needs --athlete" --video markers/video.mp4 --calib-image markers/calib.png
refused missing_seeds "--seeds no_such_seeds.csv: no such file" $(files limbs) --seeds no_such_seeds.csv
refused markers_off "--seeds FILE.*joint markers.*--digitize" $(files limbs) --markers off
refused no_markers_found "none of the .* frames.*--seeds FILE.*joint markers.*--digitize" $(files limbs)
size=$(jq -r '.image_size | join("x")' markers/truth/camera.json)
refused origin_outside "--origin 5000,300 is outside the $size" --video markers/video.mp4 --calib-image markers/calib.png \
  --athlete markers/athlete.json --origin 5000,300
$py -c "import cv2; cv2.imwrite('small_calib.png', cv2.resize(cv2.imread('markers/calib.png'), (320, 240)))"
refused calib_size "--calib-image small_calib.png is 320x240 pixels but --video is $size" --video markers/video.mp4 \
  --calib-image small_calib.png --athlete markers/athlete.json --origin "$origin"
refused bad_column "--column expects NAME=VALUE" $(files markers) --column Fa
# Errors found reading the force file with the options' dialect name the option, not trial.json.
refused unknown_column "error: --column: names column 'Fz_sum', which .* does not have" $(files markers) --column Fa=Fz_sum
refused unknown_unit "error: --unit: unknown force unit 'lbf'" $(files markers) --unit Fa=lbf
refused wrong_rate "error: --sample-rate: says 1000 Hz" $(files markers) --sample-rate 1000
refused origin_and_frame "give one of --origin U,V, --pick-origin and --frame-position" $(files markers) --frame-position -3,1.2
refused frame_position_nan "--frame-position must be X,Y in metres" $(files markers | sed 's/--origin [^ ]*//') --frame-position nan,1
refused frame_tag_alone "--frame-position-tag needs --frame-position" $(files markers) --frame-position-tag 1
refused digitize_and_seeds "--digitize clicks the seed points: give it without --seeds" $(files limbs) --seeds limbs/seeds.csv --digitize
DISPLAY= WAYLAND_DISPLAY= refused digitize_no_display "no display: --digitize needs a window" $(files limbs) --digitize
for name in unknown_column unknown_unit wrong_rate; do
  if grep -q "trial.json" "err_$name.txt"; then fail "$name: the message names trial.json"; fi
done
echo "analyze new recording: all checks passed"
