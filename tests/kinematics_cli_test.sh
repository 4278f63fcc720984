#!/usr/bin/env bash
# skjump kinematics end to end on an analytic jumper (tests/data/kinematics/analytic_trial.py):
# world and pixel landmarks give the known take-off posture; the four outputs, --append-posture,
# gaps, a walking trial through a mapping file, and the bad-input cases (exit 2, the file and
# field named, nothing written).
set -u
SKJUMP="$1"
SRC="${SKJUMP_SOURCE_DIR:-$(cd "$(dirname "$0")/.." && pwd)}"
PY=/usr/bin/python3
GEN="$SRC/tests/data/kinematics/analytic_trial.py"
TMP=$(mktemp -d)
trap 'rm -rf "$TMP"' EXIT
fail() { echo "FAIL: $*"; exit 1; }

$PY "$GEN" write "$TMP/in" || fail "generator"
IN="$TMP/in"

# expect_exit2 NAME PATTERN OUTDIR -- command...: exit 2, stderr matching PATTERN, OUTDIR empty.
expect_exit2() {
  local name="$1" pattern="$2" outdir="$3"; shift 3
  mkdir -p "$outdir"
  "$@" > "$TMP/err.out" 2> "$TMP/err.txt"
  local rc=$?
  [ $rc -eq 2 ] || { cat "$TMP/err.txt"; fail "$name: exit $rc, expected 2"; }
  grep -q -- "$pattern" "$TMP/err.txt" || { cat "$TMP/err.txt"; fail "$name: message does not name '$pattern'"; }
  [ -z "$(ls -A "$outdir")" ] || fail "$name: wrote $(ls "$outdir")"
  echo "ok  $name: $(head -1 "$TMP/err.txt")"
}

# 1. World landmarks, no filter: the exact take-off posture.
mkdir -p "$TMP/world"
"$SKJUMP" kinematics "$IN/world.csv" --world --athlete "$IN/athlete.json" --cutoff none \
  --photocell-frame 81 --out "$TMP/world/kinematics.csv" --json > "$TMP/world.json" || fail "world: exit $?"
for f in kinematics.csv by_distance.csv takeoff_posture.csv kinematics.json; do
  [ -s "$TMP/world/$f" ] || fail "world: $f not written"
done
head -1 "$TMP/world/kinematics.csv" | grep -qx \
  "frame,t,shoulder_x,shoulder_y,hip_x,hip_y,knee_x,knee_y,ankle_x,ankle_y,toe_x,toe_y,ski_tip_x,ski_tip_y,ski_tail_x,ski_tail_y,CGx,CGy,Vx,Vy,V,beta,gamma,alpha,tau,kappa,theta,epsilon,sigma,knee,hip,thigh,shank,foot,kappa_dot,tau_dot" \
  || fail "kinematics.csv header: $(head -1 "$TMP/world/kinematics.csv")"
[ "$(wc -l < "$TMP/world/kinematics.csv")" -eq 182 ] || fail "kinematics.csv rows"
[ "$(wc -l < "$TMP/world/by_distance.csv")" -eq 8 ] || fail "by_distance.csv rows (header, units, 0..5 m)"
head -1 "$TMP/world/by_distance.csv" | grep -q "^trial,distance,.*,dVx,dVy,DCGy$" || fail "by_distance.csv header"
$PY - "$TMP/world.json" "$IN/expected.json" "$TMP/world/takeoff_posture.csv" <<'PYEOF' || fail "world: values"
import csv, json, sys
k = json.load(open(sys.argv[1])); e = json.load(open(sys.argv[2]))
t = k["takeoff"]
assert abs(t["frame"] - e["takeoff_frame"]) < 1e-6, t["frame"]
worst = max(abs(t[q] - v) for q, v in e["takeoff"].items())
assert worst < 1e-3, worst
assert k["photocell_0m"]["frame"] == 81 and abs(k["photocell_0m"]["minus_takeoff_frames"] - 0.7) < 1e-6
assert [round(r["distance"]) for r in k["by_distance"]] == [0, 1, 2, 3, 4, 5]
assert abs(k["by_distance"][0]["dVx"]) < 1e-12 and k["delta_kappa"] is not None
rows = [r for r in csv.DictReader(open(sys.argv[3])) if not r["trial"].startswith("#")]  # not the units row
assert len(rows) == 1 and abs(float(rows[0]["epsilon"]) - e["takeoff"]["epsilon"]) < 0.05 + 1e-3  # rounded to 0.1 deg
assert rows[0]["knee_0m"] != "" and rows[0]["trial"].endswith("world.csv")
print("ok  world landmarks: take-off frame %.6f, worst angle error %.2g deg" % (t["frame"], worst))
PYEOF

# 2. Pixel landmarks through the calibration: the same numbers; the default 6 Hz filter's bias.
mkdir -p "$TMP/px" "$TMP/f6"
"$SKJUMP" kinematics "$IN/pixels.csv" --calib "$IN/calib.json" --image-size 1920x1080 --athlete "$IN/athlete.json" \
  --cutoff none --out "$TMP/px/kinematics.csv" --label px --append-posture "$TMP/all.csv" > /dev/null || fail "pixels: exit $?"
