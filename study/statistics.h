#pragma once
// The statistics of the study (thesis chapters 2-4, Statview 5.0 there): descriptive values,
// correlations, two-group tests, one-way ANOVA with Fisher's PLSD, simple linear regression.
// Pure functions on vectors of values; NaN values must be removed by the caller (Finite()).
// Distributions are Boost.Math's (students_t, fisher_f, normal). Every p-value is two-sided.
// Each function is checked against scipy 1.10 (tests/data/study/make_stats_reference.py).
#include <string>
#include <vector>

namespace skjump::study {

// The values of `values` that are finite, in order.
std::vector<double> Finite(const std::vector<double>& values);

double Mean(const std::vector<double>& values);
// Sample standard deviation (n - 1 in the denominator), NaN for n < 2.
double StandardDeviation(const std::vector<double>& values);
double Median(std::vector<double> values);
// Ranks 1..n, ties get their average rank (scipy.stats.rankdata "average").
std::vector<double> Ranks(const std::vector<double>& values);

// Pearson's r, or Spearman's rho (Pearson of the ranks); p from Student's t with n - 2
// degrees of freedom, t = r sqrt((n - 2) / (1 - r^2)) (exact for Pearson under normality,
// the usual approximation for Spearman, as scipy.stats.spearmanr). NaN below n = 3.
struct Correlation {
  size_t n = 0;
  double r = 0, p = 0;
};
Correlation Pearson(const std::vector<double>& x, const std::vector<double>& y);
Correlation Spearman(const std::vector<double>& x, const std::vector<double>& y);

// Unpaired Student t-test with pooled variance (equal_variance) or Welch's test
// (Welch-Satterthwaite degrees of freedom); t = (mean_a - mean_b) / se.
struct TTest {
  double t = 0, df = 0, p = 0;
};
TTest StudentT(const std::vector<double>& a, const std::vector<double>& b, bool equal_variance);

// F-test for equal variances: F = var_a / var_b with (n_a - 1, n_b - 1) degrees of freedom;
// p = 2 min(P(F' <= F), P(F' >= F)).
struct FTest {
  double F = 0, df1 = 0, df2 = 0, p = 0;
};
FTest VarianceFTest(const std::vector<double>& a, const std::vector<double>& b);

// Mann-Whitney U test. U is the statistic of `a` (U_a = R_a - n_a (n_a + 1) / 2).
// kAuto: the exact null distribution of U when the smaller group has at most 8 values and
// there are no ties, else the normal approximation with tie and continuity correction
// (the rule scipy.stats.mannwhitneyu(method="auto") applies in scipy 1.10's code).
enum class UMethod { kAuto, kExact, kNormal };
struct UTest {
  double U = 0, p = 0;
  bool exact = false;  // which method gave p
};
UTest MannWhitneyU(const std::vector<double>& a, const std::vector<double>& b, UMethod method = UMethod::kAuto);

// One-way ANOVA of k groups and Fisher's protected least significant difference between every
// pair: t = (mean_i - mean_j) / sqrt(MSE (1/n_i + 1/n_j)) with N - k degrees of freedom and the
// critical difference PLSD = t_{1-alpha/2, N-k} sqrt(MSE (1/n_i + 1/n_j)).
struct PairComparison {
  size_t i = 0, j = 0;
  double mean_difference = 0, plsd = 0, t = 0, p = 0;
};
struct Anova {
  double F = 0, df_between = 0, df_within = 0, p = 0;
  double ms_between = 0, ms_within = 0;
  std::vector<PairComparison> pairs;
};
Anova OneWayAnova(const std::vector<std::vector<double>>& groups, double alpha = 0.05);

// Least-squares line y = intercept + slope x, with Pearson's r and its p (scipy.stats.linregress).
struct Regression {
  size_t n = 0;
  double slope = 0, intercept = 0, r = 0, p = 0, slope_stderr = 0, intercept_stderr = 0;
};
Regression LinearRegression(const std::vector<double>& x, const std::vector<double>& y);

// The study's marks: "****" p < 0.0001, "***" < 0.001, "**" < 0.01, "*" < 0.05, "N.S." otherwise,
// "" when p is NaN.
std::string SignificanceMark(double p);

}  // namespace skjump::study
