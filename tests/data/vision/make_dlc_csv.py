#!/usr/bin/env python3
"""Writes landmark exports as other tools would, from a synthetic trial's truth/frames.csv.

  make_dlc_csv.py TRUTH_FRAMES_CSV OUT_DIR

OUT_DIR/dlc.csv: a DeepLabCut CSV (header rows scorer, bodyparts, coords; x, y, likelihood per
  body part). Body parts are named as a DeepLabCut project might name them (RShoulder, RHip,
  RKnee, RAnkle, RToe), except ski_tip and ski_tail, which keep skjump's names (no map entry
  needed), plus an unmapped extra part `nose`. Likelihood is a known function of frame and
  point; a point the truth marks invisible gets likelihood 0.02, and every 17th frame the knee
  is unlabelled (empty cells), as DeepLabCut writes missing labels.
OUT_DIR/points/<part>.csv: plain `frame,x,y,likelihood` files for RHip and RKnee, every other
  frame, so frames present in one file only are exercised.
OUT_DIR/expected.csv: what skjump should import, `frame,name,u,v,q` (empty u, v, q = no point).
"""
import csv
import os
import sys

NAMES = ["shoulder", "hip", "knee", "ankle", "toe", "ski_tip", "ski_tail"]
PARTS = {"shoulder": "RShoulder", "hip": "RHip", "knee": "RKnee", "ankle": "RAnkle", "toe": "RToe",
         "ski_tip": "ski_tip", "ski_tail": "ski_tail"}


def likelihood(frame, i, visible):
    if not visible:
        return 0.02
    return round(0.5 + 0.5 * ((frame * 7 + i * 13) % 50) / 49.0, 6)


def main():
    truth, out = sys.argv[1], sys.argv[2]
    rows = list(csv.DictReader(open(truth)))
    os.makedirs(os.path.join(out, "points"), exist_ok=True)
    header_parts = [PARTS[n] for n in NAMES] + ["nose"]
    expected = []
    with open(os.path.join(out, "dlc.csv"), "w", newline="") as f:
        w = csv.writer(f, lineterminator="\n")
        w.writerow(["scorer"] + ["DLC_resnet50_skjumpOct1shuffle1_200000"] * (3 * len(header_parts)))
        w.writerow(["bodyparts"] + [p for p in header_parts for _ in range(3)])
        w.writerow(["coords"] + ["x", "y", "likelihood"] * len(header_parts))
        for r in rows:
            frame = int(float(r["frame"]))
            cells = [str(frame)]
            for i, n in enumerate(NAMES):
                u, v = float(r[n + "_u"]), float(r[n + "_v"])
                visible = float(r[n + "_visible"]) > 0.5
                if n == "knee" and frame % 17 == 0:
                    cells += ["", "", ""]
                    expected.append([frame, n, "", "", ""])
                    continue
                q = likelihood(frame, i, visible)
                cells += [repr(u), repr(v), repr(q)]
                expected.append([frame, n, repr(u), repr(v), repr(q)])
            cells += ["1.0", "2.0", "0.9"]  # nose: skipped on import
            w.writerow(cells)
    with open(os.path.join(out, "expected.csv"), "w", newline="") as f:
        w = csv.writer(f, lineterminator="\n")
        w.writerow(["frame", "name", "u", "v", "q"])
        w.writerows(expected)
    for n in ("hip", "knee"):
        with open(os.path.join(out, "points", PARTS[n] + ".csv"), "w", newline="") as f:
            w = csv.writer(f, lineterminator="\n")
            w.writerow(["frame", "x", "y", "likelihood"])
            for r in rows:
                frame = int(float(r["frame"]))
                if frame % 2 != (0 if n == "hip" else 1):
                    continue
                i = NAMES.index(n)
                w.writerow([frame, repr(float(r[n + "_u"])), repr(float(r[n + "_v"])),
                            repr(likelihood(frame, i, float(r[n + "_visible"]) > 0.5))])


if __name__ == "__main__":
    main()
