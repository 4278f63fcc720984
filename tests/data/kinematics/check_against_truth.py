#!/usr/bin/python3
"""Compares skjump kinematics outputs with `skjump synth` truth (tests/kinematics_synth_test.sh).

    check_against_truth.py truth KIN_DIR TRUTH_DIR      bounds of the issue on truth landmarks, no filter
    check_against_truth.py bias KIN_DIR TRUTH_DIR       prints how far the filter moves the take-off posture
    check_against_truth.py same KIN_A KIN_B TOL         take-off postures of two runs agree within TOL deg
    check_against_truth.py noisy FRAMES OUT SIGMA SEED  truth world landmarks plus Gaussian noise (m)
    check_against_truth.py cutoffs KIN_DIR TARGET TOL   the residual analysis' median cutoff within TOL Hz
    check_against_truth.py tracked KIN_DIR TRUTH_DIR [--report]
                                                        take-off posture and the by-distance rows 0..5 m of
                                                        tracked landmarks within the issue's bounds (1.0 deg
                                                        epsilon, theta, tau, kappa, gamma; 1.5 deg alpha,
                                                        knee, hip; 0.05 m/s Vx, Vy); --report only prints
"""
import csv
import json
import random
import sys

ANGLES = ["beta", "gamma", "alpha", "tau", "kappa", "theta", "epsilon", "sigma", "knee", "hip", "thigh", "shank",
          "foot"]
POSTURE = ["tau", "kappa", "epsilon", "theta", "gamma", "alpha", "knee", "hip", "beta"]


def wrap(a):
    return (a + 180.0) % 360.0 - 180.0


def load(kin_dir, truth_dir):
    k = json.load(open(kin_dir + "/kinematics.json"))
    t = json.load(open(truth_dir + "/takeoff.json"))
    kf = list(csv.DictReader(open(kin_dir + "/kinematics.csv")))
    tf = list(csv.DictReader(open(truth_dir + "/frames.csv")))
    return k, t, kf, tf


def truth(kin_dir, truth_dir):
    k, t, kf, tf = load(kin_dir, truth_dir)
    assert len(kf) == len(tf), (len(kf), len(tf))
    worst = {"angle": 0.0, "cog_mm": 0.0, "v": 0.0, "v_end": 0.0}
    where = {}
    n = len(tf)
    for i, (a, b) in enumerate(zip(kf, tf)):
        for q in ANGLES:
            d = abs(wrap(float(a[q]) - float(b[q])))
            if d > worst["angle"]:
                worst["angle"], where["angle"] = d, (q, b["frame"])
        for q in ("CGx", "CGy"):
            worst["cog_mm"] = max(worst["cog_mm"], 1000 * abs(float(a[q]) - float(b[q])))
        for q in ("Vx", "Vy"):
            d = abs(float(a[q]) - float(b[q]))
            key = "v_end" if i < 2 or i >= n - 2 else "v"
            if d > worst[key]:
                worst[key], where[key] = d, (q, b["frame"])
    tk, tt = k["takeoff"], t["takeoff"]
    dt_ms = 1000 * abs(tk["t"] - tt["t"])
    post = max(abs(wrap(tk[q] - tt[q])) for q in ANGLES)
    dist = 0.0
    for a, b in zip(k["by_distance"], t["by_distance"]):
        assert a["distance"] == b["distance"]
        dist = max([dist] + [abs(wrap(a[q] - b[q])) for q in ANGLES])
        for q in ("Vx", "Vy", "dVx", "dVy"):
            assert abs(a[q] - b[q]) < 0.02, (a["distance"], q, a[q], b[q])
        assert abs(a["DCGy"] - b["DCGy"]) < 0.001, (a["distance"], a["DCGy"], b["DCGy"])
    pc = max(abs(k["photocell_0m"][q] - t["photocell_0m"][q]) for q in ("knee_0m", "hip_0m"))
    deltas = max(abs(k[q] - t[q]) for q in ("delta_kappa", "delta_tau"))
    print("truth, no filter: worst angle %.4f deg %s, CoG %.4f mm, Vx/Vy %.4f m/s %s (%.4f m/s in the 2 end frames), "
          "take-off %.4f ms, take-off posture %.4f deg, by-distance %.4f deg, knee_0m/hip_0m %.4f deg, "
          "delta_kappa/tau %.4f deg" % (worst["angle"], where.get("angle"), worst["cog_mm"], worst["v"], where.get("v"),
                                         worst["v_end"], dt_ms, post, dist, pc, deltas))
    assert worst["angle"] < 0.05, worst
    assert worst["cog_mm"] < 1.0, worst
    assert worst["v"] < 0.02, worst
    assert dt_ms < 0.5, dt_ms
    assert post < 0.05 and dist < 0.05 and pc < 0.05 and deltas < 0.05, (post, dist, pc, deltas)


