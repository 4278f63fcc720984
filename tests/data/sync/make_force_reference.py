#!/usr/bin/python3
"""Reference force-plate recordings and their metrics, for sync/ tests.

Run with Debian's python3 (numpy + scipy):  /usr/bin/python3 make_force_reference.py
Writes next to itself:
  force_2000.csv, force_1000.csv              noise-free recordings (t,Fa,pc12,pc10,pc6,pc0)
  force_2000_noisy.csv, force_1000_noisy.csv  the same with load-cell noise, ski vibration,
                                              photocell noise and contact bounce
  reference.json                              per rate: "method" = the docs/force_metrics.md method applied
                                              to the noise-free recording (scipy filtfilt),
                                              "physical" = from the generated motion,
                                              "photocells_exact" = the true switch instants

The motion: the ankle runs down the Hakuba in-run (geometry read from
data/hills/hakuba_k90_takeoff.json, nothing hard-coded) with constant along-track acceleration,
so the photocell-based constant-speed s(t) of the method is only an approximation. The
athlete's normal CoG acceleration a(t) is zero (holding the in-run position) until a small dip
on the curve, then the push; the normal force is N = m (g cos(slope) + v^2/r + a), falling to
zero over the last 35 ms before the edge (the take-off); the plate sees N times the loading
ramp as the skis come onto it (raised cosine, 15 ms, from s = 9.65 m).

This is an independent implementation (Python, scipy) of the definitions in
sync/force_analysis.h, written from docs/force_metrics.md, used to check the C++ code.
"""
import json
import math
import os

import numpy as np
from scipy.signal import butter, filtfilt

HERE = os.path.dirname(os.path.abspath(__file__))
ROOT = os.path.abspath(os.path.join(HERE, "..", "..", ".."))
HILL = json.load(open(os.path.join(ROOT, "data", "hills", "hakuba_k90_takeoff.json")))

G = 9.81
MASS = 72.1            # kg, total with equipment (thesis Table 6: 61.6 + 10.5)
V_EDGE = 23.6          # m/s along the track at the edge
A_TRACK = 0.3          # m/s^2 along the track
T0_RECORDER = 0.81234  # s: the recorder's clock at the 0 m photocell (between samples)
DURATION = 1.5         # s of recording from recorder time 0
CUT_LENGTH = 0.25      # m: the beam stays cut while the ankle is within this distance past it
PHOTOCELLS = HILL["photocells_s"]["experiment_2"]  # [0, 6, 10, 12]


def slope_deg(s):
    pieces = HILL["profile"]
    for i, p in enumerate(pieces):
        if s > p["s_to"] or i == len(pieces) - 1:
            if p["kind"] == "line":
                return p["slope"]
            return p["slope_to"] + math.degrees((s - p["s_to"]) / p["radius"])
    raise ValueError


def radius(s):
    pieces = HILL["profile"]
    for i, p in enumerate(pieces):
        if s > p["s_to"] or i == len(pieces) - 1:
            return p["radius"] if p["kind"] == "arc" else math.inf
    raise ValueError


def time_at(s):
    """Time (0 at the edge) when the ankle is at s: s(t) = -(V_EDGE t + A_TRACK t^2 / 2)."""
    return (-V_EDGE + math.sqrt(V_EDGE ** 2 - 2 * A_TRACK * s)) / A_TRACK


def s_at(t):
    return -(V_EDGE * t + 0.5 * A_TRACK * t * t)


def hann_bump(t, t0, t1):
    x = np.clip((t - t0) / (t1 - t0), 0, 1)
    return np.sin(np.pi * x) ** 2


def smoothstep(t, t0, t1):
    x = np.clip((t - t0) / (t1 - t0), 0, 1)
    return 0.5 - 0.5 * np.cos(np.pi * x)


def push_acceleration(t):
    """The athlete's own normal acceleration before the release."""
    dip = -2.0 * hann_bump(t, time_at(9.0), time_at(6.6))
    push = 12.0 * smoothstep(t, time_at(7.0), time_at(2.5))
    return dip + push


T_RELEASE = 0.035  # s: the normal force falls to zero over this time before the edge


