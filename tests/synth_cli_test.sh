#!/usr/bin/env bash
# End-to-end test of `skjump synth`: a default trial with all its files, a decodable video with
# the right frame count and rate, self-consistent truth (checked by an independent Python), and
# bad input that exits 2 without writing anything.
# Usage: tests/synth_cli_test.sh path/to/skjump
set -euo pipefail
SKJUMP=${1:?usage: synth_cli_test.sh path/to/skjump}
SOURCE_DIR=${SKJUMP_SOURCE_DIR:-$(cd "$(dirname "$0")/.." && pwd)}
export SKJUMP_DATA=${SKJUMP_DATA:-$SOURCE_DIR/data}
PY=/usr/bin/python3
TMP=$(mktemp -d)
trap 'rm -rf "$TMP"' EXIT
fail() { echo "FAIL: $*" >&2; exit 1; }

# ---- a default trial ----
start=$(date +%s.%N)
"$SKJUMP" synth --out "$TMP/trial" --seed 3 > "$TMP/out.txt" 2> "$TMP/err.txt" || { cat "$TMP/err.txt"; fail "synth failed"; }
elapsed=$(echo "$(date +%s.%N) - $start" | bc)
echo "default trial generated in ${elapsed} s"
grep -q "synthetic trial in" "$TMP/out.txt" || fail "no summary printed"
for f in trial.json video.mp4 calib.png force.csv seeds.csv truth/frames.csv truth/takeoff.json truth/camera.json; do
  [ -s "$TMP/trial/$f" ] || fail "missing $f"
done
ls "$TMP" | grep -q "tmp-" && fail "staging folder left behind"

# ---- the video decodes with the frame count and rate of the truth ----
frames=$($PY -c "import json,sys; print(json.load(open(sys.argv[1]))['sync']['frames'])" "$TMP/trial/truth/takeoff.json")
probe=$(ffprobe -v error -select_streams v:0 -count_frames -show_entries stream=nb_read_frames,r_frame_rate,width,height \
        -of default=noprint_wrappers=1 "$TMP/trial/video.mp4")
echo "$probe"
echo "$probe" | grep -q "^nb_read_frames=$frames$" || fail "video has not $frames frames"
echo "$probe" | grep -q "^r_frame_rate=240/1$" || fail "video is not 240 fps"
echo "$probe" | grep -q "^width=1280$" || fail "video is not 1280 wide"
echo "$probe" | grep -q "^height=720$" || fail "video is not 720 high"
[ "$(ffprobe -v error -show_entries stream=width -of csv=p=0 "$TMP/trial/calib.png")" = "1280" ] || fail "calib.png size"

# ---- truth self-consistency, independently of the C++ code ----
"$SKJUMP" segments --height 1.75 --body-mass 61.6 --equipment "$SKJUMP_DATA/equipment/thesis_table6.json" --json \
  > "$TMP/segments.json"
cat > "$TMP/check.py" <<'EOF'
import csv, json, math, sys
trial, segments_file, data = sys.argv[1], sys.argv[2], sys.argv[3]
names = ["shoulder", "hip", "knee", "ankle", "toe", "ski_tip", "ski_tail"]
rows = list(csv.DictReader(open(trial + "/truth/frames.csv")))
header = open(trial + "/truth/frames.csv").readline().strip().split(",")
expected = ["frame", "t"] + [n + s for n in names for s in ("_u", "_v", "_x", "_y", "_visible")] + \
    "CGx,CGy,Vx,Vy,V,beta,gamma,alpha,tau,kappa,theta,epsilon,sigma,knee,hip,thigh,shank,foot,kappa_dot,tau_dot".split(",")
assert header == expected, "frames.csv header differs: %s" % header
take = json.load(open(trial + "/truth/takeoff.json"))
cam = json.load(open(trial + "/truth/camera.json"))
tj = json.load(open(trial + "/trial.json"))
seg = {s["segment"]: s for s in json.load(open(segments_file))["segments"]}
winter = json.load(open(data + "/anthropometry/winter1990.json"))
frac = {s["name"]: s["com_from_proximal"] for s in winter["segments"]}
frac["HAT"] = winter["hat"]["com_from_proximal"]
skis = [i for i in json.load(open(data + "/equipment/thesis_table6.json"))["items"] if i["segment"] == "skis"][0]
ski_frac = skis["com_from_proximal"] / (skis["length_per_height"] * 1.75)
model = [("HAT", "hip", "shoulder", seg["HAT"]["mass"], frac["HAT"]),
         ("thigh", "hip", "knee", seg["thigh"]["mass"], frac["thigh"]),
         ("shank", "knee", "ankle", seg["shank"]["mass"], frac["shank"]),
         ("foot", "ankle", "toe", seg["foot"]["mass"], frac["foot"]),
         ("skis", "ski_tail", "ski_tip", seg["skis"]["mass"], ski_frac)]
