#!/usr/bin/python3
"""Synthetic wind-tunnel tables for the aero-fit tests: postures in the study's domain
(alpha -5..60, theta 0..90, sigma 0..90, lambda 0..20, phi 170..201 deg) and areas from a
known smooth, physically plausible function of the five angles (drag positive and rising with
alpha, lift 0..1 m^2), with Gaussian noise of 0.005 m^2 on S_L and S_D and 0.003 m^3 on Q_M
(the size of the study's residual standard errors).

  wind_tunnel_synthetic.csv  2000 random postures with noise (the table to fit)
  wind_tunnel_heldout.csv    500 other random postures, noise-free truth (to score the fit)
  wind_tunnel_cases.csv      the study's design: experimental cases (theta, sigma, lambda, phi
                             fixed) with alpha -5..40 in 5 deg steps, noise-free; for the
                             densifying interpolation test

Run from the repository root: /usr/bin/python3 tests/data/flight/make_wind_tunnel.py
"""
import csv
import os

import numpy as np

HERE = os.path.dirname(os.path.abspath(__file__))
LO = np.array([-5.0, 0.0, 0.0, 0.0, 170.0])
HI = np.array([60.0, 90.0, 90.0, 20.0, 201.0])


def truth(alpha, theta, sigma, lam, phi):
    a, t, s, l, p = np.radians(alpha), np.radians(theta), np.radians(sigma), np.radians(lam), np.radians(phi - 170.0)
    S_D = 0.30 + 0.45 * np.sin(a + 0.1) ** 2 + 0.12 * np.cos(t) * (1 + 0.3 * np.sin(a)) + 0.08 * np.sin(s) * np.cos(t / 2) \
        + 0.15 * l + 0.03 * p
    S_L = 0.1 + 0.9 * np.sin(2 * a + 0.15) * (0.6 + 0.4 * np.cos(t)) * (1 - 0.25 * np.sin(s)) + 0.2 * l * np.cos(a) - 0.03 * p
    Q_M = 0.02 + 0.1 * np.sin(a) * np.cos(t) - 0.05 * np.sin(s - 0.5) + 0.02 * l
    return S_L, S_D, Q_M


def write(path, postures, values, origin=None):
    with open(path, "w", newline="") as f:
        w = csv.writer(f)
        w.writerow(["alpha", "theta", "sigma", "lambda", "phi", "S_L", "S_D", "Q_M"])
        for p, v in zip(postures, values):
            w.writerow([f"{x:.4f}" for x in p] + [f"{x:.6f}" for x in v])


def main():
    rng = np.random.default_rng(20240611)
    n_fit, n_held = 2000, 500
    postures = LO + (HI - LO) * rng.random((n_fit + n_held, 5))
    S_L, S_D, Q_M = truth(*postures.T)
    clean = np.stack([S_L, S_D, Q_M], axis=1)
    noise = rng.normal(0.0, 1.0, clean.shape) * np.array([0.005, 0.005, 0.003])
    write(os.path.join(HERE, "wind_tunnel_synthetic.csv"), postures[:n_fit], clean[:n_fit] + noise[:n_fit])
    write(os.path.join(HERE, "wind_tunnel_heldout.csv"), postures[n_fit:], clean[n_fit:])

    cases = []
    for theta in (10.0, 30.0, 50.0, 70.0, 90.0):
        for sigma in (10.0, 30.0, 50.0, 70.0, 90.0):
            for lam in (0.0, 10.0, 20.0):
                for phi in (170.0, 201.0):
                    for alpha in np.arange(-5.0, 40.0 + 1e-9, 5.0):
                        cases.append([alpha, theta, sigma, lam, phi])
    cases = np.array(cases)
    S_L, S_D, Q_M = truth(*cases.T)
    clean = np.stack([S_L, S_D, Q_M], axis=1)
    write(os.path.join(HERE, "wind_tunnel_cases.csv"), cases, clean)
    print("wrote", n_fit, "+", n_held, "random postures and", len(cases), "case postures")


if __name__ == "__main__":
    main()
