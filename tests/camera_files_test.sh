#!/usr/bin/env bash
# Camera files (docs/camera_files.md): one small synthetic trial (640x480, 300 fps, the camera
# triggered 6 frames before frame 0) written as an MJPEG MP4, Photron MRAW 12-bit, Phantom
# CINE 12-bit packed and a PNG sequence. Tracked from the same seeds, every camera file gives
# the MP4's landmarks within 0.05 px (worst point of every frame; the MP4 is lossy MJPEG, the
# camera files are lossless: the difference is the JPEG error, measured 0.046 px worst), and the
# lossless files agree with each other within 0.01 px (the 12-bit contrast window vs 8-bit). The
# MRAW trial's trial.json states neither fps nor trigger_latency: analyze takes 300 fps and the
# trigger frame 6 from video.cih (stated in the summary and results.json), its sync check passes,
# and its take-off posture angles are the MP4's within 0.1 deg. Truncated and mis-described files
# and a gap in a sequence exit 2 naming the file and the fix; --allow-gaps bridges the gap (track,
# analyze: reported in the quality section), and overlay --results with --contrast/--brightness
# shows the frames through that display window. The calibration clip (synth --calib-clip on)
# written as a 12-bit MRAW gives `calibrate CLIP` the MP4 clip's still poses and calibration
# (reprojection RMS within 0.01 px, the mapping at 63 pixels over the picture within 5 mm; measured
# 0.001 px and 1.9 mm worst: the MJPEG error), so does a folder of the MP4 clip's frames as PNG
# (identical), analyze takes the same from a trial whose calibration.image is the .cih, and a
# truncated clip exits 2 naming it.
set -euo pipefail
SKJUMP=${1:?usage: camera_files_test.sh path/to/skjump}
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
fail() { echo "FAIL: $*"; exit 1; }
cd "$tmp"

for f in mp4 mraw12 cine png; do
  clip=off; case $f in mp4 | mraw12) clip=on ;; esac
  "$SKJUMP" synth --out "$f" --format "$f" --width 640 --height 480 --fps 300 --trigger-latency -0.02 --calib-clip $clip \
    >/dev/null 2>"synth_$f.log" ||
    { cat "synth_$f.log"; fail "synth --format $f"; }
done
[ -f mraw12/video.mraw ] && [ -f mraw12/video.cih ] && [ -f cine/video.cine ] && [ -f png/video/img_00000.png ] || fail "camera files not written"
grep -q '"fps"' mraw12/trial.json && fail "trial.json of the MRAW trial states fps (it is the header's)"
grep -q "Start Frame : -6" mraw12/video.cih || fail "video.cih has no Start Frame -6"

# Landmarks: each file tracked from the trial's seeds; the header's fps used (no --fps for MRAW/CINE).
track() { "$SKJUMP" track "$1" --seeds "$2" --out "$3" --json "${@:4}" >"$3.json" 2>"$3.log" || { cat "$3.log"; fail "track $1"; }; }
track mp4/video.mp4 mp4/seeds.csv mp4.csv
track mraw12/video.mraw mraw12/seeds.csv mraw12.csv
track cine/video.cine cine/seeds.csv cine.csv
track "png/video/img_%05d.png" png/seeds.csv png.csv --fps 300
/usr/bin/python3 - <<'PY'
import csv, json, math, sys
def load(p):
    return {int(r["frame"]): r for r in csv.DictReader(open(p))}
def diff(a, b):
    a, b = load(a), load(b)
    d = []
    for f in a:
        for n in ["shoulder", "hip", "knee", "ankle", "toe", "ski_tip", "ski_tail"]:
            try:
                d.append(math.hypot(float(a[f][n + "_u"]) - float(b[f][n + "_u"]), float(a[f][n + "_v"]) - float(b[f][n + "_v"])))
            except (KeyError, ValueError):
                pass
    d.sort()
    return d
