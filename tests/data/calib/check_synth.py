#!/usr/bin/python3
"""Checks a calib.json against a synthetic trial's truth camera (truth/camera.json, CameraModel
JSON: fx, fy, cx, cy, k1, k2, rotation, translation world->camera). numpy only.

  check_synth.py errors CALIB CAMERA --points "x,y;x,y;..." [--z Z]
      world error (mm) of the calibration at world points of the plane Z (default 0): prints
      "rms_mm R max_mm M"; the calibration's camera model is used when calib.json has one.
  check_synth.py frame-corners CALIB        prints "x,y;x,y;x,y;x,y" (world, from the report)
  check_synth.py pixels CAMERA "x,y;..."    prints "u v" per line (truth pixels)
  check_synth.py intrinsics CAMERA OUT.yml  OpenCV FileStorage YAML of the truth intrinsics
  check_synth.py landmarks CALIB FRAMES_CSV [--width W --height H] [--xrange X0,X1]
      world error (mm) of the calibration at the truth landmarks of truth/frames.csv (their
      pixels <name>_u,_v and world positions _x,_y, visible ones inside the image): prints
      "rms_mm R max_mm M n N x_min X0 x_max X1"; --xrange keeps landmarks with X0 <= x <= X1 (m);
      --percent appends "max_pct P median_pct Q": the error in % of the distance from the origin
      (landmarks 1 m or more from it); the calibration's camera maps its plane_offset when it has one
  check_synth.py lines CAMERA W H [--noise S]   a lines file (label,u,v) of lines straight in the world
      across the field (rails at Y -1.5 and 4.5 m, posts at X -7 and 6 m, a diagonal stay), as a user would
      pick them along such edges: truth pixels every 0.75 m inside the W x H image, Gaussian noise S px (0.3)
  check_synth.py world CALIB U V             the calibration's world point of a pixel: "x y" (m)
"""
import csv
import json
import math
import sys

import numpy as np


def load(path):
    with open(path) as f:
        return json.load(f)


def project(cam, x, y, z=0.0):
    r = np.array(cam["rotation"], float)
    t = np.array(cam["translation"], float)
    p = r @ np.array([x, y, z]) + t
    xn, yn = p[0] / p[2], p[1] / p[2]
    r2 = xn * xn + yn * yn
    d = 1 + cam.get("k1", 0) * r2 + cam.get("k2", 0) * r2 * r2
    return np.array([cam["fx"] * xn * d + cam["cx"], cam["fy"] * yn * d + cam["cy"]])


def camera_to_world(cam, u, v, z):
    xd, yd = (u - cam["cx"]) / cam["fx"], (v - cam["cy"]) / cam["fy"]
    xn, yn = xd, yd
    for _ in range(100):
        r2 = xn * xn + yn * yn
        d = 1 + cam.get("k1", 0) * r2 + cam.get("k2", 0) * r2 * r2
        xn, yn = xd / d, yd / d
    r = np.array(cam["rotation"], float)
    t = np.array(cam["translation"], float)
    centre = -r.T @ t
    ray = r.T @ np.array([xn, yn, 1.0])
    lam = (z - centre[2]) / ray[2]
    return (centre + lam * ray)[:2]


def plane_to_world(calib, u, v):
    h = np.array(calib["homography_world_to_pixel"], float)
    d = calib["distortion"]
    c, p = np.array(d["centre"], float), np.array([u, v], float)
    q = p.copy()
    for _ in range(100):
        r2 = np.sum(((q - c) / d["scale"]) ** 2)
        q = c + (p - c) / (1 + d["k1"] * r2 + d["k2"] * r2 * r2)
    x = np.linalg.solve(h, np.array([q[0], q[1], 1.0]))
    return x[:2] / x[2]


def parse_points(text):
    return [tuple(float(a) for a in item.split(",")) for item in text.split(";") if item]


