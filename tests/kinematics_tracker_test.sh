#!/usr/bin/env bash
# skjump kinematics through the tracker on default synthetic videos (markers on) for the three
# postures: take-off posture and by-distance rows within the issue's bounds of the truth (1.0 deg
# epsilon, theta, tau, kappa, gamma; 1.5 deg alpha, knee, hip; 0.05 m/s Vx, Vy) with Winter's
# residual analysis (--cutoff auto), also split at the take-off (--split-at-takeoff, as analyze
# filters by default); the study's fixed 6 Hz filter is run too and its errors
# reported (its own bias at the abrupt take-off exceeds these bounds: tests/kinematics_synth_test.sh).
# Extra synth options (e.g. --barrier off) can be given after the skjump path.
set -u
SKJUMP="$1"; shift
SRC="${SKJUMP_SOURCE_DIR:-$(cd "$(dirname "$0")/.." && pwd)}"
PY=/usr/bin/python3
CHECK="$SRC/tests/data/kinematics/check_against_truth.py"
TMP=$(mktemp -d)
trap 'rm -rf "$TMP"' EXIT
fail() { echo "FAIL: $*"; exit 1; }

for posture in hip_large hip_small mh; do
  S="$TMP/$posture"
  "$SKJUMP" synth --out "$S" --posture "$posture" "$@" > /dev/null 2>&1 || fail "synth --posture $posture"
  "$SKJUMP" calibrate --trial "$S/trial.json" --out "$S/calib.json" > /dev/null 2> "$TMP/err" || fail "calibrate: $(cat "$TMP/err")"
  "$SKJUMP" track "$S/video.mp4" --seeds "$S/seeds.csv" --out "$S/landmarks.csv" > /dev/null 2> "$TMP/err" \
    || fail "track: $(cat "$TMP/err")"
  t0=$(jq '.sync.frame0_time' "$S/truth/takeoff.json")
  # auto: residual analysis; split: the same with the in-run and the flight apart (analyze's
  # default); 6: the study's filter.
  for variant in auto split 6; do
    options=(--cutoff "${variant/split/auto}")
    [ "$variant" = split ] && options+=(--split-at-takeoff)
    mkdir -p "$S/k_$variant"
    "$SKJUMP" kinematics "$S/landmarks.csv" --calib "$S/calib.json" --athlete "$S/trial.json" --t0 "$t0" \
      --photocell-time 0 "${options[@]}" --out "$S/k_$variant/kinematics.csv" > /dev/null 2> "$TMP/err" \
      || fail "$posture ${options[*]}: $(cat "$TMP/err")"
  done
  echo -n "$posture, tracked, 6 Hz: "
  $PY "$CHECK" tracked "$S/k_6" "$S/truth" --report
  echo -n "$posture, tracked, residual analysis: "
  $PY "$CHECK" tracked "$S/k_auto" "$S/truth" || fail "$posture: tracked posture outside the bounds"
  echo -n "$posture, tracked, residual analysis split at the take-off: "
  $PY "$CHECK" tracked "$S/k_split" "$S/truth" || fail "$posture: tracked posture outside the bounds (split)"
done
echo "PASS"
