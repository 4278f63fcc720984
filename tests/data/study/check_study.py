#!/usr/bin/python3
"""Recomputes `skjump study`'s tables from its own CSV export of the trials with scipy, independently.

usage: check_study.py STUDY_DIR [--tolerance 1e-6]
Reads STUDY_DIR/trials.csv (every trial with every metric) and checks, to the tolerance
(|a - b| <= tol * max(1, |b|)):
  split_groups.csv       the median split of athletes by epsilon_0m (Hip_Large / Hip_Small)
  split_comparison.csv   group means, SDs, t-test, F-test, Welch, Mann-Whitney U, chosen p
  groups_longest_shortest.csv, groups_top_next.csv   per round (and all)
  correlations.csv       Pearson and Spearman with distance
  regressions.csv        linregress on athlete means and on trials
  athlete_means.csv, anova.csv, plsd.csv
Exits 1 on the first table with a mismatch, printing it; prints the number of values checked.
"""
import csv
import math
import sys

import numpy as np
from scipy import stats

TOL = 1e-6
checked = 0
failures = []


def read(path):
    with open(path, newline="") as f:
        return list(csv.DictReader(f))


def num(text):
    return float(text) if text not in ("", None) else math.nan


def close(actual, expected, what):
    global checked
    checked += 1
    a, e = num(actual) if isinstance(actual, str) else actual, expected
    if e is None or (isinstance(e, float) and not math.isfinite(e)):  # NaN and inf are written as empty cells
        if not (isinstance(a, float) and math.isnan(a)):
            failures.append("%s: expected empty, got %r" % (what, actual))
        return
    if isinstance(a, float) and math.isnan(a):
        failures.append("%s: expected %r, got empty" % (what, e))
        return
    if abs(a - e) > TOL * max(1.0, abs(e)):
        failures.append("%s: expected %.12g, got %.12g" % (what, e, a))


def mark(p):
    if p is None or math.isnan(p):
        return ""
    return "****" if p < 1e-4 else "***" if p < 1e-3 else "**" if p < 1e-2 else "*" if p < 0.05 else "N.S."


def compare(row, a, b, what, welch=False, f_alpha=0.05):
    a, b = [x for x in a if not math.isnan(x)], [x for x in b if not math.isnan(x)]
    close(row["n_a"], float(len(a)), what + " n_a")
    close(row["n_b"], float(len(b)), what + " n_b")
    close(row["mean_a"], float(np.mean(a)), what + " mean_a")
    close(row["mean_b"], float(np.mean(b)), what + " mean_b")
    close(row["sd_a"], float(np.std(a, ddof=1)), what + " sd_a")
    close(row["sd_b"], float(np.std(b, ddof=1)), what + " sd_b")
    const_a, const_b = min(a) == max(a), min(b) == max(b)
    if const_a and const_b:  # no spread at all: no test (skjump leaves them empty), U p = 1
        for key in ("t", "p_t", "F", "p_F", "p_welch"):
            close(row[key], math.nan, what + " " + key)
        close(row["p_U"], 1.0, what + " p_U")
        return
    t = stats.ttest_ind(a, b, equal_var=True)
    close(row["t"], float(t.statistic), what + " t")
    close(row["p_t"], float(t.pvalue), what + " p_t")
    w = stats.ttest_ind(a, b, equal_var=False)
    close(row["p_welch"], float(w.pvalue), what + " p_welch")
    va = 0.0 if const_a else np.var(a, ddof=1)
    vb = 0.0 if const_b else np.var(b, ddof=1)
    F = va / vb if vb > 0 else math.inf
    pF = 0.0 if vb == 0 else min(1.0, 2 * min(stats.f.cdf(F, len(a) - 1, len(b) - 1), stats.f.sf(F, len(a) - 1, len(b) - 1)))
    close(row["F"], float(F), what + " F")
    close(row["p_F"], float(pF), what + " p_F")
    u = stats.mannwhitneyu(a, b, method="auto")
    close(row["U"], float(u.statistic), what + " U")
    close(row["p_U"], float(u.pvalue), what + " p_U")
    test, p = "t", t.pvalue
    if pF < f_alpha:
        test, p = ("Welch", w.pvalue) if welch else ("U", u.pvalue)
    if row["test"] != test:
        failures.append("%s: test %s, expected %s" % (what, row["test"], test))
    close(row["p"], float(p), what + " p")
    if row["mark"] != mark(p):
        failures.append("%s: mark %r, expected %r" % (what, row["mark"], mark(p)))


