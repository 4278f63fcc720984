#!/usr/bin/python3
"""Independent reference for flight/posture_polynomial: the straightforward sum of the CSV terms
of the printed thesis tables (data/aero/*_coefficients.csv) at 10 postures, computed EXACTLY with
Python's fractions (the CSV decimals and the posture values are exact rationals), then rounded
to the nearest double. Also writes the sum of |terms| (the scale of rounding errors).

Run from the repository root:  /usr/bin/python3 tests/data/flight/make_printed_sums.py
Writes tests/data/flight/printed_sums.csv
"""
import csv
from fractions import Fraction
import os

ROOT = os.path.dirname(os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__)))))
POSTURES = [  # alpha, theta, sigma, lambda, phi (deg)
    ("10", "75", "70", "0", "170"),    # Fig. 37, S_D about -0.15 m^2 as printed
    ("45", "75", "70", "0", "170"),    # Fig. 37, S_D about 4.5 m^2 as printed
    ("-2.2", "66.7", "37.3", "0.1", "170"),
    ("2.9", "60.4", "35.8", "2.8", "170"),
    ("9.5", "53.2", "34.5", "6.4", "170"),
    ("15.8", "45.6", "29.4", "9", "170"),
    ("40", "20", "20", "15", "170"),
    ("-5", "0", "0", "0", "170"),
    ("60", "90", "90", "20", "201"),
    ("27.25", "33.125", "81.5", "12.75", "188.5"),
]


def read(path):
    terms = []
    with open(path) as f:
        for row in csv.DictReader(f):
            terms.append(([int(row[c]) for c in "ijklm"], Fraction(row["value"])))
    return terms


def main():
    out = os.path.join(ROOT, "tests", "data", "flight", "printed_sums.csv")
    models = {name: read(os.path.join(ROOT, "data", "aero", name + "_coefficients.csv")) for name in ("SL", "SD", "QM")}
    with open(out, "w", newline="") as f:
        w = csv.writer(f)
        w.writerow(["alpha", "theta", "sigma", "lambda", "phi",
                    "SL", "SL_abs", "SD", "SD_abs", "QM", "QM_abs"])
        for posture in POSTURES:
            x = [Fraction(v) for v in posture]
            row = list(posture)
            for name in ("SL", "SD", "QM"):
                total = Fraction(0)
                absolute = Fraction(0)
                for powers, c in models[name]:
                    term = c
                    for v, p in zip(x, powers):
                        term *= v ** p
                    total += term
                    absolute += abs(term)
                row += [repr(float(total)), repr(float(absolute))]
            w.writerow(row)
    print("wrote", out)


if __name__ == "__main__":
    main()
