#!/usr/bin/python3
"""Writes the study's four flight models (thesis 5.2.3.c, Fig. 33, Table 7) as data files
data/flight_models/{hip_large,hip_small,mh,mh_case_study}.json.

Our copy of the thesis has no readable Fig. 33, so the posture knots are reconstructed from the
values the text prints (5.4.3.a: t = 0.10, 0.15, 0.20, 0.30 s; chapter 4: the take-off postures
at 0 m and 1 m) and, for 0.7 and 1.0 s (taken by the study from Schmoelzer et al. 2002, values
not printed), from the stable-flight description the thesis quotes. Every choice is written
into the file ("reconstruction"). Run: /usr/bin/python3 data/flight_models/make_flight_models.py
"""
import json
import os

HERE = os.path.dirname(os.path.abspath(__file__))

SHARED_CHOICES = [
    "theta, lambda, alpha and phi are the same in all four models (M.H.'s posture, 5.2.3.c); only sigma differs (Fig. 33b).",
    "theta, lambda, alpha at 0.10/0.15/0.20 s: printed in 5.4.3.a; at 0.30 s: printed in 5.4.3.a.",
    "theta at 0 s: 86.1 deg, the 12 jumpers' mean leg-ski angle at 0 m (4.4.3.a); M.H.'s own value is not printed.",
    "alpha at 0 s: -3.8 deg = ski angle gamma at 0 m (-9.1 deg, 4.3.1.a) minus the take-off beta (-5.3 deg, Table 7). The spline then dips to about -4.6 deg near 0.04 s, as chapter 4 describes alpha falling slightly from 0 to 1 m.",
    "lambda knots start at 0.10 s (0.1 deg) and the value is held before: a knot lambda = 0 at 0 s makes the spline undershoot below 0 deg (outside the wind-tunnel range) before the opening of the skis.",
    "0.7 and 1.0 s: the study used Schmoelzer et al. (2002) angle data that our copy does not print. Reconstructed from the stable-flight reference quoted in 4.4.1.a (Schmoelzer 2005: eps about 160 deg, theta about 20 deg, transition to stable flight 0.4-0.8 s) and 5.3.2.b (alpha passes about 30 deg after about 1 s): alpha 27 / 30 deg, theta 25 / 20 deg, sigma 22 / 20 deg (all models, 'sigma almost the same after 0.7 s', 5.2.3.c), lambda 14 / 15 deg.",
    "phi = 170 deg constant (5.2.3.c).",
    "Interpolation: MATLAB-style not-a-knot cubic spline through the knots (5.2.3.c), the posture held after 1.0 s until the landing (5.3.3.c).",
]

COMMON = {
    "alpha": {"t": [0.0, 0.10, 0.15, 0.20, 0.30, 0.70, 1.00], "value": [-3.8, -2.2, 2.9, 9.5, 15.8, 27.0, 30.0],
              "source": "0 s: gamma - beta at 0 m (ch. 4, Table 7); 0.1-0.3 s: 5.4.3.a; 0.7, 1.0 s: reconstructed (see reconstruction)"},
    "theta": {"t": [0.0, 0.10, 0.15, 0.20, 0.30, 0.70, 1.00], "value": [86.1, 66.7, 60.4, 53.2, 45.6, 25.0, 20.0],
              "source": "0 s: 12 jumpers' mean at 0 m (4.4.3.a); 0.1-0.3 s: 5.4.3.a; 0.7, 1.0 s: reconstructed"},
    "lambda": {"t": [0.10, 0.15, 0.20, 0.30, 0.70, 1.00], "value": [0.1, 2.8, 6.4, 9.0, 14.0, 15.0],
               "source": "0.1-0.3 s: 5.4.3.a; 0.7, 1.0 s: reconstructed; held at 0.1 deg before 0.1 s"},
    "phi": {"t": [0.0], "value": [170.0], "source": "constant 170 deg (5.2.3.c)"},
}

