#!/usr/bin/env bash
# skjump force against `skjump synth` truth (truth/takeoff.json): the study's metrics within the
# issue's bounds of the method's noise-free values, photocells within one sample, the same at
# 1000 Hz, an untold 7 ms trigger latency flagged and estimated, the study's ranges (Table 5),
# and bad input (exit 2, nothing written). Usage: force_synth_test.sh /path/to/skjump
set -u
SKJUMP=$(realpath "$1")
PY=/usr/bin/python3
TMP=$(mktemp -d)
trap 'rm -rf "$TMP"' EXIT
cd "$TMP"
failures=0
fail() { echo "FAIL: $*"; failures=$((failures + 1)); }

"$SKJUMP" synth --out default > /dev/null 2> synth.err || { cat synth.err; echo "FAIL: skjump synth"; exit 1; }
"$SKJUMP" synth --out k1000 --force-rate 1000 --trigger-latency 0.007 --width 320 --height 240 > /dev/null 2> synth.err \
  || { cat synth.err; echo "FAIL: skjump synth --force-rate 1000"; exit 1; }

# check_metrics TRIAL_DIR: the analysis against truth/takeoff.json.
check_metrics() {
  local dir=$1
  "$SKJUMP" force --trial "$dir/trial.json" --json --out "$dir/force.json" --curve "$dir/force_curve.csv" > /dev/null 2> err.txt \
    || { fail "$dir: skjump force exit $?"; cat err.txt; return; }
  $PY - "$dir" <<'EOF' || fail "$dir: metrics against the truth"
import json, sys
d = sys.argv[1]
out = json.load(open(d + "/force.json"))
truth = json.load(open(d + "/truth/takeoff.json"))["force"]
method, physical = truth["method"], truth["physical"]
bounds = {"Fmax1": 0.2, "Fmax2": 0.2, "F2_F1": 0.01, "Vmax": 0.03, "DCG_min": 0.005, "DCG_0m": 0.005,
          "T1": 0.005, "Ts_s": 0.05, "I_6_0": 0.02}
bad = []
print("%s (%g Hz): metric, analysis, method truth, error, physical truth" % (d, truth["sample_rate"]))
for k in method:
    err = out[k] - method[k]
    flag = " <-- over %g" % bounds[k] if k in bounds and abs(err) > bounds[k] else ""
    if flag: bad.append(k)
    print("  %-10s %10.5f %10.5f %+10.5f %10.5f%s" % (k, out[k], method[k], err, physical.get(k, float("nan")), flag))
sample = 1.0 / truth["sample_rate"]
for name, t in truth["photocells"].items():
    err = out["photocells"][name] - t
    print("  %-10s %+.2e s (%.3f samples)" % (name, err, err / sample))
    if abs(err) > sample: bad.append(name)
rec_err = out["recorder_time_of_pc0"] - truth["recorder_time_of_pc0"]
if abs(rec_err) > sample: bad.append("recorder_time_of_pc0")
# The study's ranges (Table 5 and section 3.3).
ranges = {"Fmax1": (16, 18.2), "Fmax2": (19.7, 24), "Vmax": (2.1, 2.4), "T1": (-0.34, -0.18)}
for k, (lo, hi) in ranges.items():
    if not lo <= out[k] <= hi:
        bad.append(k + " outside the study's range")
# The normalised take-off time: 0 % on the loading ramp (next to Ts), 100 % at the unloading.
print("  take-off time: 0 %% at %.4f s, 100 %% at %.4f s" % (out["takeoff_start_t"], out["takeoff_end_t"]))
if abs(out["takeoff_start_t"] - out["Ts_t"]) > 0.01 or not -0.1 < out["takeoff_end_t"] < 0.03:
    bad.append("normalised take-off time")
if bad: print("  failed:", bad)
sys.exit(1 if bad else 0)
EOF
}
check_metrics default
check_metrics k1000

# The 7 ms latency set in synth, not told to the analysis: flagged, and estimated within 1 ms.
frame=$($PY -c "import json; print(json.load(open('k1000/truth/takeoff.json'))['takeoff']['frame'])")
"$SKJUMP" force --trial k1000/trial.json --video-takeoff-frame "$frame" --latency 0 --estimate-latency --json > sync.json 2> err.txt \
  || fail "sync check exit $?"
