#!/usr/bin/python3
"""A synthetic season of results.json documents (the format of `skjump analyze`) for the study tests.

12 athletes x 3 trials (rounds 1-3) with varied take-off postures (epsilon at 0 m from about 108 to
132 deg) and force-production styles (F2/F1 from 1.05 to 1.5). The numbers are plausible, not
physical: they exist to exercise the database and the statistics, whose results the tests recompute
independently with scipy (check_study.py). Deterministic (seeded).

usage: make_season.py OUT_DIR [--athletes 12] [--trials 3] [--seed 7]
writes OUT_DIR/<athlete-index>_r<round>/results.json and OUT_DIR/trials.csv (the competition's
trial table for `skjump db import-trials`: id, athlete, round, distance, speed, mass, date, hill, trial).
"""
import argparse
import json
import math
import os
import random

POSTURE = ["CGx", "CGy", "Vx", "Vy", "V", "beta", "gamma", "alpha", "tau", "kappa", "theta", "epsilon",
           "sigma", "knee", "hip", "thigh", "shank", "foot", "kappa_dot", "tau_dot"]
# the last name has characters an HTML report must escape
NAMES = ["A.H.", "H.M.", "H.S.", "J.N.", "K.F.", "K.S.", "K.Y.", "M.H.", "M.S.", "N.K.", "N.Y.",
         "T.O'<b>&Co"]


def posture(rng, d, eps0, tau0, gamma0, base_v):
    """Section-7 quantities at d m past the edge for an athlete's take-off style."""
    # hip opens during the first metres; a larger hip angle at 0 m opens less later
    eps = eps0 + (150 - eps0) * (1 - math.exp(-d / 1.6)) + rng.gauss(0, 0.6)
    # the leg leans forward; the more open the hip at 0 m, the less it leans (delta_tau vs epsilon_0m, Fig. 20)
    lean = (0.5 + 0.025 * (132 - eps0)) * 6.0
    tau = tau0 - lean * (1 - math.exp(-d / 2.0)) * 2.2 + rng.gauss(0, 0.4)
    kappa = eps - 180 + tau
    gamma = gamma0 + 2.0 * d - 0.15 * d * d + rng.gauss(0, 0.4)
    Vx = base_v * math.cos(math.radians(-2.0 - 0.6 * d))
    Vy = base_v * math.sin(math.radians(-2.0 - 0.6 * d)) + 2.1 - 0.35 * d
    beta = math.degrees(math.atan2(Vy, Vx))
    theta = tau - gamma
    knee = 150 + 5 * d + rng.gauss(0, 1.0)
    hip = eps - 3 + rng.gauss(0, 0.5)
    return {"CGx": d + 0.41 + rng.gauss(0, 0.01), "CGy": 0.72 + 0.05 * d - 0.01 * d * d, "Vx": Vx, "Vy": Vy,
            "V": math.hypot(Vx, Vy), "beta": beta, "gamma": gamma, "alpha": gamma - beta, "tau": tau, "kappa": kappa,
            "theta": theta, "epsilon": eps, "sigma": 180 - eps, "knee": knee, "hip": hip,
            "thigh": tau + 8 + rng.gauss(0, 0.5), "shank": tau - 6 + rng.gauss(0, 0.5), "foot": gamma + 1.0,
            "kappa_dot": 30 - 15 * d + (eps0 - 120) * 2 + rng.gauss(0, 8),
            "tau_dot": -200 + 20 * d + (eps0 - 120) * 2.5 + rng.gauss(0, 8)}


def force_curve(rng, f2_f1):
    t = [float(i) for i in range(0, 101)]
    a1 = 0.6 / f2_f1 ** 0.5
    a2 = a1 * f2_f1
    f = [1.0 + a1 * math.exp(-((x - 28) / 14) ** 2) + a2 * math.exp(-((x - 78) / 13) ** 2) + rng.gauss(0, 0.004)
         for x in t]
    return t, f


