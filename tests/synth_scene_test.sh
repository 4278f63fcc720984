#!/usr/bin/env bash
# End-to-end test of `skjump synth --scene`: a random scene and named variants as a user runs
# them. The drawn choices reach truth/scene.json (with the family the validation harness groups
# by) and trial.json; the options given override the draw; the camera shake is in the truth
# pixels (within 1 px of the plain trial's, frame by frame); bad names exit 2 writing nothing.
# Usage: tests/synth_scene_test.sh path/to/skjump
set -euo pipefail
SKJUMP=${1:?usage: synth_scene_test.sh path/to/skjump}
SOURCE_DIR=${SKJUMP_SOURCE_DIR:-$(cd "$(dirname "$0")/.." && pwd)}
export SKJUMP_DATA=${SKJUMP_DATA:-$SOURCE_DIR/data}
PY=/usr/bin/python3
TMP=$(mktemp -d)
trap 'rm -rf "$TMP"' EXIT
fail() { echo "FAIL: $*" >&2; exit 1; }

grep -q -- "--scene" <<<"$("$SKJUMP" synth --help)" || fail "synth --help does not list --scene"
grep -q "tape" <<<"$("$SKJUMP" synth --help)" || fail "synth --help does not list the marker styles"

# ---- a random scene with the size and rate given (the rest drawn) ----
"$SKJUMP" synth --out "$TMP/random" --scene random --seed 11 --width 640 --height 480 --fps 120 > "$TMP/out.txt" 2> "$TMP/err.txt" ||
  { cat "$TMP/err.txt"; fail "synth --scene random failed"; }
grep -q "scene random:" "$TMP/out.txt" || fail "the summary does not name the scene: $(cat "$TMP/out.txt")"
$PY - "$TMP/random" <<'PY' || fail "random scene files"
import json, sys, csv
d = sys.argv[1]
scene = json.load(open(d + "/truth/scene.json"))
trial = json.load(open(d + "/trial.json"))
assert trial["truth"]["scene"] == "truth/scene.json", trial["truth"]
assert scene["name"] == "random"
fam = scene["family"]
for key in ("background", "light", "blur", "fps", "size", "side", "markers", "suit", "codec", "shake"):
    assert key in fam, key
assert fam["size"] == "640x480" and fam["fps"] == "120", fam   # the options given win
assert 1 <= scene["noise"] <= 8 and 1 / 2000 - 1e-9 <= scene["exposure_s"] <= 1 / 250 + 1e-9, scene
assert 6 <= scene["camera"]["distance_m"] <= 15 and abs(scene["camera"]["roll_deg"]) <= 3, scene["camera"]
rows = list(csv.DictReader(open(d + "/truth/frames.csv")))
assert len(rows) > 40
print("random scene:", fam)
PY

# ---- named variants: shake moves the truth pixels by at most 1 px; a marker style and codec given ----
common=(--seed 5 --width 640 --height 360 --fps 120)
"$SKJUMP" synth --out "$TMP/plain" "${common[@]}" > /dev/null 2>&1 || fail "synth plain failed"
"$SKJUMP" synth --out "$TMP/shake" --scene shake "${common[@]}" > /dev/null 2> "$TMP/err.txt" || { cat "$TMP/err.txt"; fail "synth --scene shake failed"; }
"$SKJUMP" synth --out "$TMP/hard" --scene hard --markers tape --codec h264 --crf 30 "${common[@]}" > /dev/null 2> "$TMP/err.txt" ||
  { cat "$TMP/err.txt"; fail "synth --scene hard failed"; }
[ ! -e "$TMP/plain/truth/scene.json" ] || fail "the plain scene writes truth/scene.json (it must stay as before)"
$PY - "$TMP" <<'PY' || fail "named variants"
import json, sys, csv, math
t = sys.argv[1]
plain = list(csv.DictReader(open(t + "/plain/truth/frames.csv")))
shake = list(csv.DictReader(open(t + "/shake/truth/frames.csv")))
assert len(plain) == len(shake)
moved = [math.hypot(float(s["knee_u"]) - float(p["knee_u"]), float(s["knee_v"]) - float(p["knee_v"])) for p, s in zip(plain, shake)]
assert max(moved) <= 1.0 + 1e-9 and max(moved) > 0.3, max(moved)
for p, s in zip(plain, shake):  # the world truth is the same
    assert p["knee_x"] == s["knee_x"] and p["knee_visible"] == s["knee_visible"]
hard = json.load(open(t + "/hard/truth/scene.json"))
assert hard["family"]["markers"] == "tape" and hard["family"]["codec"] == "h264" and hard["crf"] == 30, hard["family"]
assert hard["family"]["background"] == "cluttered" and hard["family"]["suit"] == "dark"
print("shake moves the truth by up to %.2f px" % max(moved))
PY

# ---- bad names: exit 2, nothing written ----
for bad in "--scene nonsense" "--markers square" "--codec vp9" "--exposure 0.5"; do
  set +e
  # shellcheck disable=SC2086
  "$SKJUMP" synth --out "$TMP/bad" $bad "${common[@]}" > "$TMP/bad.txt" 2>&1
  code=$?
  set -e
  [ "$code" = 2 ] || fail "synth $bad exited $code, not 2: $(cat "$TMP/bad.txt")"
  [ ! -e "$TMP/bad" ] || fail "synth $bad wrote $TMP/bad"
  grep -q -- "${bad%% *}" "$TMP/bad.txt" || fail "synth $bad: the message does not name the option: $(cat "$TMP/bad.txt")"
done
echo "synth --scene: ok"