"$SKJUMP" kinematics "$IN/pixels.csv" --calib "$IN/calib.json" --athlete "$IN/athlete.json" \
  --out "$TMP/f6/kinematics.csv" --label f6 --append-posture "$TMP/all.csv" > /dev/null || fail "6 Hz: exit $?"
$PY - "$TMP/world/kinematics.json" "$TMP/px/kinematics.json" "$TMP/f6/kinematics.json" "$TMP/all.csv" <<'PYEOF' || fail "pixels: values"
import csv, json, sys
w, p, f = (json.load(open(a))["takeoff"] for a in sys.argv[1:4])
worst = max(abs(w[q] - p[q]) for q in w if isinstance(w[q], float))
assert worst < 1e-6, worst
rows = [r for r in csv.DictReader(open(sys.argv[4])) if not r["trial"].startswith("#")]
assert [r["trial"] for r in rows] == ["px", "f6"], rows
bias = {q: f[q] - w[q] for q in ("tau", "kappa", "epsilon", "theta", "gamma", "alpha", "knee", "hip")}
print("ok  pixel landmarks = world (%.1g); 6 Hz filter moves the posture by " % worst +
      ", ".join("%s %+.3f" % kv for kv in bias.items()) + " deg; posture rows appended: %d" % len(rows))
assert max(abs(v) for v in bias.values()) < 0.5
PYEOF

# 3. Existing outputs are not overwritten without --force; with --force they are.
"$SKJUMP" kinematics "$IN/world.csv" --world --athlete "$IN/athlete.json" --out "$TMP/world/kinematics.csv" \
  > /dev/null 2> "$TMP/err.txt" && fail "overwrite without --force"
grep -q "already exists" "$TMP/err.txt" || fail "overwrite message"
"$SKJUMP" kinematics "$IN/world.csv" --world --athlete "$IN/athlete.json" --out "$TMP/world/kinematics.csv" --force \
  > /dev/null || fail "--force"
echo "ok  outputs protected without --force"

# 4. Gaps: 3 frames are bridged (same posture within 0.2 deg), 40 frames around the take-off refused.
$PY "$GEN" gap "$IN/world.csv" "$TMP/gap3.csv" 78 80
$PY "$GEN" gap "$IN/world.csv" "$TMP/gap40.csv" 60 99
mkdir -p "$TMP/g3" "$TMP/g0"
"$SKJUMP" kinematics "$IN/world.csv" --world --athlete "$IN/athlete.json" --out "$TMP/g0/kinematics.csv" > /dev/null || fail "g0"
"$SKJUMP" kinematics "$TMP/gap3.csv" --world --athlete "$IN/athlete.json" --out "$TMP/g3/kinematics.csv" > /dev/null || fail "gap3: exit $?"
$PY - "$TMP/g0/kinematics.json" "$TMP/g3/kinematics.json" <<'PYEOF' || fail "gap3 posture"
import json, sys
a, b = (json.load(open(x)) for x in sys.argv[1:3])
worst = max(abs(a["takeoff"][q] - b["takeoff"][q]) for q in ("tau", "kappa", "epsilon", "theta", "gamma", "alpha", "knee", "hip"))
assert len(b["gaps"]) == 7 and all(g["filled"] and g["frames"] == 3 for g in b["gaps"])
assert worst < 0.2, worst
print("ok  3-frame gap: posture within %.2g deg" % worst)
PYEOF
expect_exit2 "40-frame gap" "take-off posture cannot be computed" "$TMP/g40" \
  "$SKJUMP" kinematics "$TMP/gap40.csv" --world --athlete "$IN/athlete.json" --out "$TMP/g40/kinematics.csv"
mkdir -p "$TMP/g40b"
"$SKJUMP" kinematics "$TMP/gap40.csv" --world --athlete "$IN/athlete.json" --out "$TMP/g40b/kinematics.csv" \
  --allow-missing-takeoff --append-posture "$TMP/all.csv" > /dev/null 2> "$TMP/warn.txt" || fail "--allow-missing-takeoff"
[ -e "$TMP/g40b/takeoff_posture.csv" ] && fail "posture written without a take-off"
grep -q "cannot be computed" "$TMP/warn.txt" || fail "no warning for the missing take-off"
[ "$(jq -r '.takeoff' "$TMP/g40b/kinematics.json")" = "null" ] || fail "takeoff not null"
[ "$(wc -l < "$TMP/all.csv")" -eq 4 ] || fail "a row was appended without a take-off (header, units row, px, f6)"
echo "ok  --allow-missing-takeoff writes the rest, no posture"

