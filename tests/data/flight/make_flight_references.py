#!/usr/bin/python3
"""Independent references (SciPy) for flight/ unit tests:
  spline_reference.csv  not-a-knot cubic spline (scipy.interpolate.CubicSpline, MATLAB's spline)
                        through the Hip_Large sigma knots and an uneven test series
  pchip_reference.csv   scipy.interpolate.PchipInterpolator (Fritsch-Carlson, as MATLAB's pchip)
  hill_reference.csv    Okurayama K120 profile (equation 16): y(x) and the length along the
                        profile from x = 0, by scipy.integrate.quad
Run from the repository root: /usr/bin/python3 tests/data/flight/make_flight_references.py
"""
import csv
import json
import math
import os

import numpy as np
from scipy.integrate import quad
from scipy.interpolate import CubicSpline, PchipInterpolator

HERE = os.path.dirname(os.path.abspath(__file__))
ROOT = os.path.dirname(os.path.dirname(HERE))

SERIES = {
    "hip_large_sigma": ([0.0, 0.045, 0.10, 0.15, 0.20, 0.30, 0.70, 1.00], [54.0, 44.7, 37.3, 35.8, 34.5, 30.0, 22.0, 20.0]),
    "uneven": ([0.0, 0.3, 0.35, 1.2, 2.0, 2.1], [1.0, -2.0, 0.5, 4.0, 3.0, -1.0]),
    "four": ([0.0, 1.0, 3.0, 3.5], [2.0, 0.0, 1.0, 5.0]),
}
PCHIP = {
    "alpha_sweep": ([-5, 0, 5, 10, 15, 20, 25, 30, 35, 40], [0.05, 0.12, 0.25, 0.41, 0.55, 0.62, 0.66, 0.67, 0.69, 0.68]),
    "uneven": ([0.0, 1.0, 1.5, 4.0, 4.2, 7.0], [0.0, 2.0, 2.0, -1.0, 3.0, 3.5]),
    "three": ([30.0, 40.0, 70.0], [0.6, 0.7, 0.5]),
}


def hill_y(x):
    if x <= 87.418:
        return 0.0000197063 * x ** 3 - 0.0062929337 * x ** 2 - 0.1051042353 * x - 3.3
    if x <= 103.391:
        return -0.753554 * (x - 87.418) - 47.413
    if x <= 120.058:
        return -(math.sqrt(163.702 ** 2 - (x - 201.909) ** 2) - 71.289)
    return -(math.sqrt(120.0 ** 2 - (x - 180.058) ** 2) - 33.442)


def hill_slope(x):
    if x <= 87.418:
        return 3 * 0.0000197063 * x ** 2 - 2 * 0.0062929337 * x - 0.1051042353
    if x <= 103.391:
        return -0.753554
    if x <= 120.058:
        return (x - 201.909) / math.sqrt(163.702 ** 2 - (x - 201.909) ** 2)
    return (x - 180.058) / math.sqrt(120.0 ** 2 - (x - 180.058) ** 2)


def main():
    with open(os.path.join(HERE, "spline_reference.csv"), "w", newline="") as f:
        w = csv.writer(f)
        w.writerow(["series", "t", "value", "derivative"])
        for name, (t, y) in SERIES.items():
            s = CubicSpline(t, y, bc_type="not-a-knot")
            for q in np.linspace(t[0], t[-1], 41):
                w.writerow([name, repr(float(q)), repr(float(s(q))), repr(float(s(q, 1)))])
    with open(os.path.join(HERE, "pchip_reference.csv"), "w", newline="") as f:
        w = csv.writer(f)
        w.writerow(["series", "x", "value"])
        for name, (x, y) in PCHIP.items():
            p = PchipInterpolator(x, y)
            for q in np.linspace(x[0], x[-1], 37):
                w.writerow([name, repr(float(q)), repr(float(p(q)))])
    with open(os.path.join(HERE, "hill_reference.csv"), "w", newline="") as f:
        w = csv.writer(f)
        w.writerow(["x", "y", "length"])
        breaks = [0.0, 87.418, 103.391, 120.058, 180.058]
        for x in [0.5, 10, 40, 60, 80, 87.418, 90, 95.5, 103.391, 110, 120.058, 140, 175, 180.0]:
            length = 0.0
            for a, b in zip(breaks[:-1], breaks[1:]):
                if x <= a:
                    break
                length += quad(lambda u: math.sqrt(1 + hill_slope(u) ** 2), a, min(b, x), epsabs=1e-13, epsrel=1e-13, limit=200)[0]
            w.writerow([repr(float(x)), repr(hill_y(x)), repr(length)])
    print("wrote spline_reference.csv, pchip_reference.csv, hill_reference.csv")


if __name__ == "__main__":
    main()
