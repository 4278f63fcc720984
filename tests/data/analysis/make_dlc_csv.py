#!/usr/bin/python3
"""DeepLabCut-style CSV of a synthetic trial's landmarks, made from its truth pixels.

Usage: make_dlc_csv.py TRUTH_FRAMES_CSV OUT_CSV [--noise PX] [--seed N] [--size WxH]

Writes the three header rows of a single-animal DeepLabCut export (scorer, bodyparts, coords)
and one row per frame: the frame index, then x, y, likelihood per body part. The body parts are
named as a DeepLabCut project would name them (r_shoulder, ..., not skjump's names), so the
trial needs its "landmark_names" map. Pixels get Gaussian noise of --noise px (a network's
jitter); hidden points get likelihood 0.05, visible ones 0.98; points outside the --size image
(default 640x480: the athlete entering the picture) are left empty, as DeepLabCut's exports
leave undetected points (NaN).
"""
import csv
import sys

import numpy as np

NAMES = ["shoulder", "hip", "knee", "ankle", "toe", "ski_tip", "ski_tail"]
DLC_NAMES = {n: "r_" + n for n in NAMES}


def main(argv):
    args = list(argv[1:])
    noise, seed = 0.3, 7
    if "--noise" in args:
        i = args.index("--noise"); noise = float(args[i + 1]); del args[i:i + 2]
    if "--seed" in args:
        i = args.index("--seed"); seed = int(args[i + 1]); del args[i:i + 2]
    width, height = 640, 480
    if "--size" in args:
        i = args.index("--size"); width, height = map(int, args[i + 1].split("x")); del args[i:i + 2]
    if len(args) != 2:
        sys.exit(__doc__)
    truth, out = args
    rng = np.random.default_rng(seed)
    with open(truth, newline="") as f:
        rows = list(csv.DictReader(f))
    with open(out, "w", newline="") as f:
        w = csv.writer(f)
        w.writerow(["scorer"] + ["DLC_resnet50_skjumpJan1shuffle1_100000"] * (3 * len(NAMES)))
        w.writerow(["bodyparts"] + [DLC_NAMES[n] for n in NAMES for _ in range(3)])
        w.writerow(["coords"] + ["x", "y", "likelihood"] * len(NAMES))
        for row in rows:
            cells = [int(row["frame"])]
            for n in NAMES:
                u = float(row[f"{n}_u"]) + rng.normal(0, noise)
                v = float(row[f"{n}_v"]) + rng.normal(0, noise)
                visible = row.get(f"{n}_visible", "1") not in ("0", "false", "False")
                if not (-0.5 <= u <= width - 0.5 and -0.5 <= v <= height - 0.5):
                    cells += ["", "", ""]
                else:
                    cells += [f"{u:.3f}", f"{v:.3f}", "0.98" if visible else "0.05"]
            w.writerow(cells)


if __name__ == "__main__":
    main(sys.argv)