total = sum(m[3] for m in model)
assert abs(total - 72.1) < 0.05, total
R = cam["rotation"]; T = cam["translation"]; z_athlete = tj["calibration"]["plane_offset"]
def project(x, y):
    p = [R[i][0] * x + R[i][1] * y + R[i][2] * z_athlete + T[i] for i in range(3)]
    a, b = p[0] / p[2], p[1] / p[2]
    r2 = a * a + b * b
    d = 1 + cam["k1"] * r2 + cam["k2"] * r2 * r2
    return cam["fx"] * a * d + cam["cx"], cam["fy"] * b * d + cam["cy"]
worst = {"identity": 0, "cog": 0, "px": 0}
for r in rows:
    f = {k: float(v) for k, v in r.items() if v != ""}
    worst["identity"] = max(worst["identity"], abs(f["theta"] - (f["tau"] - f["gamma"])),
                            abs(f["epsilon"] - (180 + f["kappa"] - f["tau"])), abs(f["alpha"] - (f["gamma"] - f["beta"])),
                            abs(f["sigma"] - (180 - f["epsilon"])))
    cg = [0, 0]
    for _, a, b, m, c in model:
        for k, axis in ((0, "_x"), (1, "_y")):
            cg[k] += m * (f[a + axis] + c * (f[b + axis] - f[a + axis]))
    worst["cog"] = max(worst["cog"], abs(cg[0] / total - f["CGx"]), abs(cg[1] / total - f["CGy"]))
    for n in names:
        u, v = project(f[n + "_x"], f[n + "_y"])
        worst["px"] = max(worst["px"], abs(u - f[n + "_u"]), abs(v - f[n + "_v"]))
    beta = math.degrees(math.atan2(f["Vy"], f["Vx"]))
    assert abs(beta - f["beta"]) < 1e-9
    assert abs(math.hypot(f["Vx"], f["Vy"]) - f["V"]) < 1e-9
print("worst identity %.2e deg, CoG %.2e m, projection %.2e px over %d frames" % (worst["identity"], worst["cog"], worst["px"], len(rows)))
assert worst["identity"] < 1e-6, worst
assert worst["cog"] < 1e-6, worst
assert worst["px"] < 0.01, worst
# The barrier hides the ankle on the in-run; all seven are visible after the edge.
visible_ankle = [(float(r["t"]), r["ankle_visible"]) for r in rows]
assert all(v == "0" for t, v in visible_ankle if t < -0.05), "ankle visible on the in-run"
assert any(v == "1" for t, v in visible_ankle if t > 0.05), "ankle never visible in flight"
# Frame times follow the trigger photocell plus latency.
sync = take["sync"]
for r in rows[:5]:
    assert abs(float(r["t"]) - (sync["frame0_time"] + int(r["frame"]) / sync["fps"])) < 1e-12
assert abs(sync["trigger_time"] - take["force"]["photocells"]["pc12"]) < 1e-12
# Take-off: the ankle's X is 0, the CoG where frames.csv interpolates it.
to = take["takeoff"]
assert abs(to["ankle_x"]) < 1e-9 and abs(to["t"]) < 1e-9, to["t"]
assert abs(to["theta"] - (to["tau"] - to["gamma"])) < 1e-9
bd = take["by_distance"]
assert [b["distance"] for b in bd] == [0, 1, 2, 3, 4, 5]
for b in bd:
    assert abs(b["ankle_x"] - b["distance"]) < 1e-6, b
assert abs(take["delta_tau"] - (bd[5]["tau"] - bd[0]["tau"])) < 1e-12
for key in ["Fmax1", "Fmax2", "F2_F1", "Vmax", "DCG_min", "T1", "DCG_0m", "Ts_s", "Ts_t", "F_mean_6_0", "Fz_peak", "I_6_0"]:
    assert key in take["force"]["method"] and key in take["force"]["physical"], key