def normal_force_per_kg(t):
    """Total normal force on the skis per kg (the in-run and the plate together)."""
    t = np.asarray(t, dtype=float)
    s = s_at(t)
    speed = V_EDGE + A_TRACK * t
    slope = np.radians(np.vectorize(slope_deg)(s))
    r = np.vectorize(radius)(s)
    centrifugal = np.where(np.isfinite(r), speed ** 2 / np.where(np.isfinite(r), r, 1.0), 0.0)
    n = G * np.cos(slope) + centrifugal + push_acceleration(t)
    release = np.where(t < -T_RELEASE, 1.0, np.cos(0.5 * np.pi * np.clip((t + T_RELEASE) / T_RELEASE, 0, 1)) ** 2)
    return np.where(t < 0, n * release, 0.0), G * np.cos(slope) + centrifugal


T_RAMP = time_at(9.65)
RAMP = 0.015


def loading(t):
    return smoothstep(t, T_RAMP, T_RAMP + RAMP) * (t < 0)


def recording(rate, noisy, rng):
    k = np.arange(int(round(DURATION * rate)))
    t_rec = k / rate
    t = t_rec - T0_RECORDER
    n, _ = normal_force_per_kg(t)
    fa = MASS * n * loading(t)
    columns = {"t": t_rec, "Fa": fa}
    for s in sorted(PHOTOCELLS, reverse=True):
        t_cut, t_release = time_at(s), time_at(s - CUT_LENGTH)
        v = np.where((t >= t_cut) & (t < t_release), 0.05, 5.0)
        if noisy:
            v = v + rng.normal(0, 0.02, v.size)
            first = int(np.argmax(t >= t_cut))
            last = int(np.argmax(t >= t_release))
            v[first + 1] = 4.95  # contact bounce right after the cut
            v[last + 1] = 0.1    # and after the release
        columns["pc%g" % s] = v
    if noisy:
        vibration = 25.0 * np.sin(2 * np.pi * 45.0 * t + 0.3) * loading(t)
        fa = fa + vibration + rng.normal(0, 6.0, fa.size)
        columns["Fa"] = fa
    return columns


def write_csv(path, columns, rate):
    names = ["t", "Fa"] + ["pc%g" % s for s in sorted(PHOTOCELLS, reverse=True)]
    with open(path, "w") as out:
        out.write(",".join(names) + "\n")
        for i in range(columns["t"].size):
            cells = ["%.6f" % columns["t"][i], "%.4f" % columns["Fa"][i]]
            cells += ["%.4g" % columns[n][i] for n in names[2:]]
            out.write(",".join(cells) + "\n")


def read_csv(path):
    data = np.genfromtxt(path, delimiter=",", names=True)
    return {name: np.asarray(data[name], dtype=float) for name in data.dtype.names}


# ---- the method of docs/force_metrics.md, on a recording -----------------------------------------

def detect_cut(t, v):
    idle = np.median(v)
    med3 = np.median(np.stack([v[:-2], v[1:-1], v[2:]]), axis=0)
    low, high = med3.min(), med3.max()
    extreme = low if idle - low >= high - idle else high
    x = (v - idle) / (extreme - idle)
    k = int(np.argmax(x > 0.7))
    while k > 0 and x[k - 1] > 0.5:
        k -= 1
    return t[k - 1] + (0.5 - x[k - 1]) / (x[k] - x[k - 1]) * (t[k] - t[k - 1])


class Track:
    def __init__(self, cells):  # [(s, t)] any order
        self.cells = sorted(cells, reverse=True)

    def segment(self, t):
        for i in range(len(self.cells) - 2):
            if t < self.cells[i + 1][1]:
                return i
        return len(self.cells) - 2

    def speed_of(self, i):
        (s0, t0), (s1, t1) = self.cells[i], self.cells[i + 1]
        return (s0 - s1) / (t1 - t0)

    def s(self, t):
        i = self.segment(t)
        return self.cells[i][0] - self.speed_of(i) * (t - self.cells[i][1])

    def speed(self, t):
        return self.speed_of(self.segment(t))

    def time_at(self, s):
        i = 0
        while i + 2 < len(self.cells) and s < self.cells[i + 1][0]:
            i += 1
        return self.cells[i][1] + (self.cells[i][0] - s) / self.speed_of(i)