bad = False
for name, ref, bound in [("mraw12", "mp4", 0.05), ("cine", "mp4", 0.05), ("png", "mp4", 0.05), ("mraw12", "png", 0.01), ("cine", "png", 0.01)]:
    d = diff(name + ".csv", ref + ".csv")
    if len(d) < 500:
        print(f"FAIL: {name} vs {ref}: only {len(d)} points"); sys.exit(1)
    print(f"{name} vs {ref}: {len(d)} points, median {d[len(d)//2]:.4f} px, 95th {d[int(0.95*len(d))]:.4f} px, worst {d[-1]:.4f} px (bound {bound})")
    bad |= d[-1] > bound
for name in ["mraw12", "cine"]:
    v = json.load(open(name + ".csv.json"))["video"]
    if v["fps"] != 300 or v["trigger_frame"] != 6 or v["bit_depth"] != 12 or "fps" not in v["from_header"]:
        print(f"FAIL: {name}: header not read: {v}"); sys.exit(1)
sys.exit(1 if bad else 0)
PY

# Posture and the header's timing through analyze.
for f in mp4 mraw12; do
  "$SKJUMP" analyze "$f/trial.json" --out "res_$f" --no-overlay --no-report --quiet >"sum_$f.txt" 2>"an_$f.log" || { cat "an_$f.log"; fail "analyze $f"; }
done
grep -q "video header video.cih (mraw): 12-bit, 300 fps (used), trigger at frame 6 (used as the trigger latency)" sum_mraw12.txt ||
  { cat sum_mraw12.txt; fail "summary does not state what came from the header"; }
/usr/bin/python3 - <<'PY'
import json, sys
a, b = json.load(open("res_mp4/results.json")), json.load(open("res_mraw12/results.json"))
h = b["video_header"]
assert h["fps"] == 300 and h["trigger_frame"] == 6 and set(h["taken_from_header"]) == {"fps", "trigger_latency"}, h
assert b["fps"] == 300 and abs(b["sync"]["latency"] + 0.02) < 1e-9 and not b["sync"]["flagged"], b["sync"]
assert a["video_header"] is None
angles = ["alpha", "beta", "gamma", "epsilon", "sigma", "tau", "theta", "kappa", "hip", "knee", "foot", "shank", "thigh"]
worst = max(abs(a["takeoff_posture"][k] - b["takeoff_posture"][k]) for k in angles)
print(f"take-off posture, MRAW vs MP4: worst angle difference {worst:.4f} deg (bound 0.1)")
sys.exit(0 if worst <= 0.1 else 1)
PY

# A new recording without a trial.json (analyze --video V.cih ...): without --fps/--latency the
# header's 300 fps and trigger frame are used, not the 240 fps default of other videos.
origin=$(/usr/bin/python3 -c 'import json; o=json.load(open("mraw12/trial.json"))["calibration"]["origin_px"]; print(f"{o[0]},{o[1]}")')
"$SKJUMP" athlete init athlete.json --name A --height 1.75 --body-mass 61.6 >/dev/null || fail "athlete init"
"$SKJUMP" analyze --video mraw12/video.cih --calib-image mraw12/calib.png --athlete athlete.json --origin "$origin" \
  --seeds mraw12/seeds.csv --out res_new --no-overlay --no-report --quiet >sum_new.txt 2>an_new.log ||
  { cat an_new.log; fail "analyze --video video.cih (a new recording)"; }
/usr/bin/python3 - <<'PY' || fail "a new recording from an MRAW did not take the header's rate and trigger"
import json
r = json.load(open("res_new/results.json"))
assert r["fps"] == 300 and set(r["video_header"]["taken_from_header"]) == {"fps", "trigger_latency"}, (r["fps"], r["video_header"])
print("new recording from video.cih: 300 fps and the trigger frame from the header")
PY

