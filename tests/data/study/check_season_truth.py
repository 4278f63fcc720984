#!/usr/bin/python3
"""A `skjump study` of a synthetic season against the season's truth (season.json of `skjump synth --season`).

usage: check_season_truth.py SEASON.json STUDY_DIR --relation on|off

on:  r(epsilon_0m, delta_tau) and r(epsilon_0m, delta_kappa) over the athletes' means within 0.1 of
     the truth's, the slopes within 15 %, the median split the truth's, the per-metre group means
     within 1 deg (angles) and 0.05 m/s (velocities) of the truth's.
off: both |r| < 0.3 (the pipeline does not invent the finding).
"""
import argparse
import csv
import json
import sys

ANGLES = ["epsilon", "theta", "alpha", "gamma", "beta", "tau", "kappa"]
VELOCITIES = ["Vx", "Vy", "V"]


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("season")
    ap.add_argument("study")
    ap.add_argument("--relation", choices=["on", "off"], required=True)
    args = ap.parse_args()
    truth = json.load(open(args.season))["truth"]
    lines = {(r["x"], r["y"]): r for r in csv.DictReader(open(args.study + "/regressions.csv")) if r["unit"] == "athletes"}
    failures = []
    for y in ["delta_tau", "delta_kappa"]:
        ours, exact = lines[("epsilon_0m", y)], truth["epsilon_0m_vs_" + y]
        r, slope = float(ours["r"]), float(ours["slope"])
        print(f"{y}: r {r:+.3f} (truth {exact['r']:+.3f}), slope {slope:+.3f} deg/deg (truth {exact['slope']:+.3f}), "
              f"n {ours['n']}")
        if args.relation == "on":
            if abs(r - exact["r"]) > 0.1:
                failures.append(f"{y} r {r:.3f} vs truth {exact['r']:.3f}")
            if abs(slope - exact["slope"]) > 0.15 * abs(exact["slope"]):
                failures.append(f"{y} slope {slope:.3f} vs truth {exact['slope']:.3f}")
        elif abs(r) >= 0.3:
            failures.append(f"{y}: |r| {abs(r):.3f} >= 0.3 with the relation off")
    if args.relation == "on":
        split = {r["athlete"]: r["group"] for r in csv.DictReader(open(args.study + "/split_groups.csv"))}
        expected = {a["name"]: a["split_group"] for a in truth["athletes"]}
        if split != expected:
            failures.append(f"median split {split} differs from the truth's {expected}")
        worst = {"angle": (0, ""), "velocity": (0, "")}
        for row in csv.DictReader(open(args.study + "/split_comparison.csv")):
            q = row["quantity"]
            if row["distance"] == "" or q not in ANGLES + VELOCITIES:
                continue
            name = f"{q}_{int(float(row['distance']))}m"
            kind, bound = ("angle", 1.0) if q in ANGLES else ("velocity", 0.05)
            for column, group in [("mean_a", "Hip_Large"), ("mean_b", "Hip_Small")]:
                error = float(row[column]) - truth["split_groups"][group][name]["mean"]
                if abs(error) > worst[kind][0]:
                    worst[kind] = (abs(error), f"{group} {name}")
                if abs(error) > bound:
                    failures.append(f"{group} {name}: {float(row[column]):.3f} vs truth "
                                    f"{truth['split_groups'][group][name]['mean']:.3f}")
        print("per-metre group means: worst angle %.3f deg (%s), velocity %.4f m/s (%s)"
              % (worst["angle"] + worst["velocity"]))
    if failures:
        print("FAILED:", "; ".join(failures))
        sys.exit(1)


if __name__ == "__main__":
    main()