def main():
    global TOL
    out = sys.argv[1]
    if "--tolerance" in sys.argv:
        TOL = float(sys.argv[sys.argv.index("--tolerance") + 1])
    trials = read(out + "/trials.csv")
    metrics = [c for c in trials[0].keys() if c not in ("trial", "athlete", "date", "hill")]
    values = {m: np.array([num(t[m]) for t in trials]) for m in metrics}
    athletes = []
    for t in trials:
        if t["athlete"] not in athletes:
            athletes.append(t["athlete"])
    index_of = {a: [i for i, t in enumerate(trials) if t["athlete"] == a] for a in athletes}

    def athlete_mean(a, m):
        v = values[m][index_of[a]]
        v = v[~np.isnan(v)]
        return float(np.mean(v)) if len(v) else math.nan

    # --- median split by epsilon_0m ---
    split = [(a, athlete_mean(a, "epsilon_0m")) for a in athletes]
    split = [s for s in split if not math.isnan(s[1])]
    split = sorted(split, key=lambda s: -s[1])
    half = len(split) // 2
    large, small = [s[0] for s in split[:half]], [s[0] for s in split[len(split) - half:]]
    groups = read(out + "/split_groups.csv")
    for i, row in enumerate(groups):
        if row["athlete"] != split[i][0]:
            failures.append("split_groups row %d: athlete %s, expected %s" % (i, row["athlete"], split[i][0]))
        close(row["epsilon_0m"], split[i][1], "split_groups epsilon_0m")
        expected = "Hip_Large" if split[i][0] in large else "Hip_Small" if split[i][0] in small else ""
        if row["group"] != expected:
            failures.append("split_groups %s: group %s, expected %s" % (row["athlete"], row["group"], expected))
    rows = read(out + "/split_comparison.csv")
    for row in rows:
        m = row["metric"]
        compare(row, [athlete_mean(a, m) for a in large], [athlete_mean(a, m) for a in small], "split " + m)
    report("split", len(rows))

    # --- longest/shortest and top/next ---
    rounds = sorted({int(float(t["round"])) for t in trials if t["round"] != ""})
    for name, size, top in (("groups_longest_shortest", 10, False), ("groups_top_next", 5, True)):
        table = read(out + "/%s.csv" % name)
        by_key = {(r["round"], r["metric"]): r for r in table}
        for rnd in rounds + [0]:
            idx = [i for i, t in enumerate(trials) if (rnd == 0 or (t["round"] != "" and int(float(t["round"])) == rnd))
                   and not math.isnan(values["distance"][i])]
            idx = sorted(idx, key=lambda i: -values["distance"][i])
            k = min(size, len(idx) // 2)
            if k < 2:
                continue
            a_idx = idx[:k]
            b_idx = idx[k:2 * k] if top else idx[len(idx) - k:]
            for m in metrics:
                key = ("all" if rnd == 0 else str(rnd), m)
                a = [x for x in values[m][a_idx] if not math.isnan(x)]
                b = [x for x in values[m][b_idx] if not math.isnan(x)]
                if len(a) < 2 or len(b) < 2:
                    if key in by_key:
                        failures.append("%s %s: row present without data" % (name, key))
                    continue
                if key not in by_key:
                    failures.append("%s: missing row %s" % (name, key))
                    continue
                compare(by_key[key], a, b, "%s %s" % (name, key))
        report(name, len(table))

    # --- correlations with distance ---
    table = read(out + "/correlations.csv")
    for row in table:
        m = row["metric"]
        rnd = 0 if row["round"] == "all" else int(row["round"])
        mask = ~np.isnan(values[m]) & ~np.isnan(values["distance"])
        if rnd:
            mask &= values["round"] == rnd
        x, y = values[m][mask], values["distance"][mask]
        close(row["n"], float(len(x)), "corr n " + m)
        r = stats.pearsonr(x, y)
        close(row["pearson_r"], float(r[0]), "pearson r %s %s" % (m, rnd))
        close(row["pearson_p"], float(r[1]), "pearson p %s %s" % (m, rnd))
        s = stats.spearmanr(x, y)
        close(row["spearman_rho"], float(s.correlation), "spearman %s %s" % (m, rnd))
        close(row["spearman_p"], float(s.pvalue), "spearman p %s %s" % (m, rnd))
    report("correlations", len(table))

    # --- regressions ---
    table = read(out + "/regressions.csv")
    for row in table:
        if row["unit"] == "athletes":
            x = np.array([athlete_mean(a, row["x"]) for a in athletes])
            y = np.array([athlete_mean(a, row["y"]) for a in athletes])
        else:
            x, y = values[row["x"]], values[row["y"]]
        mask = ~np.isnan(x) & ~np.isnan(y)
        lr = stats.linregress(x[mask], y[mask])
        for key, value in (("slope", lr.slope), ("intercept", lr.intercept), ("r", lr.rvalue), ("p", lr.pvalue)):
            close(row[key], float(value), "regression %s %s %s" % (row["x"], row["y"], key))
    report("regressions", len(table))

    # --- athlete means, ANOVA, PLSD ---
    table = read(out + "/athlete_means.csv")
    for row in table:
        idx = index_of.get(row["athlete"], list(range(len(trials))))
        for col in row:
            if col.endswith("_mean") or col.endswith("_sd"):
                m = col.rsplit("_", 1)[0]
                v = values[m][idx]
                v = v[~np.isnan(v)]
                expected = (float(np.mean(v)) if len(v) else math.nan) if col.endswith("_mean") else \
                    (float(np.std(v, ddof=1)) if len(v) > 1 else math.nan)
                close(row[col], expected, "athlete_means %s %s" % (row["athlete"], col))
    report("athlete_means", len(table))
    table = read(out + "/anova.csv")
    for row in table:
        names = row["athletes"].split(";")
        g = [[x for x in values[row["metric"]][index_of[a]] if not math.isnan(x)] for a in names]
        r = stats.f_oneway(*g)
        close(row["F"], float(r.statistic), "anova F")
        close(row["p"], float(r.pvalue), "anova p")
        n_total = sum(len(x) for x in g)
        mse = sum(((np.array(x) - np.mean(x)) ** 2).sum() for x in g) / (n_total - len(g))
        for prow in read(out + "/plsd.csv"):
            if prow["metric"] != row["metric"]:
                continue
            ga = g[names.index(prow["athlete_a"])]
            gb = g[names.index(prow["athlete_b"])]
            se = math.sqrt(mse * (1 / len(ga) + 1 / len(gb)))
            t = (np.mean(ga) - np.mean(gb)) / se
            close(prow["t"], float(t), "plsd t")
            close(prow["p"], float(2 * stats.t.sf(abs(t), n_total - len(g))), "plsd p")
            close(prow["plsd"], float(stats.t.ppf(0.975, n_total - len(g)) * se), "plsd crit")
    report("anova", len(table))

    print("checked %d values against scipy %s" % (checked, __import__("scipy").__version__))
    if failures:
        print("\n".join(failures[:30]))
        print("%d mismatches" % len(failures))
        sys.exit(1)


def report(name, rows):
    print("%-26s %4d rows, %d mismatches so far" % (name, rows, len(failures)))


if __name__ == "__main__":
    main()