# The calibration clip as a camera file: calibrate CLIP (MRAW, a PNG folder), --lines auto, analyze.
[ -f mraw12/calib_clip.mraw ] && grep -q "Record Rate(fps) : 30" mraw12/calib_clip.cih || fail "calib_clip.mraw/.cih not written"
origin=$(/usr/bin/python3 -c "import json; print('%.3f,%.3f' % tuple(json.load(open('mp4/trial.json'))['calibration']['origin_px']))")
mkdir clipseq
/usr/bin/python3 -c "
import cv2
video, n = cv2.VideoCapture('mp4/calib_clip.mp4'), 0
while True:
    ok, frame = video.read()
    if not ok: break
    cv2.imwrite('clipseq/frame_%03d.png' % n, cv2.cvtColor(frame, cv2.COLOR_BGR2GRAY)); n += 1
"
for c in mp4/calib_clip.mp4 mraw12/calib_clip.cih clipseq; do
  b=$(basename "$c")
  "$SKJUMP" calibrate "$c" --origin "$origin" --out "cal_$b.json" >"cal_$b.txt" 2>&1 || { cat "cal_$b.txt"; fail "calibrate $c"; }
done
"$SKJUMP" calibrate mraw12/calib_clip.mraw --origin "$origin" --lines auto --out cal_lines.json >cal_lines.txt 2>&1 ||
  { cat cal_lines.txt; fail "calibrate calib_clip.mraw --lines auto"; }
grep -q "lines auto found" cal_lines.txt || { cat cal_lines.txt; fail "--lines auto on the MRAW clip"; }
/usr/bin/python3 -c "import json; t = json.load(open('mraw12/trial.json')); t['calibration']['image'] = 'calib_clip.cih'; json.dump(t, open('mraw12/trial_clip.json', 'w'))"
"$SKJUMP" analyze mraw12/trial_clip.json --out res_clip --no-overlay --no-report --quiet >sum_clip.txt 2>an_clip.log ||
  { cat an_clip.log; fail "analyze with calibration.image calib_clip.cih"; }
/usr/bin/python3 - <<'PY'
import json, sys
import numpy as np
def load(p):
    j = json.load(open(p))
    return np.array(j["homography_world_to_pixel"]), j["report"]
def world(h, u, v):
    x = np.linalg.solve(h, [u, v, 1.0])
    return x[:2] / x[2]
def poses(r):
    return [(p["first_frame"], p["last_frame"], sorted(p["tags"])) for p in r["still_poses"]]
ref, rr = load("cal_calib_clip.mp4.json")
ok = True
for name, bound in [("cal_calib_clip.cih.json", 5.0), ("cal_clipseq.json", 1e-6), ("res_clip/calib.json", 5.0)]:
    h, r = load(name)
    d = np.sort([1000 * np.hypot(*(world(h, u, v) - world(ref, u, v))) for u in np.linspace(0, 639, 9) for v in np.linspace(0, 479, 7)])
    rms = r["field_fit"]["rms_px"]
    print(f"{name} vs the MP4 clip: {len(r['still_poses'])} still poses, RMS {rms:.4f} vs {rr['field_fit']['rms_px']:.4f} px; "
          f"mapping median {d[len(d)//2]:.3f} mm, 95th {d[int(0.95*len(d))]:.3f} mm, worst {d[-1]:.3f} mm (bound {bound} mm)")
    ok &= r["method"] == "joint field fit" and len(poses(r)) == 5 and poses(r) == poses(rr)
    ok &= abs(rms - rr["field_fit"]["rms_px"]) <= 0.01 and d[-1] <= bound
sys.exit(0 if ok else 1)
PY
head -c 20000000 mraw12/calib_clip.mraw >cutclip.mraw && cp mraw12/calib_clip.cih cutclip.cih