$PY - <<'EOF' || fail "untold latency flagged and estimated"
import json, sys
s = json.load(open("sync.json"))["sync"]
true_latency = json.load(open("k1000/truth/takeoff.json"))["sync"]["latency"]
print("sync, latency not told: disagreement %.3f ms (%.3f frames), flagged %s; estimate %.3f ms (truth %.3f ms)" % (
    s["disagreement_ms"], s["disagreement_frames"], s["flagged"], 1e3 * s["latency_estimate"], 1e3 * true_latency))
sys.exit(0 if s["flagged"] and abs(s["latency_estimate"] - 0.007) <= 0.001 else 1)
EOF
grep -q "disagrees" err.txt || fail "the flagged sync is reported on stderr"
# Told (the trial's own trigger_latency): agrees within a frame.
"$SKJUMP" force --trial k1000/trial.json --video-takeoff-frame "$frame" --json > sync_told.json 2> err.txt || fail "told sync exit $?"
$PY -c "
import json, sys
s = json.load(open('sync_told.json'))['sync']
print('sync, latency told (%.1f ms): disagreement %.3f ms' % (1e3 * s['latency'], s['disagreement_ms']))
sys.exit(0 if not s['flagged'] and abs(s['disagreement_ms']) < 1.0 else 1)" || fail "told latency not flagged"

# Bad input on the synthetic recording: exit 2, a clear message, nothing written.
bad_input() {  # bad_input DESCRIPTION PATTERN TRIAL_JSON
  local what=$1 pattern=$2 trial=$3
  rm -f bad.json
  "$SKJUMP" force --trial "$trial" --out bad.json > /dev/null 2> err.txt
  local got=$?
  [ "$got" = 2 ] || fail "$what: exit $got, expected 2"
  grep -qi -- "$pattern" err.txt || { fail "$what: message lacks '$pattern'"; head -3 err.txt; }
  [ ! -e bad.json ] || fail "$what: an output was written"
  echo "  $what: $(head -1 err.txt)"
}
mkdir bad
for f in default/*; do ln -s "../$f" "bad/$(basename "$f")"; done  # video, calibration, truth: as they are
rm bad/trial.json bad/force.csv
cp default/trial.json bad/trial.json
awk -F, 'BEGIN{OFS=","} NR>1{$6="4.99"} {print}' default/force.csv > bad/force.csv
bad_input "0 m photocell never switches" "never switches" bad/trial.json
awk -F, 'BEGIN{OFS=","} NR>1{$2=$2/200} {print}' default/force.csv > bad/force.csv
$PY -c "
import json; t = json.load(open('default/trial.json')); t['force']['units'] = {'Fa': 'V'}
json.dump(t, open('bad/trial.json', 'w'))"
bad_input "force in volts without a factor" "no calibration factor" bad/trial.json
$PY -c "
import json; t = json.load(open('default/trial.json')); t['force']['units'] = {'Fa': 'V'}; t['force']['factors'] = {'Fa': 200.0}
json.dump(t, open('bad/trial.json', 'w'))"
"$SKJUMP" force --trial bad/trial.json --json > volts.json 2> err.txt || fail "volts with their factor: exit $?"
$PY -c "
import json, sys; a = json.load(open('volts.json')); b = json.load(open('default/force.json'))
sys.exit(0 if abs(a['Vmax'] - b['Vmax']) < 1e-6 else 1)" || fail "volts x factor gives the same Vmax"
cp default/force.csv bad/force.csv
$PY -c "
import json; t = json.load(open('default/trial.json')); t['force']['sample_rate'] = 1000
json.dump(t, open('bad/trial.json', 'w'))"
bad_input "sample rate disagreeing with trial.json" "force.sample_rate" bad/trial.json
cp default/trial.json bad/trial.json
head -c $(( $(wc -c < default/force.csv) - 25 )) default/force.csv > bad/force.csv
bad_input "truncated last line" "truncated" bad/trial.json

if [ "$failures" != 0 ]; then echo "$failures failure(s)"; exit 1; fi
echo "force_synth_test: all passed"
