"""A world landmark file (frame,<name>_x,<name>_y of the seven landmarks) of N frames at 240 Hz:
a body drifting and wobbling smoothly, for the memory and time of kinematics on long files
(tests/kinematics_rows_test.sh, scripts/bench_kinematics_rows.sh).
Usage: make_long_landmarks.py N OUT.csv"""
import math, sys
n = int(sys.argv[1]); out = open(sys.argv[2], "w")
names = ["shoulder", "hip", "knee", "ankle", "toe", "ski_tip", "ski_tail"]
off = [(0.1, 1.2), (-0.1, 0.8), (0.2, 0.45), (0, 0.05), (0.2, 0), (1.6, -0.1), (-0.9, -0.1)]
out.write("frame," + ",".join(f"{m}_x,{m}_y" for m in names) + "\n")
for r in range(n):
    t = r / 240.0
    bx, by = -3 + 0.002 * (r % 5000), 0.3 * math.sin(0.5 * t)
    cells = []
    for i, (ox, oy) in enumerate(off):
        w = 0.05 * math.sin(2 * math.pi * (1 + 0.3 * i) * t)
        cells.append(f"{bx + ox + w:.5f},{by + oy - w:.5f}")
    out.write(f"{r}," + ",".join(cells) + "\n")