def main():
    parser = argparse.ArgumentParser()
    parser.add_argument("out")
    parser.add_argument("--athletes", type=int, default=12)
    parser.add_argument("--trials", type=int, default=3)
    parser.add_argument("--seed", type=int, default=7)
    args = parser.parse_args()
    rng = random.Random(args.seed)
    os.makedirs(args.out, exist_ok=True)
    rows = []
    for a in range(args.athletes):
        name = NAMES[a] if a < len(NAMES) else "Athlete %03d" % a
        frac = a / max(1, args.athletes - 1)
        eps0_mean = 108 + 24 * ((a * 7) % args.athletes) / max(1, args.athletes - 1)
        f2f1_mean = 1.05 + 0.45 * frac
        height = round(1.66 + 0.12 * rng.random(), 3)
        body_mass = round(58 + 8 * rng.random(), 2)
        total_mass = round(body_mass + 10.5, 2)
        for r in range(1, args.trials + 1):
            trial_rng = random.Random(args.seed * 1000 + a * 10 + r)
            eps0 = eps0_mean + trial_rng.gauss(0, 1.5)
            tau0 = 74 + (132 - eps0) * 0.22 + trial_rng.gauss(0, 0.6)
            gamma0 = -9.1 + trial_rng.gauss(0, 0.6)
            f2f1 = max(1.02, f2f1_mean + trial_rng.gauss(0, 0.03))
            fmax1 = 16.9 - 3.0 * (f2f1 - 1.26) + trial_rng.gauss(0, 0.3)
            fmax2 = fmax1 * f2f1
            f_mean = 18.9 + 0.9 * trial_rng.gauss(0, 1)
            speed = 23.4 + trial_rng.gauss(0, 0.15)
            distance = round(80 + 4.0 * (f_mean - 18.9) + 1.5 * (speed - 23.4) / 0.15 * 0.3
                             + 0.12 * (eps0 - 120) + trial_rng.gauss(0, 2.5), 1)
            rows_bd = []
            for d in range(0, 6):
                p = posture(trial_rng, d, eps0 if d == 0 else eps0, tau0, gamma0, speed)
                if d == 0:
                    p["epsilon"] = eps0
                    p["sigma"] = 180 - eps0
                    p["kappa"] = eps0 - 180 + p["tau"]
                rows_bd.append(p)
            for d, p in enumerate(rows_bd):
                p["distance"] = d
                p["t"] = 0.0446 * d
                p["dVx"] = p["Vx"] - rows_bd[0]["Vx"]
                p["dVy"] = p["Vy"] - rows_bd[0]["Vy"]
                p["DCGy"] = p["CGy"] - rows_bd[0]["CGy"]
            takeoff = {k: rows_bd[0][k] for k in POSTURE}
            takeoff["t"] = 0.0
            takeoff["frame"] = 170.25 + trial_rng.random()
            ct, cf = force_curve(trial_rng, f2f1)
            tid = "season/%s/r%d" % (name, r)
            doc = {
                "software_version": "0.1.0",
                "trial": {"id": tid, "file": "trials/%02d_r%d/trial.json" % (a, r),
                          "athlete": {"name": name, "height": height, "body_mass": body_mass, "total_mass": total_mass},
                          "session": {"date": "2024-01-%02d" % (10 + r), "hill": "hakuba_k90",
                                      "conditions": "calm, -3 C"},
                          "round": r},
                "inputs": {"video": {"path": "video.mp4", "sha256": "%064x" % trial_rng.getrandbits(256)},
                           "force": {"path": "force.csv", "sha256": "%064x" % trial_rng.getrandbits(256)},
                           "calibration": {"path": "calib.png", "sha256": "%064x" % trial_rng.getrandbits(256)},
                           "landmarks": None},
                "takeoff_posture": takeoff,
                "photocell_0m": {"t": 0.0, "knee_0m": rows_bd[0]["knee"] + trial_rng.gauss(0, 0.3),
                                 "hip_0m": rows_bd[0]["hip"] + trial_rng.gauss(0, 0.3)},
                "by_distance": rows_bd,
                "delta_kappa": rows_bd[5]["kappa"] - rows_bd[0]["kappa"],
                "delta_tau": rows_bd[5]["tau"] - rows_bd[0]["tau"],
                "force": {"Fmax1": fmax1, "Fmax2": fmax2, "F2_F1": fmax2 / fmax1,
                          "Vmax": 2.1 + trial_rng.gauss(0, 0.15), "DCG_min": -0.02 - 0.03 * (f2f1 - 1.05),
                          "T1": -0.34 + 0.3 * (f2f1 - 1.05), "DCG_0m": 0.05 - 0.04 * (f2f1 - 1.05),
                          "Ts_s": 9.45 + trial_rng.gauss(0, 0.04), "Ts_t": -0.41 + trial_rng.gauss(0, 0.005),
                          "F_mean_6_0": f_mean, "Fz_peak": max(fmax1, fmax2) + 1.0,
                          "I_6_0": 2.37 + 0.25 * (f_mean - 18.9) + trial_rng.gauss(0, 0.05),
                          "speeds": {"v_12_10": speed - 0.3, "v_6_0": speed},
                          "curve": {"normalised_time_pct": ct, "relative_force": cf}},
                "sync": {"offset_ms": trial_rng.gauss(0, 1.0), "offset_frames": 0.0, "flagged": False},
                "calibration": {"points": 4, "rms_px": 0.3, "max_px": 0.5, "rms_mm": 2.0, "max_mm": 3.1,
                                "scale_error_05m_mm": {"x": 33.4, "y": 23.6}},
            }
            doc["sync"]["offset_frames"] = doc["sync"]["offset_ms"] * 0.24
            folder = os.path.join(args.out, "%02d_r%d" % (a, r))
            os.makedirs(folder, exist_ok=True)
            with open(os.path.join(folder, "results.json"), "w") as f:
                json.dump(doc, f, indent=1)
            rows.append((tid, name, r, distance, round(speed, 3), total_mass, doc["trial"]["session"]["date"]))
    with open(os.path.join(args.out, "trials.csv"), "w") as f:
        f.write("id,athlete,round,distance,speed,mass,date,hill\n")
        for tid, name, r, distance, speed, mass, date in rows:
            q = '"%s"' % name.replace('"', '""') if any(c in name for c in ',"') else name
            qt = '"%s"' % tid.replace('"', '""') if any(c in tid for c in ',"') else tid
            f.write("%s,%s,%d,%s,%s,%s,%s,hakuba_k90\n" % (qt, q, r, distance, speed, mass, date))


if __name__ == "__main__":
    main()
