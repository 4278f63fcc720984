#!/usr/bin/env python3
"""A landmark file in pixels from a synthetic trial's truth: `frame,<name>_u,<name>_v` with the
points outside the image left empty (as a digitiser leaves them), for running `skjump analyze`
on known landmarks without tracking.

usage: truth_pixel_landmarks.py TRIAL_DIR OUT.csv [--width 640 --height 480]
"""
import argparse
import csv

parser = argparse.ArgumentParser()
parser.add_argument("trial")
parser.add_argument("out")
parser.add_argument("--width", type=int, default=640)
parser.add_argument("--height", type=int, default=480)
args = parser.parse_args()
rows = list(csv.DictReader(open(f"{args.trial}/truth/frames.csv")))
names = [c[:-2] for c in rows[0] if c.endswith("_u")]
with open(args.out, "w") as f:
    f.write(",".join(["frame"] + [n + e for n in names for e in ("_u", "_v")]) + "\n")
    for r in rows:
        cells = [r["frame"]]
        for n in names:
            u, v = float(r[n + "_u"]), float(r[n + "_v"])
            inside = -0.5 <= u <= args.width - 0.5 and -0.5 <= v <= args.height - 0.5
            cells += [r[n + "_u"], r[n + "_v"]] if inside else ["", ""]
        f.write(",".join(cells) + "\n")
