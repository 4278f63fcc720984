#!/usr/bin/python3
"""skjump analyze's results against a synthetic trial's truth (skjump synth).

Usage: check_results.py RESULTS_DIR TRIAL_JSON TRUTH_DIR

What the trial asks for decides what is checked: with a force file, force.json and results.json's
force part against truth/takeoff.json's method values, the protocol and filters the trial names
(force.protocol, force.cutoff_exp2), and the sync check on the trial's trigger photocell
(force.trigger_photocell); without one, that results.json says the trial is video only and
no force.json is written. The take-off posture always, in results.json and takeoff_posture.csv
(which must agree), within the kinematics issue's bounds of the truth: 1.0 deg for epsilon,
theta, tau, kappa, gamma, 1.5 deg for alpha, knee, hip, 0.05 m/s for Vx, Vy (analyze's default
filter, Winter's residual analysis), 1 cm for the CoG.
"""
import csv
import json
import os
import sys

POSTURE_BOUNDS = [("epsilon", 1.0), ("theta", 1.0), ("tau", 1.0), ("kappa", 1.0), ("gamma", 1.0),
                  ("alpha", 1.5), ("knee", 1.5), ("hip", 1.5), ("Vx", 0.05), ("Vy", 0.05),
                  ("CGx", 0.01), ("CGy", 0.01)]
EXP2_BOUNDS = [("Fmax1", 0.2), ("Fmax2", 0.2), ("F2_F1", 0.01), ("Vmax", 0.03), ("DCG_min", 0.005),
               ("DCG_0m", 0.005), ("T1", 0.005), ("Ts_s", 0.05)]
EXP1_BOUNDS = [("I_6_0", 0.02), ("F_mean_6_0", 0.05), ("Fz_peak", 0.2)]


def main(argv):
    results_dir, trial_path, truth_dir = argv[1:4]
    r = json.load(open(f"{results_dir}/results.json"))
    trial = json.load(open(trial_path))
    truth = json.load(open(f"{truth_dir}/takeoff.json"))
    fails = []

    def check(name, got, want, tol):
        ok = got is not None and abs(got - want) <= tol
        print(f"  {name:10s} got {got if got is None else f'{got:10.4f}'} truth {want:10.4f} "
              f"err {(got - want) if got is not None else float('nan'):+.4f} (tol {tol}) {'ok' if ok else 'FAIL'}")
        if not ok:
            fails.append(name)

    def require(condition, message):
        if not condition:
            fails.append(message)
            print("  FAIL:", message)

    for f in ["results.json", "kinematics.csv", "by_distance.csv", "takeoff_posture.csv", "landmarks.csv", "calib.json"]:
        require(os.path.getsize(f"{results_dir}/{f}") > 0, f"{f} empty")
    print(f"take-off posture ({r['landmark_source']}):")
    p, tp = r["takeoff_posture"], truth["takeoff"]
    require(p is not None, "no take-off posture: " + r.get("takeoff_posture_error", ""))
    if p is not None:
        for k, tol in POSTURE_BOUNDS:
            check(k, p.get(k), tp[k], tol)
        rows = [row for row in csv.DictReader(open(f"{results_dir}/takeoff_posture.csv")) if not row["trial"].startswith("#")]
        require(len(rows) == 1, f"takeoff_posture.csv has {len(rows)} rows")
        # The CSV rounds (angles 0.1 deg, velocities 0.01 m/s, positions mm): within half a step.
        step = {"Vx": 0.01, "Vy": 0.01, "CGx": 0.001, "CGy": 0.001}
        differ = [k for k, _ in POSTURE_BOUNDS if rows and abs(float(rows[0][k]) - p[k]) > step.get(k, 0.1) / 2 + 1e-9]
        require(not differ, f"takeoff_posture.csv differs from results.json in {differ}")
    if "landmarks" in trial:
        require(r["landmark_source"] in ("DeepLabCut", "landmarks file"), "landmark source " + r["landmark_source"])
        require(r["inputs"]["landmarks"]["path"].endswith(os.path.basename(trial["landmarks"])), "landmarks input path")
        require("tracking" not in r, "tracking reported for an imported landmark file")
    else:
        require(r["landmark_source"] == "tracked from seeds", "landmark source " + r["landmark_source"])

    force_file = trial.get("force")
    if force_file:
        fj = json.load(open(f"{results_dir}/force.json"))
        rf = r["force"]
        protocol = {"experiment_1": "exp1", "experiment_2": "exp2", "both": "both"}[force_file.get("protocol", "experiment_2")]
        require(fj["protocol"] == protocol and rf["protocol"] == protocol, f"protocol {fj['protocol']} / {rf['protocol']}, trial asks {protocol}")
        cutoff = force_file.get("cutoff_exp2", 20)
        require(fj["filters"]["exp2_cutoff"] == cutoff and rf["filters"] == fj["filters"], f"filters {fj['filters']} (trial: exp2 {cutoff} Hz)")
        print(f"force ({protocol}, exp2 cutoff {fj['filters']['exp2_cutoff']} Hz):")
        tf = truth["force"]["method"]
        bounds = (EXP2_BOUNDS if protocol in ("exp2", "both") else []) + (EXP1_BOUNDS if protocol in ("exp1", "both") else [])
        for k, tol in bounds:
            check(k, fj.get(k), tf[k], tol)
            require(rf.get(k) == fj.get(k), f"results.json force.{k} differs from force.json")
        if protocol == "exp2":
            require("I_6_0" not in fj, "experiment 1 metrics written though the trial asks for experiment 2 only")
        trigger = "pc%g" % force_file.get("trigger_photocell", 12)
        s = r["sync"]
        require(s is not None, "no sync check: " + r.get("sync_error", ""))
        if s:
            print(f"sync: trigger {s['trigger_photocell']}, video vs 0 m photocell {s['offset_ms']:+.3f} ms ({s['offset_frames']:+.3f} frames)")
            require(s["trigger_photocell"] == trigger, f"trigger photocell {s['trigger_photocell']}, trial names {trigger}")
            require(not s["flagged"] and abs(s["offset_frames"]) <= 1.0, "sync flagged")
            require("sync" in fj and fj["sync"]["flagged"] is False, "force.json lacks the sync check")
        require(r["video_only"] is False, "video_only true with a force file")
    else:
        require(not os.path.exists(f"{results_dir}/force.json"), "force.json written for a video-only trial")
        require(not os.path.exists(f"{results_dir}/force_curve.csv"), "force_curve.csv written for a video-only trial")
        require(r["force"] is None and r["video_only"] is True, "results.json does not say the trial is video only")
        require("video only" in r.get("force_error", ""), "no reason for the missing force part")
        require(r["sync"] is None and "video only" in r.get("sync_error", ""), "no reason for the missing sync check")
        require(r["inputs"]["force"] is None, "inputs.force not null")
        if p is not None:
            check("t (video)", p["t"], 0.0, 1e-9)  # t = 0 at the video's take-off
        print("video only: force null, sync null, reasons given")
    require(len(r["inputs"]["video"]["sha256"]) == 64, "video checksum")
    if fails:
        print("FAILED:", fails)
        return 1
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))
