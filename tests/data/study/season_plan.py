#!/usr/bin/python3
"""The plan of a synthetic season for `skjump synth` + `skjump analyze --db` (tests/study_pipeline_test.sh).

12 athletes x 3 rounds. Each athlete has a take-off style: a posture preset (hip_large, hip_small,
mh in turn, so a median split by epsilon at 0 m separates them), a force-production style
(F2/F1 from 1.05 to 1.5 across athletes, +-0.02 between rounds), a Vmax of 2.15-2.36 m/s, an
edge speed, height and body mass. The distance jumped is a stand-in relation of these (the
video ends 5 m after the edge, so no measured distance exists): 80 m + 6 m per m/s of edge speed
and of Vmax above the means + 0.2 m per degree of the preset's hip angle above 120 + noise.
Deterministic (seeded).

usage: season_plan.py [--athletes 12] [--rounds 3] [--seed 11]   (CSV on stdout)
"""
import argparse
import random

NAMES = ["A.H.", "H.M.", "H.S.", "J.N.", "K.F.", "K.S.", "K.Y.", "M.H.", "M.S.", "N.K.", "N.Y.", "T.O'<b>&Co"]
PRESETS = ["hip_large", "hip_small", "mh"]
EPSILON_0M = {"hip_large": 126.0, "hip_small": 113.7, "mh": 133.0}  # the presets' hip angle at the edge


def main():
    parser = argparse.ArgumentParser()
    parser.add_argument("--athletes", type=int, default=12)
    parser.add_argument("--rounds", type=int, default=3)
    parser.add_argument("--seed", type=int, default=11)
    args = parser.parse_args()
    rng = random.Random(args.seed)
    print("folder,id,athlete,round,date,seed,posture,f2_f1,vmax,speed,height,body_mass,distance")
    for a in range(args.athletes):
        name = NAMES[a] if a < len(NAMES) else "Athlete %03d" % a
        posture = PRESETS[a % len(PRESETS)]
        f2_f1 = 1.05 + 0.45 * a / max(1, args.athletes - 1)
        # the mh take-off with a late, strong push needs a fast extension (a lower Vmax needs a crouch no jumper holds)
        vmax = (2.30 + 0.06 * rng.random()) if posture == "mh" else (2.15 + 0.2 * rng.random())
        speed = 23.0 + 0.8 * rng.random()
        height = round(1.66 + 0.12 * rng.random(), 3)
        body_mass = round(56 + 10 * rng.random(), 1)
        for r in range(1, args.rounds + 1):
            trial_f2_f1 = min(1.5, max(1.03, f2_f1 + rng.uniform(-0.02, 0.02)))
            trial_vmax = vmax + rng.uniform(-0.03, 0.03)
            trial_speed = speed + rng.uniform(-0.1, 0.1)
            distance = round(80 + 6 * (trial_speed - 23.4) + 6 * (trial_vmax - 2.25)
                             + 0.2 * (EPSILON_0M[posture] - 120) + rng.gauss(0, 1.5), 1)
            print("%02d_r%d,season/%02d/r%d,%s,%d,2026-01-%02d,%d,%s,%.4f,%.4f,%.3f,%.3f,%.1f,%.1f" % (
                a, r, a, r, '"%s"' % name if "," in name else name, r, 10 + r, 100 * a + r, posture, trial_f2_f1,
                trial_vmax, trial_speed, height, body_mass, distance))


if __name__ == "__main__":
    main()
