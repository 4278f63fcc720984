#!/usr/bin/python3
"""Control points of a known pinhole camera, written as skjump points files, and a checker that
compares a calib.json against the same camera. Independent of skjump's C++ (numpy only).

The camera is the synthetic trial's: 640x480, f = 533.33 px, centre (X, Y, Z) = (-1, 0.8, 10) m,
optical axis along -Z (perpendicular to the athlete's plane), principal point at the image centre.

  synthetic_points.py write DIR      writes points_world.csv, points_frame.csv, points_few.csv,
                                     points_collinear.csv, points_bad.csv and truth.json
  synthetic_points.py check CALIB.json [--plane-z Z] [--noise-free]
                                     prints the RMS / max world error (mm) of the calibration over
                                     the field X -7..5 m, Y -1..3 m at plane Z (default 0)
"""
import json
import math
import sys

import numpy as np

W, H = 640, 480
F = W * 10.0 / 12.0
CX, CY = (W - 1) / 2.0, (H - 1) / 2.0
C = np.array([-1.0, 0.8, 10.0])
R = np.diag([1.0, -1.0, -1.0])  # world -> camera: x right, y down, z along -Z of the world
ORIGIN_FRAME = np.array([-3.0, 0.4])  # world position of the frame's bottom-left corner (tag 0)


def project(x, y, z=0.0):
    p = R @ (np.array([x, y, z]) - C)
    return np.array([F * p[0] / p[2] + CX, F * p[1] / p[2] + CY])


def inrun_point(s):
    """A point on a straight 10.5 deg in-run, s metres before the edge (the posts' feet)."""
    a = math.radians(10.5)
    return np.array([-s * math.cos(a), s * math.sin(a)])


def write(directory):
    rng = np.random.default_rng(7)
    frame = [(0, 0), (2, 0), (2, 2), (0, 2)]
    world_rows = []
    for i, (fx, fy) in enumerate(frame):
        w = ORIGIN_FRAME + np.array([fx, fy])
        world_rows.append((f"corner{i}", w))
    for s in (6.0, 3.0):  # s = 10 m lies outside the view (X < -7 m)
        foot = inrun_point(s)
        world_rows.append((f"post_s{s:g}_foot", foot))
        world_rows.append((f"post_s{s:g}_top", foot + np.array([0.0, 1.5])))
    world_rows.append(("edge", np.array([0.0, 0.0])))
    world_rows.append(("landing_marker", np.array([4.0, -1.5])))
    with open(f"{directory}/points_world.csv", "w") as out:
        out.write("# synthetic camera (synthetic_points.py), world coordinates of the take-off frame, 0.05 px noise\n")
        out.write("label,u,v,x,y\n")
        for label, w in world_rows:
            p = project(*w) + rng.normal(0, 0.05, 2)
            out.write(f"{label},{p[0]:.4f},{p[1]:.4f},{w[0]:.4f},{w[1]:.4f}\n")
    with open(f"{directory}/points_frame.csv", "w") as out:
        out.write("# the four clicked frame corners in the frame's own axes (needs --origin)\n")
        out.write("u,v,x,y,system\n")
        for fx, fy in frame:
            p = project(*(ORIGIN_FRAME + np.array([fx, fy])))
            out.write(f"{p[0]:.4f},{p[1]:.4f},{fx},{fy},frame\n")
    with open(f"{directory}/points_few.csv", "w") as out:
        out.write("u,v,x,y\n")
        for fx, fy in frame[:3]:
            w = ORIGIN_FRAME + np.array([fx, fy])
            p = project(*w)
            out.write(f"{p[0]:.4f},{p[1]:.4f},{w[0]:.4f},{w[1]:.4f}\n")
    with open(f"{directory}/points_collinear.csv", "w") as out:
        out.write("u,v,x,y\n")
        for k in range(5):
            w = np.array([-5.0 + 2 * k, 0.5])
            p = project(*w)
            out.write(f"{p[0]:.4f},{p[1]:.4f},{w[0]:.4f},{w[1]:.4f}\n")
    with open(f"{directory}/points_bad.csv", "w") as out:
        out.write("u,v,x,y\n210.5,300.2,-3,0.4\n330.1,300.2,-1,0.4\n330.1,seven,-1,2.4\n210.5,180.0,-3,2.4\n")
    o = project(0, 0)
    truth = {"camera": {"f": F, "cx": CX, "cy": CY, "centre": C.tolist(), "image_size": [W, H]},
             "origin_px": o.tolist(), "frame_origin_world": ORIGIN_FRAME.tolist()}
    with open(f"{directory}/truth.json", "w") as out:
        json.dump(truth, out, indent=2)
        out.write("\n")


def to_world(calib, u, v):
    """Pixel -> world through calib.json's homography and pixel distortion (no camera model)."""
    h = np.array(calib["homography_world_to_pixel"], dtype=float)
    d = calib["distortion"]
    k1, k2, c, scale = d["k1"], d["k2"], np.array(d["centre"]), d["scale"]
    p = np.array([u, v], dtype=float)
    q = p.copy()
    for _ in range(100):  # undistort: fixed point of the forward model
        r2 = np.sum(((q - c) / scale) ** 2)
        q = c + (p - c) / (1 + k1 * r2 + k2 * r2 * r2)
    x = np.linalg.solve(h, np.array([q[0], q[1], 1.0]))
    return x[:2] / x[2]


def check(path, plane_z):
    with open(path) as f:
        calib = json.load(f)
    errors = []
    for x in np.linspace(-7, 5, 13):
        for y in np.linspace(-1, 3, 5):
            p = project(x, y, plane_z)
            errors.append(np.linalg.norm(to_world(calib, *p) - np.array([x, y])) * 1000)
    errors = np.array(errors)
    print(f"rms_mm {math.sqrt(np.mean(errors ** 2)):.3f} max_mm {errors.max():.3f}")


if __name__ == "__main__":
    if sys.argv[1] == "write":
        write(sys.argv[2])
    else:
        z = float(sys.argv[sys.argv.index("--plane-z") + 1]) if "--plane-z" in sys.argv else 0.0
        check(sys.argv[2], z)