# 5. A walking trial with other marker names through a mapping file: ski quantities omitted.
awk -F, 'BEGIN{OFS=","} NR==1{print "Frame,RGT_X,RGT_Y,RKNE_X,RKNE_Y,RANK_X,RANK_Y,RTOE_X,RTOE_Y"; next}
         {print $1, $4*1000, $5*1000, $6*1000, $7*1000, $8*1000, $9*1000, $10*1000, $11*1000}' "$IN/world.csv" > "$TMP/walk.csv"
cat > "$TMP/walk_map.json" <<'EOF'
{"unit": "m", "scale": 0.001, "frame": "Frame",
 "landmarks": {"hip": {"x": "RGT_X", "y": "RGT_Y"}, "knee": {"x": "RKNE_X", "y": "RKNE_Y"},
               "ankle": {"x": "RANK_X", "y": "RANK_Y"}, "toe": {"x": "RTOE_X", "y": "RTOE_Y"}}}
EOF
echo '{"name": "walker", "height": 1.75, "body_mass": 70, "equipment": []}' > "$TMP/walker.json"  # walking: no skis, on purpose
mkdir -p "$TMP/walk"
"$SKJUMP" kinematics "$TMP/walk.csv" --world --mapping "$TMP/walk_map.json" --athlete "$TMP/walker.json" --fps 100 \
  --out "$TMP/walk/kinematics.csv" > /dev/null 2>&1 || fail "walking: exit $?"
head -1 "$TMP/walk/kinematics.csv" | grep -qx "frame,t,hip_x,hip_y,knee_x,knee_y,ankle_x,ankle_y,toe_x,toe_y,tau,knee,thigh,shank,foot,tau_dot" \
  || fail "walking header: $(head -1 "$TMP/walk/kinematics.csv")"
[ -e "$TMP/walk/by_distance.csv" ] && fail "walking: by_distance.csv written"
echo "ok  walking trial through a mapping file"

# 6. Bad input: exit 2, the file and field named, nothing written.
sed '1s/shoulder_x/elbow_x/; 1s/shoulder_y/elbow_y/' "$IN/world.csv" > "$TMP/unknown.csv"
expect_exit2 "unknown landmark" "unknown.csv.*elbow" "$TMP/b1" \
  "$SKJUMP" kinematics "$TMP/unknown.csv" --world --athlete "$IN/athlete.json" --out "$TMP/b1/kinematics.csv"
expect_exit2 "calibration for another image size" "image" "$TMP/b2" \
  "$SKJUMP" kinematics "$IN/pixels.csv" --calib "$IN/calib.json" --image-size 1280x720 --athlete "$IN/athlete.json" \
  --out "$TMP/b2/kinematics.csv"
jq '.image_size = [1280, 720]' "$IN/calib.json" > "$TMP/small_calib.json"
expect_exit2 "landmarks outside the calibrated image" "outside the 1280x720 image" "$TMP/b3" \
  "$SKJUMP" kinematics "$IN/pixels.csv" --calib "$TMP/small_calib.json" --athlete "$IN/athlete.json" --out "$TMP/b3/kinematics.csv"
awk -F, 'BEGIN{OFS=","} NR==50{$6="1.2.3"} {print}' "$IN/world.csv" > "$TMP/text.csv"
expect_exit2 "non-numeric cell" "text.csv.*line 50" "$TMP/b4" \
  "$SKJUMP" kinematics "$TMP/text.csv" --world --athlete "$IN/athlete.json" --out "$TMP/b4/kinematics.csv"
awk 'NR==30{held=$0; next} NR==31{print; print held; next} {print}' "$IN/world.csv" > "$TMP/order.csv"
expect_exit2 "frames out of order" "order.csv.*strictly increasing" "$TMP/b5" \
  "$SKJUMP" kinematics "$TMP/order.csv" --world --athlete "$IN/athlete.json" --out "$TMP/b5/kinematics.csv"
jq 'del(.body_mass)' "$IN/athlete.json" > "$TMP/nomass.json"
expect_exit2 "athlete without mass" "nomass.json.*body_mass" "$TMP/b6" \
  "$SKJUMP" kinematics "$IN/world.csv" --world --athlete "$TMP/nomass.json" --out "$TMP/b6/kinematics.csv"
expect_exit2 "cutoff above Nyquist" "Nyquist" "$TMP/b7" \
  "$SKJUMP" kinematics "$IN/world.csv" --world --athlete "$IN/athlete.json" --cutoff 130 --out "$TMP/b7/kinematics.csv"
expect_exit2 "neither --calib nor --world" "exactly one of --calib" "$TMP/b8" \
  "$SKJUMP" kinematics "$IN/world.csv" --athlete "$IN/athlete.json" --out "$TMP/b8/kinematics.csv"
echo '# not a posture file' > "$TMP/other.csv"; echo 'a,b' >> "$TMP/other.csv"; echo '1,2' >> "$TMP/other.csv"
expect_exit2 "append to a foreign CSV" "other.csv" "$TMP/b9" \
  "$SKJUMP" kinematics "$IN/world.csv" --world --athlete "$IN/athlete.json" --out "$TMP/b9/kinematics.csv" \
  --append-posture "$TMP/other.csv"
echo "PASS"