# Bad input: exit 2 naming the file and the fix.
expect2() {
  local log=$1 want=$2; shift 2
  set +e; "$@" >/dev/null 2>"$log"; local rc=$?; set -e
  [ $rc -eq 2 ] || { cat "$log"; fail "exit $rc, not 2: $*"; }
  grep -q -- "$want" "$log" || { cat "$log"; fail "no '$want' in the message of: $*"; }
}
cp mraw12/video.cih cut.cih && head -c 3000000 mraw12/video.mraw >cut.mraw
expect2 cut.log "cut.mraw.*truncated" "$SKJUMP" track cut.mraw --seeds mraw12/seeds.csv --out cut.csv
sed 's/Color Bit : 12/Color Bit : 14/' mraw12/video.cih >deep.cih && ln -s "$tmp/mraw12/video.mraw" deep.mraw
expect2 deep.log "deep.cih.*bit depth 14" "$SKJUMP" track deep.mraw --seeds mraw12/seeds.csv --out deep.csv
sed 's/Image Width : 640/Image Width : 320/' mraw12/video.cih >wide.cih && ln -s "$tmp/mraw12/video.mraw" wide.mraw
expect2 wide.log "wide.mraw.*the header disagrees with the data" "$SKJUMP" track wide.mraw --seeds mraw12/seeds.csv --out wide.csv
expect2 cutclip.log "cutclip.mraw.*truncated" "$SKJUMP" calibrate cutclip.mraw --origin "$origin" --out cutclip.json
[ ! -e cutclip.json ] || fail "calibrate wrote a calibration from a truncated clip"
head -c 2000000 cine/video.cine >cut.cine
expect2 cutcine.log "cut.cine.*truncated" "$SKJUMP" track cut.cine --seeds cine/seeds.csv --out cutcine.csv
rm png/video/img_00040.png
expect2 gap.log "gap.*--allow-gaps" "$SKJUMP" track "png/video/img_%05d.png" --seeds png/seeds.csv --out gap.csv --fps 300
expect2 gapan.log "img_00039.png, bridged\|--allow-gaps" "$SKJUMP" analyze png/trial.json --out res_gap --no-overlay --no-report --quiet
[ ! -e res_gap ] || fail "analyze wrote results for a sequence with a gap"
"$SKJUMP" track "png/video/img_%05d.png" --seeds png/seeds.csv --out gap.csv --fps 300 --allow-gaps 2>gap_ok.log >/dev/null ||
  { cat gap_ok.log; fail "--allow-gaps"; }
grep -q "1 image(s) missing (numbers 40) after img_00039.png, bridged" gap_ok.log || { cat gap_ok.log; fail "bridged gap not reported"; }
"$SKJUMP" analyze png/trial.json --out res_gap --no-overlay --no-report --quiet --allow-gaps >sum_gap.txt 2>an_gap.log ||
  { cat an_gap.log; fail "analyze --allow-gaps"; }
grep -q "video_header_warning.*numbers 40) after img_00039.png, bridged" sum_gap.txt || { cat sum_gap.txt; fail "analyze: bridged gap not in the quality section"; }
# The overlay from that analysis, its display window adjusted: the frames under the drawing follow it.
"$SKJUMP" overlay --results res_gap --out gap_overlay.mp4 --allow-gaps --contrast 1.2 --brightness -40 >overlay.log 2>&1 ||
  { cat overlay.log; fail "overlay --allow-gaps --contrast --brightness"; }
grep -q "wrote gap_overlay.mp4 (242 frames)" overlay.log || { cat overlay.log; fail "overlay frames"; }
/usr/bin/python3 - <<'PY' || fail "overlay --contrast --brightness not applied to the frames"
import cv2
frame = cv2.VideoCapture("gap_overlay.mp4").read()[1]
source = cv2.imread("png/video/img_00000.png", cv2.IMREAD_GRAYSCALE)
corner = lambda img: float(img[-60:, -120:].mean())   # the snow at the bottom right, no drawing there
grey = cv2.cvtColor(frame, cv2.COLOR_BGR2GRAY)
want = min(255.0, 1.2 * corner(source) + 128 * (1 - 1.2) - 40)
print(f"overlay corner grey {corner(grey):.1f}, source {corner(source):.1f}, expected {want:.1f}")
raise SystemExit(0 if abs(corner(grey) - want) < 6 else 1)
PY
echo "camera files: OK"
