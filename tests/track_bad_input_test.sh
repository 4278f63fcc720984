#!/usr/bin/env bash
# skjump track and import-landmarks on bad input: each case exits 2 with a message naming the
# problem, and writes nothing. Also: a truncated video is refused unless --allow-truncated
# (then its readable frames are tracked, with a warning), and dropped frames are reported.
set -euo pipefail
SKJUMP=${1:?usage: track_bad_input_test.sh path/to/skjump}
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
fail() { echo "FAIL: $*"; exit 1; }

ffmpeg -v error -f lavfi -i testsrc=size=640x480:rate=240 -frames:v 60 -c:v libx264 -pix_fmt yuv420p "$tmp/clip.mp4"
ffmpeg -v error -i "$tmp/clip.mp4" -c copy -movflags +faststart "$tmp/faststart.mp4"
cat >"$tmp/seeds.csv" <<'CSV'
frame,hip_u,hip_v,knee_u,knee_v
2,320.5,240.25,330,260
CSV

expect_exit2() {  # expect_exit2 NAME PATTERN COMMAND...
  local name=$1 pattern=$2
  shift 2
  set +e
  "$@" >"$tmp/out.txt" 2>"$tmp/err.txt"
  local code=$?
  set -e
  [ "$code" -eq 2 ] || { cat "$tmp/err.txt"; fail "$name: exit $code, expected 2"; }
  grep -qi -- "$pattern" "$tmp/err.txt" || { cat "$tmp/err.txt"; fail "$name: message lacks '$pattern'"; }
  [ ! -e "$tmp/lm.csv" ] || fail "$name: an output was written"
  echo "ok: $name -> $(head -n1 "$tmp/err.txt")"
}

echo "this is not a video" >"$tmp/notes.mp4"
expect_exit2 "text file named .mp4" "notes.mp4" "$SKJUMP" track "$tmp/notes.mp4" --seeds "$tmp/seeds.csv" --out "$tmp/lm.csv"

size=$(stat -c %s "$tmp/clip.mp4")
head -c $((size / 2)) "$tmp/clip.mp4" >"$tmp/cut.mp4"
expect_exit2 "MP4 cut before its index" "truncated" "$SKJUMP" track "$tmp/cut.mp4" --seeds "$tmp/seeds.csv" --out "$tmp/lm.csv"

size=$(stat -c %s "$tmp/faststart.mp4")
head -c $((size / 2)) "$tmp/faststart.mp4" >"$tmp/cut_faststart.mp4"
expect_exit2 "truncated video" "truncated" "$SKJUMP" track "$tmp/cut_faststart.mp4" --seeds "$tmp/seeds.csv" --out "$tmp/lm.csv"
"$SKJUMP" track "$tmp/cut_faststart.mp4" --seeds "$tmp/seeds.csv" --out "$tmp/partial.csv" --allow-truncated --json \
  >"$tmp/partial.json" 2>"$tmp/partial.err" || fail "--allow-truncated did not track the readable frames"
grep -qi "truncated" "$tmp/partial.err" || { cat "$tmp/partial.err"; fail "no truncation warning"; }
/usr/bin/python3 - "$tmp/partial.json" "$tmp/partial.err" <<'PY'
import json, re, sys
d = json.load(open(sys.argv[1]))
v = d["video"]
assert v["truncated"] and 2 < v["frames"] < 60 and d["rows"] == v["frames"], v
# The warning names the file and says how many frames were read of how many the container states.
warning = [l for l in open(sys.argv[2]) if "truncated" in l]
assert warning and "cut_faststart.mp4" in warning[0], warning
numbers = [int(n) for n in re.findall(r"\b\d+\b", warning[0].split("cut_faststart.mp4", 1)[1])]
assert v["frames"] in numbers and 60 in numbers, (warning[0], numbers)
print(f"ok: truncated video, {v['frames']} of {v['container_frames']} frames tracked with --allow-truncated; "
      f"warning: {warning[0].strip()}")
PY

cat >"$tmp/unknown.csv" <<'CSV'
frame,elbow_u,elbow_v
0,100,100
CSV
expect_exit2 "seed naming an unknown landmark" "elbow" "$SKJUMP" track "$tmp/clip.mp4" --seeds "$tmp/unknown.csv" --out "$tmp/lm.csv"