def window(t, y, ta, tb):
    inside = (t > ta) & (t < tb)
    tt = np.concatenate([[ta], t[inside], [tb]])
    yy = np.concatenate([[np.interp(ta, t, y)], y[inside], [np.interp(tb, t, y)]])
    return tt, yy


def cumtrapz0(x, y):
    out = np.zeros_like(y)
    out[1:] = np.cumsum(0.5 * (y[1:] + y[:-1]) * np.diff(x))
    return out


def crossing(t, y, k, level):
    a, b = y[k] - level, y[k + 1] - level
    return t[k] + a / (a - b) * (t[k + 1] - t[k])


def method(columns, rate):
    t_rec = columns["t"]
    cells = {s: detect_cut(t_rec, columns["pc%g" % s]) for s in PHOTOCELLS}
    t_pc0 = cells[0.0]
    t = t_rec - t_pc0
    track = Track([(s, c - t_pc0) for s, c in cells.items()])
    m = MASS
    out = {"photocells": {"pc%g" % s: c - t_pc0 for s, c in cells.items()}, "recorder_time_of_pc0": t_pc0}
    speeds = {}
    for i in range(len(track.cells) - 1):
        speeds["v_%g_%g" % (track.cells[i][0], track.cells[i + 1][0])] = track.speed_of(i)
    out["speeds"] = speeds

    b, a = butter(2, 50.0 / (rate / 2))
    f1 = filtfilt(b, a, columns["Fa"])
    t6 = track.time_at(6.0)
    tt, yy = window(t, f1, t6, 0.0)
    integral = np.trapz(yy, tt)
    samples = (t >= t6) & (t <= 0.0)
    out["F_mean_6_0"] = f1[samples].mean() / m
    out["I_6_0"] = (integral - m * G * (0.0 - t6)) / m
    out["Fz_peak"] = f1[samples].max() / m

    b, a = butter(2, 20.0 / (rate / 2))
    f = filtfilt(b, a, columns["Fa"])
    s = np.array([track.s(x) for x in t])
    speed = np.array([track.speed(x) for x in t])
    slope = np.radians([slope_deg(x) for x in s])
    r = np.array([radius(x) for x in s])
    centrifugal = np.where(np.isfinite(r), speed ** 2 / np.where(np.isfinite(r), r, 1.0), 0.0)
    net = f - m * G * np.cos(slope) - m * centrifugal

    arcs = [p for p in HILL["profile"] if p["kind"] == "arc"]
    curve_from, curve_to = arcs[0]["s_from"], arcs[-1]["s_to"]
    plate_start = HILL["force_plate"]["s_start"]
    def sample_max(ta, tb):
        return f[(t >= ta) & (t <= tb)].max()

    out["Fmax1"] = sample_max(track.time_at(curve_from), track.time_at(curve_to)) / m
    out["Fmax2"] = sample_max(track.time_at(curve_to), track.time_at(0.0)) / m
    out["F2_F1"] = out["Fmax2"] / out["Fmax1"]

    # Ts: steepest point of the first rise through half the curve-part median force.
    t10, tc = track.time_at(plate_start), track.time_at(curve_to)
    settle = t10 + 0.3 * (tc - t10)
    plateau = np.median(f[(t >= settle) & (t <= tc)])
    dt = 1.0 / rate
    k = int(np.searchsorted(t, t10 - 0.1, side="right"))
    while f[k] < 0.5 * plateau:
        k += 1
    d1 = lambda i: (f[i + 1] - f[i - 1]) / (2 * dt)
    d2 = lambda i: (f[i + 1] - 2 * f[i] + f[i - 1]) / dt ** 2
    while d1(k + 1) > d1(k):
        k += 1
    while d1(k - 1) > d1(k):
        k -= 1
    ts = None
    for j in (k - 1, k):
        if d2(j) > 0 >= d2(j + 1):
            ts = t[j] + d2(j) / (d2(j) - d2(j + 1)) * dt
            break
    out["Ts_t"] = ts
    out["Ts_s"] = track.s(ts)

    after = t > ts
    tt = np.concatenate([[ts], t[after]])
    acc = np.concatenate([[np.interp(ts, t, net)], net[after]]) / m
    v = cumtrapz0(tt, acc)
    dcg = cumtrapz0(tt, v)
    on = (tt > ts) & (tt <= min(t[-1], 0.5))
    out["Vmax"] = v[on].max()
    before_edge = (tt > ts) & (tt < 0.0)
    d0 = np.interp(0.0, tt, dcg)
    out["DCG_0m"] = d0
    dmin, tmin, imin = 0.0, ts, None
    for idx in np.nonzero(before_edge)[0]:
        if dcg[idx] < dmin:
            dmin, tmin, imin = dcg[idx], tt[idx], idx
    if d0 < dmin:
        dmin, tmin = d0, 0.0
    elif imin is not None and imin > 1:
        if v[imin - 1] < 0 <= v[imin]:
            tmin = crossing(tt, v, imin - 1, 0.0)
        elif v[imin] < 0 <= v[imin + 1]:
            tmin = crossing(tt, v, imin, 0.0)
    out["DCG_min"], out["T1"] = dmin, tmin

    w = m * G
    k = int(np.searchsorted(t, ts, side="right")) - 1
    if f[k] >= w:
        while f[k] >= w:
            k -= 1
    else:
        while f[k + 1] < w:
            k += 1
    out["takeoff_start_t"] = crossing(t, f, k, w)
    falls = [j for j in range(k + 1, t.size - 1) if t[j] <= 0.5 and f[j] >= w > f[j + 1]]
    out["takeoff_end_t"] = crossing(t, f, falls[-1], w)
    out["centrifugal_reference"] = track.speed(track.time_at(0.5 * (curve_from + curve_to))) ** 2 / radius(
        0.5 * (curve_from + curve_to))
    return out


