#!/usr/bin/python3
"""Reference values for study/statistics.cpp, computed with Debian's scipy (independent tool).

Run:  /usr/bin/python3 tests/data/study/make_stats_reference.py > tests/data/study/stats_reference.json
The cases use fixed data (seeded numpy draws, plus hand-made cases with ties), so the file
is reproducible. study/statistics_test.cpp compares every value to 1e-9 (relative).
"""
import json
import sys

import numpy as np
import scipy
from scipy import stats


def f_test(a, b):
    va, vb = np.var(a, ddof=1), np.var(b, ddof=1)
    F = va / vb
    d1, d2 = len(a) - 1, len(b) - 1
    p = 2 * min(stats.f.cdf(F, d1, d2), stats.f.sf(F, d1, d2))
    return {"F": F, "df1": d1, "df2": d2, "p": min(1.0, p)}


def plsd(groups, alpha=0.05):
    k = len(groups)
    N = sum(len(g) for g in groups)
    means = [np.mean(g) for g in groups]
    ss_within = sum(((np.asarray(g) - np.mean(g)) ** 2).sum() for g in groups)
    df = N - k
    mse = ss_within / df
    tcrit = stats.t.ppf(1 - alpha / 2, df)
    pairs = []
    for i in range(k):
        for j in range(i + 1, k):
            se = np.sqrt(mse * (1 / len(groups[i]) + 1 / len(groups[j])))
            t = (means[i] - means[j]) / se
            pairs.append({"i": i, "j": j, "mean_difference": means[i] - means[j],
                          "plsd": tcrit * se, "t": t, "p": 2 * stats.t.sf(abs(t), df)})
    return mse, pairs


def two_groups(a, b):
    a, b = list(map(float, a)), list(map(float, b))
    out = {"a": a, "b": b,
           "mean_a": np.mean(a), "sd_a": np.std(a, ddof=1), "mean_b": np.mean(b), "sd_b": np.std(b, ddof=1)}
    r = stats.ttest_ind(a, b, equal_var=True)
    out["student"] = {"t": r.statistic, "df": len(a) + len(b) - 2, "p": r.pvalue}
    r = stats.ttest_ind(a, b, equal_var=False)
    va, vb = np.var(a, ddof=1) / len(a), np.var(b, ddof=1) / len(b)
    df = (va + vb) ** 2 / (va ** 2 / (len(a) - 1) + vb ** 2 / (len(b) - 1))
    out["welch"] = {"t": r.statistic, "df": df, "p": r.pvalue}
    out["f_test"] = f_test(a, b)
    out["u_normal"] = {"U": stats.mannwhitneyu(a, b, method="asymptotic").statistic,
                       "p": stats.mannwhitneyu(a, b, method="asymptotic").pvalue}
    has_ties = len(set(a + b)) < len(a + b)
    if not has_ties:
        r = stats.mannwhitneyu(a, b, method="exact")
        out["u_exact"] = {"U": r.statistic, "p": r.pvalue}
    r = stats.mannwhitneyu(a, b, method="auto")
    out["u_auto"] = {"U": r.statistic, "p": r.pvalue,
                     "exact": bool(min(len(a), len(b)) <= 8 and not has_ties)}
    return out


def correlation(x, y):
    x, y = list(map(float, x)), list(map(float, y))
    p = stats.pearsonr(x, y)
    s = stats.spearmanr(x, y)
    lr = stats.linregress(x, y)
    return {"x": x, "y": y, "pearson": {"r": p[0], "p": p[1]}, "spearman": {"r": s.correlation, "p": s.pvalue},
            "regression": {"slope": lr.slope, "intercept": lr.intercept, "r": lr.rvalue, "p": lr.pvalue,
                           "slope_stderr": lr.stderr, "intercept_stderr": lr.intercept_stderr},
            "ranks_x": list(stats.rankdata(x)), "median_x": float(np.median(x))}


def anova(groups):
    groups = [list(map(float, g)) for g in groups]
    r = stats.f_oneway(*groups)
    k, N = len(groups), sum(len(g) for g in groups)
    mse, pairs = plsd(groups)
    return {"groups": groups, "F": r.statistic, "p": r.pvalue, "df_between": k - 1, "df_within": N - k,
            "ms_within": mse, "pairs": pairs}


rng = np.random.default_rng(20240607)
cases = {"scipy_version": scipy.__version__, "two_groups": [], "correlations": [], "anova": []}
# Table 2-like: longest-10 vs shortest-10 (distance, force values)
cases["two_groups"].append(two_groups(np.round(rng.normal(87.9, 4.2, 10), 2), np.round(rng.normal(72.15, 1.84, 10), 2)))
cases["two_groups"].append(two_groups(np.round(rng.normal(19.48, 0.66, 10), 3), np.round(rng.normal(18.52, 0.57, 10), 3)))
# Table 3-like: top-5 vs next-5 with very different variances (exact U)
cases["two_groups"].append(two_groups(np.round(rng.normal(90.6, 4.55, 5), 2), np.round(rng.normal(85.2, 0.91, 5), 2)))
# Hip_Large vs Hip_Small (6 vs 6)
cases["two_groups"].append(two_groups(np.round(rng.normal(126.0, 4.8, 6), 2), np.round(rng.normal(113.7, 6.0, 6), 2)))
# unequal sizes and ties (normal approximation with tie correction)
cases["two_groups"].append(two_groups([1, 2, 2, 3, 5, 5, 5, 8], [2, 3, 3, 4, 9, 9, 10, 11, 12]))
# 8 vs 10 without ties: still exact under auto (scipy: exact unless both n > 8)
cases["two_groups"].append(two_groups(np.round(rng.normal(0, 1, 8), 5), np.round(rng.normal(1, 1, 10), 5)))
# larger groups (normal approximation under auto)
cases["two_groups"].append(two_groups(np.round(rng.normal(0, 1, 12), 4), np.round(rng.normal(0.8, 2, 15), 4)))

x = rng.normal(19, 0.8, 50)
cases["correlations"].append(correlation(x, 79.4 + 3.2 * (x - 19) + rng.normal(0, 5, 50)))
x = rng.normal(120, 7, 12)
cases["correlations"].append(correlation(x, -40 + 0.25 * (x - 120) + rng.normal(0, 1.2, 12)))
cases["correlations"].append(correlation([1, 2, 2, 3, 4, 4, 4, 6], [3, 1, 4, 1, 5, 9, 2, 6]))
cases["correlations"].append(correlation(rng.normal(0, 1, 5), rng.normal(0, 1, 5)))

cases["anova"].append(anova([np.round(rng.normal(1.09, 0.04, 8), 4), np.round(rng.normal(1.50, 0.03, 7), 4),
                             np.round(rng.normal(1.28, 0.05, 6), 4)]))
cases["anova"].append(anova([np.round(rng.normal(2.1, 0.15, n), 3) for n in (3, 3, 4, 5)]))


def clean(v):
    if isinstance(v, dict):
        return {k: clean(x) for k, x in v.items()}
    if isinstance(v, (list, tuple)):
        return [clean(x) for x in v]
    if isinstance(v, (np.floating,)):
        return float(v)
    if isinstance(v, (np.integer,)):
        return int(v)
    if isinstance(v, np.bool_):
        return bool(v)
    return v


json.dump(clean(cases), sys.stdout, indent=1)
sys.stdout.write("\n")
