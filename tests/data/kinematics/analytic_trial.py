#!/usr/bin/python3
"""An analytic jumper for the skjump kinematics end-to-end tests (numpy only).

Landmark paths are built from known segment angles (the same construction as
kinematics/kinematics_test.cpp), so the angles at the take-off (the ankle's X = 0 at
frame 80.3, t = 0) are known exactly.

    analytic_trial.py write DIR      -> DIR/world.csv (metres), DIR/pixels.csv, DIR/calib.json
                                        (1920x1080, 80 px/m), DIR/athlete.json, DIR/expected.json
    analytic_trial.py gap IN OUT FIRST LAST [NAMES]  -> OUT = IN with frames FIRST..LAST empty
"""
import json
import math
import os
import sys

import numpy as np

FPS = 240.0
TAKEOFF_FRAME = 80.3
NAMES = ["shoulder", "hip", "knee", "ankle", "toe", "ski_tip", "ski_tail"]
SCALE, U0, V0, W, H = 80.0, 800.0, 540.0, 1920, 1080


def d(deg):
    r = math.radians(deg)
    return np.array([math.cos(r), math.sin(r)])


def angles(t):
    return {"shank": 60 + 20 * t + 30 * t * t, "thigh": 140 - 40 * t, "kappa": 20 + 15 * math.sin(3 * t),
            "foot": 175 + 30 * t, "gamma": -9 + 20 * t * t}


def pose(t):
    a = angles(t)
    ankle = np.array([24 * t + 0.5 * t * t, 0.1 - 4 * t - 2 * t * t])
    knee = ankle + 0.43 * d(a["shank"])
    hip = knee + 0.43 * d(a["thigh"])
    shoulder = hip + 0.50 * d(a["kappa"])
    toe = ankle - 0.23 * d(a["foot"])
    tail = ankle + np.array([0, -0.1]) - 0.9 * d(a["gamma"])
    tip = tail + 2.555 * d(a["gamma"])
    return dict(zip(NAMES, [shoulder, hip, knee, ankle, toe, tip, tail]))


def wrap(a):
    return (a + 180) % 360 - 180


def expected(t):
    a = angles(t)
    p = pose(t)
    leg = p["hip"] - p["ankle"]
    tau = math.degrees(math.atan2(leg[1], leg[0]))
    return {"tau": tau, "kappa": a["kappa"], "gamma": a["gamma"], "theta": tau - a["gamma"],
            "epsilon": 180 + a["kappa"] - tau, "sigma": tau - a["kappa"], "thigh": a["thigh"], "shank": a["shank"],
            "foot": wrap(a["foot"]), "knee": abs(wrap(a["thigh"] - a["shank"] - 180)),
            "hip": abs(wrap(a["kappa"] - a["thigh"] - 180))}


def fmt(v):
    return repr(float(v))


def write(out):
    os.makedirs(out, exist_ok=True)
    frames = range(0, 181)
    with open(os.path.join(out, "world.csv"), "w") as f, open(os.path.join(out, "pixels.csv"), "w") as g:
        f.write("frame," + ",".join("%s_x,%s_y" % (n, n) for n in NAMES) + "\n")
        g.write("frame," + ",".join("%s_u,%s_v,%s_q" % (n, n, n) for n in NAMES) + "\n")
        for fr in frames:
            p = pose((fr - TAKEOFF_FRAME) / FPS)
            f.write(str(fr) + "," + ",".join("%s,%s" % (fmt(p[n][0]), fmt(p[n][1])) for n in NAMES) + "\n")
            g.write(str(fr) + "," + ",".join("%s,%s,1" % (fmt(SCALE * p[n][0] + U0), fmt(-SCALE * p[n][1] + V0))
                                             for n in NAMES) + "\n")
    calib = {"image_size": [W, H], "homography_world_to_pixel": [[SCALE, 0, U0], [0, -SCALE, V0], [0, 0, 1]]}
    json.dump(calib, open(os.path.join(out, "calib.json"), "w"), indent=1)
    athlete = {"name": "analytic", "height": 1.75, "body_mass": 61.6, "equipment": [
        {"name": "skis", "segment": "skis", "mass": 6.1, "length_per_height": 1.46, "com_from_proximal": 1.08,
         "proximal_end": "ski_tail"},
        {"name": "boots", "segment": "foot", "mass": 2.2}]}
    json.dump(athlete, open(os.path.join(out, "athlete.json"), "w"), indent=1)
    json.dump({"takeoff_frame": TAKEOFF_FRAME, "takeoff": expected(0.0)}, open(os.path.join(out, "expected.json"), "w"),
              indent=1)


def gap(src, dst, first, last, names=None):
    first, last = int(first), int(last)
    names = names.split(",") if names else NAMES
    lines = open(src).read().splitlines()
    header = lines[0].split(",")
    blank = [i for i, c in enumerate(header) if c.rsplit("_", 1)[0] in names and c != "frame"]
    out = [lines[0]]
    for line in lines[1:]:
        cells = line.split(",")
        if first <= int(cells[0]) <= last:
            for i in blank:
                cells[i] = ""
        out.append(",".join(cells))
    open(dst, "w").write("\n".join(out) + "\n")


if __name__ == "__main__":
    if sys.argv[1] == "write":
        write(sys.argv[2])
    elif sys.argv[1] == "gap":
        gap(*sys.argv[2:])
    else:
        raise SystemExit(__doc__)