def physical():
    """The same quantities from the generated motion itself (fine time grid, no filter)."""
    t = np.arange(-0.8, 0.6, 1e-5)
    n, support = normal_force_per_kg(t)
    fa = MASS * n * loading(t)
    acc = np.where(t < 0, n - support, -G * np.cos(np.radians(slope_deg(0.0))))
    v = cumtrapz0(t, acc)
    dcg = cumtrapz0(t, v)
    s = s_at(t)
    arcs = [p for p in HILL["profile"] if p["kind"] == "arc"]
    curve_to = arcs[-1]["s_to"]
    plate = (s <= HILL["force_plate"]["s_start"]) & (s >= 0)
    out = {}
    out["Fmax1"] = fa[plate & (s >= curve_to)].max() / MASS
    out["Fmax2"] = fa[plate & (s <= curve_to)].max() / MASS
    out["F2_F1"] = out["Fmax2"] / out["Fmax1"]
    out["Vmax"] = v.max()
    before = t < 0
    i = int(np.argmin(dcg[before]))
    out["DCG_min"] = dcg[before][i]
    out["T1"] = t[before][i]
    out["DCG_0m"] = float(np.interp(0.0, t, dcg))
    w6 = (t >= time_at(6.0)) & (t <= 0)
    out["F_mean_6_0"] = fa[w6].mean() / MASS  # a fine grid: the mean of samples is the time average
    out["Fz_peak"] = fa[w6].max() / MASS
    out["I_6_0"] = np.trapz(fa[w6] - MASS * G, t[w6]) / MASS
    return out


def main():
    rng = np.random.default_rng(20240611)
    reference = {"mass": MASS, "g": G, "source": "make_force_reference.py", "physical": physical()}
    for rate in (2000, 1000):
        clean = recording(rate, False, rng)
        noisy = recording(rate, True, rng)
        write_csv(os.path.join(HERE, "force_%d.csv" % rate), clean, rate)
        write_csv(os.path.join(HERE, "force_%d_noisy.csv" % rate), noisy, rate)
        # The method runs on the file as written (rounded to its printed digits).
        reference[str(rate)] = {"method": method(read_csv(os.path.join(HERE, "force_%d.csv" % rate)), rate)}
    reference["photocells_exact"] = {"pc%g" % s: time_at(s) for s in PHOTOCELLS}
    reference["recorder_time_of_pc0"] = T0_RECORDER
    with open(os.path.join(HERE, "reference.json"), "w") as out:
        json.dump(reference, out, indent=2, default=float)
        out.write("\n")


if __name__ == "__main__":
    main()
