#!/usr/bin/env python3
"""Compares a tracked landmark file with `skjump synth` truth (truth/frames.csv).

usage: compare_landmarks.py TRACKED.csv TRUTH_FRAMES.csv [--names a,b,...] [--rms R] [--max M]
       [--no-flag-visible] [--flag-hidden NAME ...] [--low-quality NAME] [--report FILE]

Errors are measured over frames where the truth marks the landmark visible and the tracker
gives coordinates with q >= 0.5. Checks (exit 1 when one fails):
  --rms / --max          RMS and maximum error (px) over those points, every named landmark together;
  --no-flag-visible      no visible point is flagged (q < 0.5) or missing;
  --flag-hidden NAME     every frame where NAME is hidden (truth visible = 0) is flagged or missing;
  --low-quality NAME     NAME is flagged (q < 0.5) in every tracked frame.
Written with the standard library only (csv, math) so it runs anywhere.
"""
import argparse
import csv
import math
import sys


def read(path):
    with open(path, newline="") as f:
        rows = [r for r in csv.reader(line for line in f if not line.startswith("#"))]
    header, body = rows[0], rows[1:]
    table = {}
    for r in body:
        d = dict(zip(header, r))
        table[int(float(d["frame"]))] = d
    return header, table


def num(d, key):
    v = d.get(key, "")
    try:
        return float(v) if v not in ("", "nan", "NaN") else math.nan
    except ValueError:
        return math.nan


def main():
    p = argparse.ArgumentParser()
    p.add_argument("tracked")
    p.add_argument("truth")
    p.add_argument("--names", default="shoulder,hip,knee,ankle,toe,ski_tip,ski_tail")
    p.add_argument("--rms", type=float)
    p.add_argument("--max", type=float)
    p.add_argument("--no-flag-visible", action="store_true")
    p.add_argument("--flag-hidden", action="append", default=[])
    p.add_argument("--low-quality", action="append", default=[])
    p.add_argument("--report")
    p.add_argument("--border", type=float, default=0.0,
                   help="points whose truth lies within this many px of the image border are not counted by "
                        "--no-flag-visible / --flag-hidden (a marker cut by the border); needs --camera")
    p.add_argument("--hidden-margin", type=int, default=0,
                   help="--flag-hidden does not count the hidden frames within this many frames of one where the "
                        "landmark is visible (emerging from behind the barrier, part of it is already seen)")
    p.add_argument("--camera", help="truth/camera.json (image width and height) for --border")
    a = p.parse_args()
    _, tracked = read(a.tracked)
    _, truth = read(a.truth)
    names = a.names.split(",")
    size = None
    if a.border > 0:
        import json
        cam = json.load(open(a.camera))
        cam = cam.get("camera", cam)
        size = tuple(float(x) for x in cam["image_size"]) if "image_size" in cam else (float(cam["width"]), float(cam["height"]))

    def at_border(t, name):
        if size is None:
            return False
        u, v = num(t, name + "_u"), num(t, name + "_v")
        near = lambda x, edge: abs(x - edge) < a.border
        return near(u, -0.5) or near(v, -0.5) or near(u, size[0] - 0.5) or near(v, size[1] - 0.5)
    failures = []
    sq, n, worst, flagged_visible, per = 0.0, 0, 0.0, [], {}
    for name in names:
        s2, k, mx = 0.0, 0, 0.0
        for frame, t in truth.items():
            if frame not in tracked:
                continue
            d = tracked[frame]
            visible = num(t, name + "_visible") == 1
            u, v, q = num(d, name + "_u"), num(d, name + "_v"), num(d, name + "_q")
            ok = not math.isnan(u) and (math.isnan(q) or q >= 0.5)
            if visible and not ok and not at_border(t, name):
                flagged_visible.append((name, frame))
            if visible and ok:
                e = math.hypot(u - num(t, name + "_u"), v - num(t, name + "_v"))
                s2 += e * e
                k += 1
                mx = max(mx, e)
        per[name] = (math.sqrt(s2 / k) if k else math.nan, mx, k)
        sq += s2
        n += k
        worst = max(worst, mx)
    rms = math.sqrt(sq / n) if n else math.inf
    lines = ["landmark   rms_px  max_px  points"]
    for name in names:
        r, m, k = per[name]
        lines.append(f"{name:9s} {r:7.3f} {m:7.3f} {k:7d}")
    lines.append(f"all       {rms:7.3f} {worst:7.3f} {n:7d}")
    lines.append(f"visible points flagged or missing: {len(flagged_visible)} {flagged_visible[:10]}")
    if n == 0 and (a.rms is not None or a.max is not None):
        failures.append("no point compared")
    if a.rms is not None and not rms <= a.rms:
        failures.append(f"RMS {rms:.3f} px > {a.rms}")
    if a.max is not None and not worst <= a.max:
        failures.append(f"max {worst:.3f} px > {a.max}")
    if a.no_flag_visible and flagged_visible:
        failures.append(f"{len(flagged_visible)} visible points flagged or missing")
    for name in a.flag_hidden:
        hidden = [f for f, t in truth.items() if f in tracked and num(t, name + "_visible") == 0 and not at_border(t, name)]
        near_visible = lambda f: any(num(truth[g], name + "_visible") == 1 for g in range(f - a.hidden_margin, f + a.hidden_margin + 1)
                                     if g in truth)
        hidden = [f for f in hidden if a.hidden_margin == 0 or not near_visible(f)]
        wrong = [f for f in hidden if not (math.isnan(num(tracked[f], name + "_u")) or num(tracked[f], name + "_q") < 0.5)]
        lines.append(f"{name} hidden in {len(hidden)} frames, unflagged there: {len(wrong)} {wrong[:10]}")
        if not hidden:
            failures.append(f"{name} is never hidden: the check cannot tell anything")
        if wrong:
            failures.append(f"{name} hidden but not flagged in {len(wrong)} frames")
    for name in a.low_quality:
        frames = [f for f, d in tracked.items() if not math.isnan(num(d, name + "_u"))]
        high = [f for f in frames if num(tracked[f], name + "_q") >= 0.5]
        lines.append(f"{name}: {len(frames)} frames with coordinates, {len(high)} of them with q >= 0.5")
        if high:
            failures.append(f"{name} reported with q >= 0.5 in {len(high)} frames")
    text = "\n".join(lines)
    print(text)
    if a.report:
        with open(a.report, "w") as f:
            f.write(text + "\n")
    for f in failures:
        print("FAIL:", f, file=sys.stderr)
    return 1 if failures else 0


if __name__ == "__main__":
    sys.exit(main())