MODELS = {
    "hip_large": {
        "name": "Hip_Large", "reference": "Hip_Large", "implied": "Hip_Large", "CGx": 0.41, "CGy": 0.72,
        "sigma": {"t": [0.0, 0.045, 0.10, 0.15, 0.20, 0.30, 0.70, 1.00], "value": [54.0, 44.7, 37.3, 35.8, 34.5, 30.0, 22.0, 20.0],
                  "source": "0 s and 0.045 s (1 m): 180 - group mean epsilon 126.0 / 135.3 deg (ch. 4, Fig. 18a; 5 m took 0.223 s); 0.1-0.2 s: 5.4.3.a; 0.3 s: reconstructed (close to M.H. case study's 29.4, 5.3.3.a); 0.7, 1.0 s: reconstructed"},
        "choices": ["Hip_Large sigma at 0.045 s: the 1 m group mean (epsilon 135.3 deg), at 0.0446 s per metre (5 m in 0.223 s, 4.2.1).",
                    "Hip_Large sigma at 0.30 s: 30.0 deg, reconstructed: 5.3.3.a says Hip_Large, Hip_Small and M.H. case study have almost the same sigma in 0.3-0.7 s and the case study has 29.4 deg at 0.3 s."],
    },
    "hip_small": {
        "name": "Hip_Small", "reference": "Hip_Small", "implied": "Hip_Small", "CGx": 0.42, "CGy": 0.68,
        "sigma": {"t": [0.0, 0.045, 0.10, 0.15, 0.20, 0.30, 0.70, 1.00], "value": [66.3, 56.6, 43.8, 37.3, 33.2, 30.0, 22.0, 20.0],
                  "source": "0 s and 0.045 s (1 m): 180 - group mean epsilon 113.7 / 123.4 deg (ch. 4, Fig. 18a); 0.1-0.2 s: 5.4.3.a; 0.3 s: reconstructed; 0.7, 1.0 s: reconstructed"},
        "choices": ["Hip_Small sigma at 0.045 s: the 1 m group mean (epsilon 123.4 deg).",
                    "Hip_Small sigma at 0.30 s: 30.0 deg, reconstructed as for Hip_Large."],
    },
    "mh": {
        "name": "M.H.", "reference": "M.H.", "implied": "MH", "CGx": 0.40, "CGy": 0.74,
        "sigma": {"t": [0.0, 0.09, 0.10, 0.15, 0.20, 0.30, 0.70, 1.00], "value": [47.0, 29.6, 29.7, 32.8, 36.3, 36.2, 22.0, 20.0],
                  "source": "0 s: 180 - M.H.'s epsilon 133.0 deg (6.1); 0.09 s: maximum hip extension (5.2.3.c), taken equal to the case study's 29.6 deg; 0.1-0.3 s: 5.4.3.a; 0.7, 1.0 s: reconstructed"},
        "choices": ["M.H. sigma at 0.09 s (the maximum hip extension, after which M.H. flexes the hip temporarily, 5.2.3.c): 29.6 deg, the case study's value that holds from then on."],
    },
    "mh_case_study": {
        "name": "M.H._case_study", "reference": "M.H._case_study", "implied": "MH_case_study", "CGx": 0.40, "CGy": 0.74,
        "sigma": {"t": [0.0, 0.09, 0.10, 0.15, 0.20, 0.30, 0.70, 1.00], "value": [47.0, 29.6, 29.6, 29.6, 29.6, 29.4, 22.0, 20.0],
                  "source": "M.H. until the maximum hip extension at 0.09 s, no flexion after it (5.2.3.c); 0.1-0.3 s: 5.4.3.a; 0.7, 1.0 s: reconstructed"},
        "choices": ["M.H. case study: M.H.'s sigma up to 0.09 s, then the printed 29.6 deg (0.10-0.20 s) and 29.4 deg (0.30 s); the spline undershoots slightly after 0.09 s as a spline through these knots does."],
    },
}


def main():
    for key, m in MODELS.items():
        posture = {"alpha": COMMON["alpha"], "theta": COMMON["theta"], "sigma": m["sigma"],
                   "lambda": COMMON["lambda"], "phi": COMMON["phi"]}
        doc = {
            "name": m["name"],
            "id": key,
            "source": "thesis 5.2.3.c, Fig. 33, Table 7, postures of 5.4.3.a and chapter 4; knots reconstructed where the thesis copy prints none (see reconstruction); written by make_flight_models.py",
            "thesis_reference_name": m["reference"],
            "implied_areas_model": m["implied"],
            "initial_state": {"CGx": m["CGx"], "CGy": m["CGy"], "Vx": 25.02, "Vy": -2.32, "beta_deg": -5.3,
                              "source": "Table 7 (thesis 5.2.3.c): CoG with the ankle at x = 0; take-off speed 25 m/s parallel and 2.5 m/s normal to the in-run"},
            "posture": posture,
            "reconstruction": SHARED_CHOICES + m["choices"],
        }
        with open(os.path.join(HERE, key + ".json"), "w") as f:
            json.dump(doc, f, indent=1, ensure_ascii=False)
            f.write("\n")
    print("wrote", ", ".join(k + ".json" for k in MODELS))


if __name__ == "__main__":
    main()