cat >"$tmp/outside.csv" <<'CSV'
frame,hip_u,hip_v
0,700,100
CSV
expect_exit2 "seed outside the image" "outside" "$SKJUMP" track "$tmp/clip.mp4" --seeds "$tmp/outside.csv" --out "$tmp/lm.csv"

cat >"$tmp/late.csv" <<'CSV'
frame,hip_u,hip_v
500,100,100
CSV
expect_exit2 "seed frame beyond the video" "not in the video" "$SKJUMP" track "$tmp/clip.mp4" --seeds "$tmp/late.csv" --out "$tmp/lm.csv"
expect_exit2 "bad --direction" "direction" "$SKJUMP" track "$tmp/clip.mp4" --seeds "$tmp/seeds.csv" --out "$tmp/lm.csv" --direction sideways

# An existing output is kept without --force.
echo "keep me" >"$tmp/existing.csv"
set +e
"$SKJUMP" track "$tmp/clip.mp4" --seeds "$tmp/seeds.csv" --out "$tmp/existing.csv" 2>"$tmp/err.txt"
code=$?
set -e
[ "$code" -eq 2 ] && grep -q "keep me" "$tmp/existing.csv" || fail "existing output overwritten or wrong exit ($code)"
echo "ok: existing output kept"

# --fps overrides the container's rate (high-speed cameras often write a wrong one).
"$SKJUMP" track "$tmp/clip.mp4" --seeds "$tmp/seeds.csv" --out "$tmp/f.csv" --fps 1000 --json 2>/dev/null >"$tmp/f.json"
/usr/bin/python3 - "$tmp/f.json" <<'PY'
import json, sys
v = json.load(open(sys.argv[1]))["video"]
assert abs(v["fps"] - 1000) < 1e-9 and abs(v["container_fps"] - 240) < 1e-6 and v["frames"] == 60, v
assert not [i for i in v["issues"] if i["kind"] in ("dropped", "duplicate_timestamp")], v["issues"]
print(f"ok: --fps 1000 used, container states {v['container_fps']:g} fps; no frame issues reported")
PY
expect_exit2 "--fps not positive" "fps" "$SKJUMP" track "$tmp/clip.mp4" --seeds "$tmp/seeds.csv" --out "$tmp/lm.csv" --fps -5

# Dropped frames: frame 20 removed with the timestamps kept.
ffmpeg -v error -i "$tmp/clip.mp4" -vf "select='not(eq(n\,20))'" -fps_mode passthrough -c:v libx264 -pix_fmt yuv420p "$tmp/dropped.mp4"
"$SKJUMP" track "$tmp/dropped.mp4" --seeds "$tmp/seeds.csv" --out "$tmp/d.csv" --json 2>/dev/null >"$tmp/d.json"
/usr/bin/python3 - "$tmp/d.json" <<'PY'
import json, sys
issues = json.load(open(sys.argv[1]))["video"]["issues"]
dropped = [i for i in issues if i["kind"] == "dropped"]
assert len(dropped) == 1 and dropped[0]["frame"] == 20, issues
print("ok: dropped frame reported:", dropped[0]["detail"])
PY

# Imports: DeepLabCut CSV with a name map; a bad map target exits 2.
cat >"$tmp/dlc.csv" <<'CSV'
scorer,DLC,DLC,DLC,DLC,DLC,DLC
bodyparts,RHip,RHip,RHip,RKnee,RKnee,RKnee
coords,x,y,likelihood,x,y,likelihood
0,100.5,200,0.98,110,230,0.4
1,101.5,201,0.97,111,231,0.99
CSV
"$SKJUMP" import-landmarks --dlc "$tmp/dlc.csv" --map RHip=hip,RKnee=knee --out "$tmp/imported.csv" >/dev/null
grep -q "^frame,hip_u,hip_v,hip_q,knee_u,knee_v,knee_q" "$tmp/imported.csv" || fail "import header"
grep -q "^0,100.5,200,0.98,110,230,0.4" "$tmp/imported.csv" || fail "import values"
echo "ok: DeepLabCut import"
expect_exit2 "import with an unknown landmark name" "elbow" "$SKJUMP" import-landmarks --dlc "$tmp/dlc.csv" --map RHip=elbow --out "$tmp/lm.csv"
echo "track bad input test passed"
