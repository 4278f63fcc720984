#!/usr/bin/env bash
# skjump kinematics against `skjump synth` truth (truth/frames.csv world landmarks, no tracking):
# every angle within 0.05 deg, CoG within 1 mm, Vx/Vy within 0.02 m/s away from the ends, the
# take-off instant within 0.5 ms, for the three postures; the default 6 Hz filter's own bias, across
# the take-off and with --split-at-takeoff (reported); a 3-frame gap (same posture within 0.2 deg); a 40-frame gap around take-off (a
# clear message, exit 2); Winter's residual analysis on truth + 0.5 px noise (median cutoff
# within 1 Hz of 6 Hz). Checks: tests/data/kinematics/check_against_truth.py.
set -u
SKJUMP="$1"
SRC="${SKJUMP_SOURCE_DIR:-$(cd "$(dirname "$0")/.." && pwd)}"
PY=/usr/bin/python3
CHECK="$SRC/tests/data/kinematics/check_against_truth.py"
TMP=$(mktemp -d)
trap 'rm -rf "$TMP"' EXIT
fail() { echo "FAIL: $*"; exit 1; }

run() {  # run OUTDIR FRAMES TRIALDIR [options...]
  local out="$1" frames="$2" trial="$3"; shift 3
  mkdir -p "$out"
  local t0
  t0=$(jq '.sync.frame0_time' "$trial/truth/takeoff.json")
  "$SKJUMP" kinematics "$frames" --world --athlete "$trial/trial.json" --t0 "$t0" --photocell-time 0 \
    --out "$out/kinematics.csv" "$@" > "$out/stdout.txt" 2> "$out/stderr.txt"
}

for posture in hip_large hip_small mh; do
  S="$TMP/$posture"
  "$SKJUMP" synth --out "$S" --posture "$posture" > /dev/null 2>&1 || fail "synth --posture $posture"
  run "$TMP/k_$posture" "$S/truth/frames.csv" "$S" --cutoff none || fail "$posture: exit $?: $(cat "$TMP/k_$posture/stderr.txt")"
  echo -n "$posture: "
  $PY "$CHECK" truth "$TMP/k_$posture" "$S/truth" || fail "$posture: truth bounds"
  run "$TMP/f_$posture" "$S/truth/frames.csv" "$S" || fail "$posture 6 Hz: exit $?"
  echo -n "$posture: "
  $PY "$CHECK" bias "$TMP/f_$posture" "$S/truth" || fail "$posture: bias report"
  run "$TMP/s_$posture" "$S/truth/frames.csv" "$S" --split-at-takeoff || fail "$posture 6 Hz split: exit $?"
  jq -e '.filter.split_at_takeoff_frame != null' "$TMP/s_$posture/kinematics.json" > /dev/null || fail "$posture: no split reported"
  echo -n "$posture: "
  $PY "$CHECK" bias "$TMP/s_$posture" "$S/truth" || fail "$posture: bias report (split)"
done

S="$TMP/hip_large"
# A 3-frame gap in every landmark at the take-off (frames t-1..t+1): bridged, same posture.
TO=$(jq '.takeoff.frame | floor' "$S/truth/takeoff.json")
awk -F, -v a=$((TO - 1)) -v b=$((TO + 1)) 'BEGIN{OFS=","} NR>1 && $1>=a && $1<=b {for(i=3;i<=NF;i++) if(i<=37) $i=""} {print}' \
  "$S/truth/frames.csv" > "$TMP/gap3.csv"
run "$TMP/g3" "$TMP/gap3.csv" "$S" || fail "gap3: exit $?: $(cat "$TMP/g3/stderr.txt")"
[ "$(jq '[.gaps[] | select(.filled and .frames == 3)] | length' "$TMP/g3/kinematics.json")" -eq 7 ] || fail "gap3: gaps not reported"
$PY "$CHECK" same "$TMP/f_hip_large" "$TMP/g3" 0.2 || fail "gap3 posture"

# A 40-frame gap around the take-off: a message, not a number; nothing written.
awk -F, -v a=$((TO - 20)) -v b=$((TO + 19)) 'BEGIN{OFS=","} NR>1 && $1>=a && $1<=b {for(i=3;i<=NF;i++) if(i<=37) $i=""} {print}' \
  "$S/truth/frames.csv" > "$TMP/gap40.csv"
run "$TMP/g40" "$TMP/gap40.csv" "$S"
rc=$?
[ $rc -eq 2 ] || fail "gap40: exit $rc, expected 2"
grep -q "take-off posture cannot be computed" "$TMP/g40/stderr.txt" || fail "gap40: message: $(cat "$TMP/g40/stderr.txt")"
[ -e "$TMP/g40/kinematics.csv" ] && fail "gap40: kinematics.csv written"
echo "40-frame gap: $(head -c 220 "$TMP/g40/stderr.txt")..."

# Residual analysis on truth + 0.5 px of noise (53.3 px/m in the default synthetic view: 9.4 mm).
PXM=$(awk -F, 'NR==2{u=$3;x=$5} NR==100{print ($3-u)/($5-x); exit}' "$S/truth/frames.csv")
SIGMA=$(echo "0.5 / $PXM" | bc -l)
for seed in 1 2 3; do
  $PY "$CHECK" noisy "$S/truth/frames.csv" "$TMP/noisy$seed.csv" "$SIGMA" "$seed"
  run "$TMP/n$seed" "$TMP/noisy$seed.csv" "$S" --cutoff auto || fail "auto: exit $?: $(cat "$TMP/n$seed/stderr.txt")"
  echo -n "noise $(printf %.1f "$(echo "$SIGMA * 1000" | bc -l)") mm, seed $seed: "
  $PY "$CHECK" cutoffs "$TMP/n$seed" 6 1 || fail "residual analysis cutoff"
  run "$TMP/p$seed" "$TMP/noisy$seed.csv" "$S" --cutoff auto-pooled || fail "auto-pooled: exit $?"
  echo "  one cutoff for all coordinates (auto-pooled): $(jq '.filter.cutoff * 100 | round / 100' "$TMP/p$seed/kinematics.json") Hz"
done
echo "PASS"