def bias(kin_dir, truth_dir):
    k, t, _, _ = load(kin_dir, truth_dir)
    tk, tt = k["takeoff"], t["takeoff"]
    parts = ["%s %+.2f" % (q, wrap(tk[q] - tt[q])) for q in POSTURE]
    parts += ["%s %+.3f m/s" % (q, tk[q] - tt[q]) for q in ("Vx", "Vy")]
    parts += ["t %+.3f ms" % (1000 * (tk["t"] - tt["t"]))]
    five = [a for a in k["by_distance"] if a["distance"] == 5]
    five_t = [b for b in t["by_distance"] if b["distance"] == 5]
    if five and five_t and "epsilon" in five[0]:
        parts += ["at 5 m: epsilon %+.2f theta %+.2f alpha %+.2f deg, dVx %+.3f dVy %+.3f m/s" % (
            five[0]["epsilon"] - five_t[0]["epsilon"], five[0]["theta"] - five_t[0]["theta"],
            five[0]["alpha"] - five_t[0]["alpha"], five[0]["dVx"] - five_t[0]["dVx"], five[0]["dVy"] - five_t[0]["dVy"])]
    split = k["filter"].get("split_at_takeoff_frame")
    print("filter bias at take-off (%s%s): %s" % (k["filter"]["mode"] + (" %g Hz" % k["filter"]["cutoff"]
                                                                         if "cutoff" in k["filter"] else ""),
                                                  ", split at frame %d" % split if split is not None else "",
                                                  ", ".join(parts)))


def same(a_dir, b_dir, tol):
    a = json.load(open(a_dir + "/kinematics.json"))["takeoff"]
    b = json.load(open(b_dir + "/kinematics.json"))["takeoff"]
    worst = max(abs(wrap(a[q] - b[q])) for q in ANGLES)
    print("take-off posture change: %.4f deg (bound %s)" % (worst, tol))
    assert worst < float(tol), worst


def noisy(src, dst, sigma, seed):
    rng = random.Random(int(seed))
    rows = list(csv.reader(open(src)))
    cols = [i for i, c in enumerate(rows[0]) if c.endswith("_x") or c.endswith("_y")]
    with open(dst, "w") as f:
        f.write(",".join(["frame"] + [rows[0][i] for i in cols]) + "\n")
        for r in rows[1:]:
            f.write(",".join([r[0]] + [repr(float(r[i]) + rng.gauss(0, float(sigma))) for i in cols]) + "\n")


def cutoffs(kin_dir, target, tol):
    f = json.load(open(kin_dir + "/kinematics.json"))["filter"]
    per = {c: v["cutoff"] for c, v in f["coordinates"].items()}
    print("residual analysis: median %.2f Hz; per coordinate %s" % (
        f["median_cutoff"], ", ".join("%s %.1f" % kv for kv in per.items())))
    assert abs(f["median_cutoff"] - float(target)) <= float(tol), f["median_cutoff"]


TRACKED_BOUNDS = {"epsilon": 1.0, "theta": 1.0, "tau": 1.0, "kappa": 1.0, "gamma": 1.0, "alpha": 1.5, "knee": 1.5,
                  "hip": 1.5, "Vx": 0.05, "Vy": 0.05}


def tracked(kin_dir, truth_dir, mode="--check"):
    k, t, _, _ = load(kin_dir, truth_dir)
    rows = [("take-off", k["takeoff"], t["takeoff"])]
    truth_rows = {b["distance"]: b for b in t["by_distance"]}
    # A view ending 5 m after the edge (the study's wording, thesis 4.2.2): the ski tip leaves it when the ankle is at about 3.3 m,
    # so rows past 3 m carry a problem instead of numbers; rows 0..3 m must be there.
    measured = [a for a in k["by_distance"] if not a.get("problem")]
    rows += [("%d m" % a["distance"], a, truth_rows[a["distance"]]) for a in measured]
    assert {a["distance"] for a in measured} >= {0, 1, 2, 3}, "a by-distance row 0..3 m is missing: %s" % [
        (a["distance"], a.get("problem")) for a in k["by_distance"]]
    worst = {q: 0.0 for q in TRACKED_BOUNDS}
    failures = []
    for label, a, b in rows:
        for q, bound in TRACKED_BOUNDS.items():
            d = a[q] - b[q] if q in ("Vx", "Vy") else wrap(a[q] - b[q])
            worst[q] = max(worst[q], abs(d))
            if abs(d) > bound:
                failures.append("%s %s %+.3f (bound %g)" % (label, q, d, bound))
    print("worst over take-off and %s m (%s): %s" % (
        ",".join(str(a["distance"]) for a in measured), k["filter"]["mode"], ", ".join("%s %.2f" % kv for kv in worst.items())))
    if mode != "--report":
        assert not failures, "; ".join(failures)


if __name__ == "__main__":
    {"truth": truth, "bias": bias, "same": same, "noisy": noisy, "cutoffs": cutoffs,
     "tracked": tracked}[sys.argv[1]](*sys.argv[2:])
