#!/usr/bin/env bash
# skjump force on the committed reference recordings (tests/data/sync, made by
# make_force_reference.py): outputs, options, the sync check, and bad input (exit 2, nothing
# written). Usage: force_cli_test.sh /path/to/skjump
set -u
SKJUMP=$(realpath "$1")
SRC=${SKJUMP_SOURCE_DIR:-$(cd "$(dirname "$0")/.." && pwd)}
DATA="$SRC/tests/data/sync"
PY=/usr/bin/python3
TMP=$(mktemp -d)
trap 'rm -rf "$TMP"' EXIT
cd "$TMP"
failures=0
fail() { echo "FAIL: $*"; failures=$((failures + 1)); }

# expect_exit CODE DESCRIPTION -- command...
expect_exit() {
  local want=$1 what=$2; shift 3
  "$@" > out.txt 2> err.txt
  local got=$?
  if [ "$got" != "$want" ]; then fail "$what: exit $got, expected $want"; sed 's/^/    /' err.txt | head -5; fi
}

cp "$DATA/force_2000_noisy.csv" force.csv
# The study's athlete: thesis Table 6 equipment (10.5 kg), 72.1 kg as weighed.
TABLE6="$SRC/data/equipment/thesis_table6.json"
cat > trial.json <<EOF
{"athlete": {"name": "reference", "height": 1.75, "body_mass": 61.6, "total_mass": 72.1, "equipment": "$TABLE6"},
 "hill": "hakuba_k90_takeoff", "fps": 240, "trigger_latency": 0.0,
 "force": {"file": "force.csv", "sample_rate": 2000}}
EOF
echo "{\"name\": \"reference\", \"height\": 1.75, \"body_mass\": 61.6, \"total_mass\": 72.1, \"equipment\": \"$TABLE6\"}" > athlete.json

expect_exit 0 "help" -- "$SKJUMP" force --help
grep -q -- "--video-takeoff-frame" out.txt || fail "help lists --video-takeoff-frame"

# The trial's force file, JSON on stdout, force.json and the curve written.
expect_exit 0 "analysis from a trial" -- "$SKJUMP" force --trial trial.json --json --out force.json --curve curve.csv
[ -s force.json ] || fail "force.json written"
cmp -s out.txt force.json || fail "--json prints what --out writes"
head -1 curve.csv | grep -q '^t,t_recorder,s,speed,Fa,Fa_filtered,F,F_rel,centrifugal,v,DCG,takeoff_pct$' || fail "curve header"
[ "$(wc -l < curve.csv)" = 3001 ] || fail "curve has one row per sample"
$PY - "$DATA/reference.json" force.json <<'EOF' || fail "metrics against the reference method"
import json, sys
ref = json.load(open(sys.argv[1]))["2000"]["method"]
out = json.load(open(sys.argv[2]))
bounds = {"Fmax1": 0.2, "Fmax2": 0.2, "F2_F1": 0.01, "Vmax": 0.03, "DCG_min": 0.005, "DCG_0m": 0.005,
          "T1": 0.005, "Ts_s": 0.05, "I_6_0": 0.02, "F_mean_6_0": 0.2}
bad = [k for k, b in bounds.items() if abs(out[k] - ref[k]) > b]
for k in bounds:
    print("  %-10s %10.5f  reference %10.5f  error %+.5f" % (k, out[k], ref[k], out[k] - ref[k]))
for name, t in ref["photocells"].items():
    if abs(out["photocells"][name] - t) > 0.0005: bad.append(name)
sys.exit(1 if bad else 0)
EOF

# The same with --athlete / --hill and the table output.
expect_exit 0 "analysis with --athlete" -- "$SKJUMP" force force.csv --athlete athlete.json --hill hakuba_k90_takeoff
grep -q "Fmax1" out.txt && grep -q "F_mean_6_0" out.txt && grep -q "v_10_6" out.txt || fail "table lists the metrics"
expect_exit 0 "one protocol" -- "$SKJUMP" force force.csv --athlete athlete.json --protocol exp1 --json
$PY -c "import json,sys; d=json.load(open('out.txt')); sys.exit(0 if 'I_6_0' in d and 'Fmax1' not in d else 1)" || fail "--protocol exp1 gives experiment 1 only"

# No overwrite without --force; with it, replaced.
echo keep > existing.json
expect_exit 2 "existing output" -- "$SKJUMP" force --trial trial.json --out existing.json
[ "$(cat existing.json)" = keep ] || fail "existing output untouched"
expect_exit 0 "--force overwrites" -- "$SKJUMP" force --trial trial.json --out existing.json --force
grep -q Fmax1 existing.json || fail "overwritten with --force"

