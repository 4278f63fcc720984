#!/usr/bin/python3
"""Finds the hip marker drawn in overlay.mp4's take-off frame and compares it with the hip of the
landmark file the overlay was drawn from.

Usage: check_hip_marker.py RESULTS_DIR INPUT_VIDEO [--tolerance PX]

vision/overlay.h draws the hip as a filled magenta disc (BGR 255,0,255, radius 3 px at 640x480)
centred on the landmark. The frame is decoded with OpenCV (FFmpeg), the marker's pixels are the
strongly magenta ones (min(R, B) - G large) within 25 px of the landmark, grouped into connected
blobs (the "hip" label is drawn in the same colour nearby), and the marker's centre is the weighted
centroid of the blob nearest the landmark. The same pixels must not be magenta in the input video (so the input itself
cannot pass the check). Exits 1 when the centre is more than --tolerance px (default 1) away.
"""
import csv
import json
import sys

import cv2
import numpy as np


def read_frame(path, index):
    capture = cv2.VideoCapture(path)
    frame = None
    for _ in range(index + 1):  # sequential decode: exact frame, no seek rounding
        ok, frame = capture.read()
        if not ok:
            sys.exit(f"{path}: cannot decode frame {index}")
    return frame


def magenta(image):
    b, g, r = [image[:, :, k].astype(float) for k in range(3)]
    return np.clip(np.minimum(r, b) - g, 0, None)


def main(argv):
    args = list(argv[1:])
    tolerance = 1.0
    if "--tolerance" in args:
        i = args.index("--tolerance"); tolerance = float(args[i + 1]); del args[i:i + 2]
    results_dir, input_video = args
    results = json.load(open(f"{results_dir}/results.json"))
    posture = results["takeoff_posture"]
    if posture is None:
        sys.exit("no take-off posture in results.json: " + results.get("takeoff_posture_error", ""))
    frame = int(round(posture["frame"]))
    hip = None
    with open(f"{results_dir}/landmarks.csv", newline="") as f:
        for row in csv.DictReader(f):
            if int(row["frame"]) == frame:
                hip = np.array([float(row["hip_u"]), float(row["hip_v"])])
    if hip is None or not np.all(np.isfinite(hip)):
        sys.exit(f"landmarks.csv has no hip in frame {frame}")

    drawn = read_frame(f"{results_dir}/overlay.mp4", frame)
    original = read_frame(input_video, frame)
    window = 25
    u0, v0 = int(round(hip[0])) - window, int(round(hip[1])) - window
    u0, v0 = max(u0, 0), max(v0, 0)
    roi = drawn[v0:v0 + 2 * window + 1, u0:u0 + 2 * window + 1]
    weight = magenta(roi)
    weight[weight < 80] = 0  # the marker only: not the pinkish hip-angle arc (G 120) nor the blur around
    if weight.sum() == 0:
        print(f"frame {frame}: no magenta marker within {window} px of the hip {hip}")
        return 1
    count, labels = cv2.connectedComponents((weight > 0).astype(np.uint8), connectivity=8)
    vs, us = np.mgrid[0:roi.shape[0], 0:roi.shape[1]]
    best = None
    for label in range(1, count):
        w = np.where(labels == label, weight, 0)
        c = np.array([(us * w).sum() / w.sum() + u0, (vs * w).sum() / w.sum() + v0])
        if best is None or np.linalg.norm(c - hip) < np.linalg.norm(best[0] - hip):
            best = (c, w)
    centre, weight = best
    in_input = (magenta(original[v0:v0 + roi.shape[0], u0:u0 + roi.shape[1]]) >= 80).sum()
    error = float(np.linalg.norm(centre - hip))
    pixels = int((weight > 0).sum())
    print(f"take-off frame {frame}: hip landmark ({hip[0]:.2f}, {hip[1]:.2f}) px, drawn marker centre "
          f"({centre[0]:.2f}, {centre[1]:.2f}) px from {pixels} pixels, error {error:.2f} px (tolerance {tolerance}); "
          f"magenta pixels there in the input video: {in_input}")
    if in_input > 0:
        print("the input video is already magenta there: the check would not see the drawing")
        return 1
    if pixels < 8:
        print("too few marker pixels: is the marker drawn?")
        return 1
    return 0 if error <= tolerance else 1


if __name__ == "__main__":
    sys.exit(main(sys.argv))