assert abs(take["force"]["mass"] - 72.1) < 0.05
# force.csv: header, recorder clock from 0, pc0 cut at recorder_time_of_pc0.
force = list(csv.reader(open(trial + "/force.csv")))
assert force[0] == ["t", "Fa", "pc12", "pc10", "pc6", "pc0"], force[0]
t = [float(r[0]) for r in force[1:]]
rate = take["force"]["sample_rate"]
assert t[0] == 0 and abs(t[1] - 1 / rate) < 1e-12
pc0 = [float(r[5]) for r in force[1:]]
cut = next(i for i in range(1, len(pc0)) if pc0[i] < 2.525 <= pc0[i - 1])
tc = t[cut - 1] + (pc0[cut - 1] - 2.525) / (pc0[cut - 1] - pc0[cut]) * (t[cut] - t[cut - 1])
assert abs(tc - take["force"]["recorder_time_of_pc0"]) < 0.1 / rate, (tc, take["force"]["recorder_time_of_pc0"])
# trial.json and seeds.csv.
assert tj["video"] == "video.mp4" and tj["calibration"]["image"] == "calib.png" and tj["force"]["file"] == "force.csv"
assert len(tj["calibration"]["origin_px"]) == 2 and tj["athlete"]["height"] == 1.75
seeds = list(csv.DictReader(open(trial + "/seeds.csv")))
assert len(seeds) == 1 and all(n + "_u" in seeds[0] for n in names)
print("truth self-consistent")
EOF
$PY "$TMP/check.py" "$TMP/trial" "$TMP/segments.json" "$SKJUMP_DATA" || fail "truth of the default trial"

# ---- determinism: the same seed gives the same force and truth, another seed another force ----
"$SKJUMP" synth --out "$TMP/again" --seed 3 --width 320 --height 240 > /dev/null 2>&1 || fail "second synth failed"
cmp -s "$TMP/trial/force.csv" "$TMP/again/force.csv" || fail "same seed, different force.csv"
$PY - "$TMP/trial/truth/takeoff.json" "$TMP/again/truth/takeoff.json" <<'EOF' || fail "same seed, different takeoff.json"
import json, sys
a, b = (json.load(open(f)) for f in sys.argv[1:3])
for d in (a, b):
    d.pop("synthetic")  # records the options, which differ (image size)
    for key in ("takeoff", "photocell_0m"):
        d[key].pop("frame")
    for row in d["by_distance"]:
        row.pop("frame")
sys.exit(0 if a == b else 1)
EOF
"$SKJUMP" synth --out "$TMP/other" --seed 4 --width 320 --height 240 --force-rate 1000 --k1 0.1 --plane-offset 0.2 \
  --trigger-latency 0.004 > /dev/null 2>&1 || fail "third synth failed"
$PY "$TMP/check.py" "$TMP/other" "$TMP/segments.json" "$SKJUMP_DATA" || fail "truth of a distorted, offset trial"
cmp -s "$TMP/trial/force.csv" "$TMP/other/force.csv" && fail "different seeds, same force.csv"
[ "$($PY -c "import json,sys; print(json.load(open(sys.argv[1]))['force']['sample_rate'])" "$TMP/other/truth/takeoff.json")" = "1000.0" ] \
  || fail "--force-rate 1000 not applied"

# ---- bad input exits 2 and writes nothing ----
expect_usage_error() {  # expect_usage_error OUT args...
  local out=$1; shift
  touch "$TMP/bad.out" "$TMP/bad.err"
  local before; before=$(ls -A "$TMP" | sort)
  set +e
  "$SKJUMP" synth --out "$out" "$@" > "$TMP/bad.out" 2> "$TMP/bad.err"
  local code=$?
  set -e
  [ "$code" = 2 ] || { cat "$TMP/bad.err"; fail "synth $* exited $code, not 2"; }
  [ -s "$TMP/bad.err" ] || fail "synth $* printed no message"
  [ "$(ls -A "$TMP" | sort)" = "$before" ] || fail "synth $* left files behind"
  echo "ok (exit 2): $* -> $(head -1 "$TMP/bad.err")"
}
expect_usage_error "$TMP/bad1" --no-such-option
expect_usage_error "$TMP/bad2" --body-mass -5
expect_usage_error "$TMP/bad3" --fps 0
expect_usage_error "$TMP/bad4" --posture sideways
expect_usage_error "$TMP/bad5" --athlete-height 0
expect_usage_error "$TMP/bad6" --f2-f1 1.0 --vmax 3.0  # no plausible take-off does that
expect_usage_error "/proc/skjump_synth_test_$$"  # a folder that cannot be created
touch "$TMP/not_a_folder"
expect_usage_error "$TMP/not_a_folder/trial"
before=$(md5sum "$TMP/trial/force.csv")
expect_usage_error "$TMP/trial"  # exists, no --force
[ "$(md5sum "$TMP/trial/force.csv")" = "$before" ] || fail "existing trial was modified"
echo "synth_cli_test passed"