def main():
    mode = sys.argv[1]
    if mode == "errors":
        calib, cam = load(sys.argv[2]), load(sys.argv[3])
        points = parse_points(sys.argv[sys.argv.index("--points") + 1])
        z = float(sys.argv[sys.argv.index("--z") + 1]) if "--z" in sys.argv else 0.0
        errors = []
        for x, y in points:
            u, v = project(cam, x, y, z)
            w = camera_to_world(calib["camera"], u, v, calib.get("plane_offset", 0)) if "camera" in calib else plane_to_world(calib, u, v)
            errors.append(np.linalg.norm(w - np.array([x, y])) * 1000)
        e = np.array(errors)
        print(f"rms_mm {math.sqrt(np.mean(e * e)):.3f} max_mm {e.max():.3f}")
    elif mode == "frame-corners":
        r = load(sys.argv[2])["report"]["world_frame"]
        o, a = np.array(r["frame_origin_world_m"]), math.radians(r["rotation_deg"])
        s = r["frame_size_m"]
        rot = np.array([[math.cos(a), -math.sin(a)], [math.sin(a), math.cos(a)]])
        print(";".join("%.6f,%.6f" % tuple(o + rot @ np.array(c)) for c in [(0, 0), (s, 0), (s, s), (0, s)]))
    elif mode == "pixels":
        cam = load(sys.argv[2])
        for x, y in parse_points(sys.argv[3]):
            u, v = project(cam, x, y)
            print(f"{u:.4f} {v:.4f}")
    elif mode == "landmarks":
        calib = load(sys.argv[2])
        w = int(sys.argv[sys.argv.index("--width") + 1]) if "--width" in sys.argv else 640
        h = int(sys.argv[sys.argv.index("--height") + 1]) if "--height" in sys.argv else 480
        xr = [float(a) for a in sys.argv[sys.argv.index("--xrange") + 1].split(",")] if "--xrange" in sys.argv else [-1e9, 1e9]
        errors, xs, dist = [], [], []
        for row in csv.DictReader(open(sys.argv[3])):
            for name in [k[:-2] for k in row if k.endswith("_u")]:
                u, v = float(row[name + "_u"]), float(row[name + "_v"])
                if row.get(name + "_visible", "1") not in ("1", "1.0") or not (0 <= u <= w - 1 and 0 <= v <= h - 1):
                    continue
                x, y = float(row[name + "_x"]), float(row[name + "_y"])
                if not xr[0] <= x <= xr[1]:
                    continue
                # The calibration's camera maps the athlete's plane (plane_offset) exactly when it has one.
                w_ = camera_to_world(calib["camera"], u, v, calib.get("plane_offset", 0)) if "camera" in calib else plane_to_world(calib, u, v)
                errors.append(np.linalg.norm(w_ - np.array([x, y])) * 1000)
                xs.append(x)
                dist.append(math.hypot(x, y) * 1000)
        e = np.array(errors)
        text = f"rms_mm {math.sqrt(np.mean(e * e)):.3f} max_mm {e.max():.3f} n {len(e)} x_min {min(xs):.2f} x_max {max(xs):.2f}"
        if "--percent" in sys.argv:  # the error as % of the distance from the origin, landmarks 1 m or more from it
            far = np.array(dist) >= 1000
            pct = e[far] / np.array(dist)[far] * 100
            text += f" max_pct {pct.max():.4f} median_pct {np.median(pct):.4f}"
        print(text)
    elif mode == "lines":
        cam, w, h = load(sys.argv[2]), int(sys.argv[3]), int(sys.argv[4])
        sigma = float(sys.argv[sys.argv.index("--noise") + 1]) if "--noise" in sys.argv else 0.3
        rng = np.random.default_rng(7)
        print("label,u,v")
        for name, a, b in [("rail low", (-8, -1.5), (7, -1.5)), ("rail high", (-8, 4.5), (7, 4.5)), ("post left", (-7, -4), (-7, 5)),
                           ("post right", (6, -4), (6, 5)), ("stay", (-8, -3), (7, 5))]:
            n = int(math.hypot(b[0] - a[0], b[1] - a[1]) / 0.75)
            for i in range(n + 1):
                u, v = project(cam, a[0] + (b[0] - a[0]) * i / n, a[1] + (b[1] - a[1]) * i / n)
                if 0 <= u <= w - 1 and 0 <= v <= h - 1:
                    print(f"{name},{u + rng.normal(0, sigma):.3f},{v + rng.normal(0, sigma):.3f}")
    elif mode == "world":
        x, y = plane_to_world(load(sys.argv[2]), float(sys.argv[3]), float(sys.argv[4]))
        print(f"{x:.6f} {y:.6f}")
    elif mode == "intrinsics":
        cam = load(sys.argv[2])
        w, h = cam["image_size"]
        with open(sys.argv[3], "w") as out:
            out.write("%YAML:1.0\n---\n")
            out.write(f"image_width: {w}\nimage_height: {h}\n")
            out.write("camera_matrix: !!opencv-matrix\n   rows: 3\n   cols: 3\n   dt: d\n")
            out.write(f"   data: [ {cam['fx']!r}, 0., {cam['cx']!r}, 0., {cam['fy']!r}, {cam['cy']!r}, 0., 0., 1. ]\n")
            out.write("distortion_coefficients: !!opencv-matrix\n   rows: 1\n   cols: 5\n   dt: d\n")
            out.write(f"   data: [ {cam.get('k1', 0)!r}, {cam.get('k2', 0)!r}, 0., 0., 0. ]\n")


if __name__ == "__main__":
    main()