# Sync check: a video whose frame 0 came 7 ms after the trigger, analysed with latency 0.
frame=$($PY -c "import json; r=json.load(open('$DATA/reference.json')); print((0.0 - r['2000']['method']['photocells']['pc12'] - 0.007) * 240)")
expect_exit 0 "sync check" -- "$SKJUMP" force --trial trial.json --video-takeoff-frame "$frame" --latency 0 --estimate-latency --json
$PY - <<'EOF' || fail "untold latency flagged and estimated"
import json, sys
s = json.load(open("out.txt"))["sync"]
print("  disagreement %.3f ms (%.3f frames), flagged %s, latency estimate %.3f ms" % (
    s["disagreement_ms"], s["disagreement_frames"], s["flagged"], 1e3 * s["latency_estimate"]))
sys.exit(0 if s["flagged"] and abs(s["latency_estimate"] - 0.007) < 0.001 else 1)
EOF
grep -q "disagrees" err.txt || fail "sync warning on stderr"
expect_exit 0 "sync check with the right latency" -- "$SKJUMP" force --trial trial.json --video-takeoff-frame "$frame" --latency 0.007 --json
$PY -c "import json,sys; s=json.load(open('out.txt'))['sync']; sys.exit(0 if not s['flagged'] and abs(s['disagreement_ms']) < 0.5 else 1)" || fail "told latency not flagged"
expect_exit 2 "--estimate-latency without a frame" -- "$SKJUMP" force --trial trial.json --estimate-latency

# Columns mapped, a force in volts with its factor.
$PY - <<'EOF'
rows = open("force.csv").read().splitlines()
out = ["time,Fz_V,cell12,cell10,cell6,cell0"]
for r in rows[1:]:
    c = r.split(",")
    out.append(",".join([c[0], repr(float(c[1]) / 250.0)] + c[2:]))
open("volts.csv", "w").write("\n".join(out) + "\n")
EOF
map="--column t=time --column Fa=Fz_V --column pc12=cell12 --column pc10=cell10 --column pc6=cell6 --column pc0=cell0"
expect_exit 0 "volts with a factor" -- "$SKJUMP" force volts.csv --athlete athlete.json $map --unit Fa=V --factor Fa=250 --json --out volts.json
$PY -c "import json,sys; a=json.load(open('volts.json')); b=json.load(open('force.json')); sys.exit(0 if abs(a['Vmax']-b['Vmax'])<1e-6 and abs(a['Fmax2']-b['Fmax2'])<1e-6 else 1)" || fail "volts x factor = newtons"

# Bad input: exit 2, a message naming the problem, nothing written.
bad_input() {  # bad_input DESCRIPTION PATTERN -- command...
  local what=$1 pattern=$2; shift 2
  rm -f bad.json
  expect_exit 2 "$what" "$@" --out bad.json
  grep -qi -- "$pattern" err.txt || { fail "$what: message lacks '$pattern'"; sed 's/^/    /' err.txt | head -3; }
  [ ! -e bad.json ] || fail "$what: an output was written"
}
awk -F, 'BEGIN{OFS=","} NR>1{$6="4.98"} {print}' force.csv > no_pc0.csv
bad_input "0 m photocell never switching" "never switches" -- "$SKJUMP" force no_pc0.csv --athlete athlete.json
bad_input "volts without a factor" "no calibration factor" -- "$SKJUMP" force volts.csv --athlete athlete.json $map --unit Fa=V
bad_input "volts not declared" "volts" -- "$SKJUMP" force volts.csv --athlete athlete.json $map
sed 's/"sample_rate": 2000/"sample_rate": 1000/' trial.json > trial_1000.json
bad_input "sample-rate mismatch" "sample_rate" -- "$SKJUMP" force --trial trial_1000.json
head -c $(( $(wc -c < force.csv) - 9 )) force.csv > truncated.csv
bad_input "truncated last line" "truncated" -- "$SKJUMP" force truncated.csv --athlete athlete.json
bad_input "no athlete" "athlete" -- "$SKJUMP" force force.csv
bad_input "unknown protocol" "protocol" -- "$SKJUMP" force force.csv --athlete athlete.json --protocol exp3
bad_input "cutoff above Nyquist" "cutoff" -- "$SKJUMP" force force.csv --athlete athlete.json --cutoff-exp2 1500
bad_input "unknown unit" "unknown force unit" -- "$SKJUMP" force force.csv --athlete athlete.json --unit Fa=lbf

if [ "$failures" != 0 ]; then echo "$failures failure(s)"; exit 1; fi
echo "force_cli_test: all passed"
