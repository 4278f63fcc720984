#include "study/statistics.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numeric>

#include <boost/math/distributions/fisher_f.hpp>
#include <boost/math/distributions/normal.hpp>
#include <boost/math/distributions/students_t.hpp>

namespace skjump::study {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

bool Constant(const std::vector<double>& v) {
  for (double x : v)
    if (x != v.front()) return false;
  return true;
}

// Exactly 0 for identical values (the mean's rounding would leave a tiny positive number).
double Variance(const std::vector<double>& v) {
  if (v.size() < 2) return kNaN;
  if (Constant(v)) return 0.0;
  const double m = Mean(v);
  double s = 0;
  for (double x : v) s += (x - m) * (x - m);
  return s / static_cast<double>(v.size() - 1);
}

// Two-sided p of a t statistic; NaN when t or df is not usable.
double TwoSidedT(double t, double df) {
  if (!std::isfinite(df) || df <= 0 || std::isnan(t)) return kNaN;
  if (std::isinf(t)) return 0.0;
  boost::math::students_t dist(df);
  return 2.0 * boost::math::cdf(boost::math::complement(dist, std::fabs(t)));
}

// Number of arrangements of m a's and n b's giving each U = 0..m*n (U counts the (a, b) pairs
// with a > b). Built by adding one value at a time: f(m, n, k) = f(m-1, n, k-n) + f(m, n-1, k).
std::vector<double> UCounts(size_t m, size_t n) {
  // table[j][k] for the current i (a's), j = 0..n (b's)
  std::vector<std::vector<double>> previous(n + 1), current(n + 1);
  for (size_t j = 0; j <= n; ++j) previous[j] = {1.0};  // i = 0: only U = 0
  for (size_t i = 1; i <= m; ++i) {
    current[0] = {1.0};
    for (size_t j = 1; j <= n; ++j) {
      std::vector<double> f(i * j + 1, 0.0);
      // the largest value is an a (beats all j b's): f(i-1, j, k-j); or a b: f(i, j-1, k)
      const auto& with_a = previous[j];
      const auto& with_b = current[j - 1];
      for (size_t k = 0; k < with_a.size(); ++k) f[k + j] += with_a[k];
      for (size_t k = 0; k < with_b.size(); ++k) f[k] += with_b[k];
      current[j] = std::move(f);
    }
    std::swap(previous, current);
  }
  return previous[n];
}

Correlation PearsonOf(const std::vector<double>& x, const std::vector<double>& y) {
  Correlation c;
  c.n = x.size();
  if (c.n < 3 || Constant(x) || Constant(y)) return {c.n, kNaN, kNaN};
  const double mx = Mean(x), my = Mean(y);
  double sxy = 0, sxx = 0, syy = 0;
  for (size_t i = 0; i < c.n; ++i) {
    sxy += (x[i] - mx) * (y[i] - my);
    sxx += (x[i] - mx) * (x[i] - mx);
    syy += (y[i] - my) * (y[i] - my);
  }
  if (sxx == 0 || syy == 0) return {c.n, kNaN, kNaN};
  c.r = std::clamp(sxy / std::sqrt(sxx * syy), -1.0, 1.0);
  const double df = static_cast<double>(c.n - 2);
  if (std::fabs(c.r) >= 1.0) {
    c.p = 0.0;
  } else {
    c.p = TwoSidedT(c.r * std::sqrt(df / ((1 - c.r) * (1 + c.r))), df);
  }
  return c;
}

}  // namespace

std::vector<double> Finite(const std::vector<double>& values) {
  std::vector<double> out;
  out.reserve(values.size());
  for (double v : values)
    if (std::isfinite(v)) out.push_back(v);
  return out;
}

double Mean(const std::vector<double>& values) {
  if (values.empty()) return kNaN;
  return std::accumulate(values.begin(), values.end(), 0.0) / static_cast<double>(values.size());
}

double StandardDeviation(const std::vector<double>& values) { return std::sqrt(Variance(values)); }

double Median(std::vector<double> values) {
  if (values.empty()) return kNaN;
  std::sort(values.begin(), values.end());
  const size_t n = values.size();
  return n % 2 ? values[n / 2] : 0.5 * (values[n / 2 - 1] + values[n / 2]);
}

std::vector<double> Ranks(const std::vector<double>& values) {
  const size_t n = values.size();
  std::vector<size_t> order(n);
  std::iota(order.begin(), order.end(), 0);
  std::stable_sort(order.begin(), order.end(), [&](size_t a, size_t b) { return values[a] < values[b]; });
  std::vector<double> ranks(n);
  for (size_t i = 0; i < n;) {
    size_t j = i;
    while (j + 1 < n && values[order[j + 1]] == values[order[i]]) ++j;
    const double average = 0.5 * static_cast<double>(i + j) + 1.0;
    for (size_t k = i; k <= j; ++k) ranks[order[k]] = average;
    i = j + 1;
  }
  return ranks;
}

Correlation Pearson(const std::vector<double>& x, const std::vector<double>& y) { return PearsonOf(x, y); }

Correlation Spearman(const std::vector<double>& x, const std::vector<double>& y) {
  return PearsonOf(Ranks(x), Ranks(y));
}

TTest StudentT(const std::vector<double>& a, const std::vector<double>& b, bool equal_variance) {
  TTest result{kNaN, kNaN, kNaN};
  const double na = static_cast<double>(a.size()), nb = static_cast<double>(b.size());
  if (a.size() < 2 || b.size() < 2) return result;
  const double va = Variance(a), vb = Variance(b);
  double se;
  if (equal_variance) {
    result.df = na + nb - 2;
    const double pooled = ((na - 1) * va + (nb - 1) * vb) / result.df;
    se = std::sqrt(pooled * (1 / na + 1 / nb));
  } else {
    const double qa = va / na, qb = vb / nb;
    se = std::sqrt(qa + qb);
    result.df = (qa + qb) * (qa + qb) / (qa * qa / (na - 1) + qb * qb / (nb - 1));
  }
  if (se == 0) return result;
  result.t = (Mean(a) - Mean(b)) / se;
  result.p = TwoSidedT(result.t, result.df);
  return result;
}

FTest VarianceFTest(const std::vector<double>& a, const std::vector<double>& b) {
  FTest result{kNaN, kNaN, kNaN, kNaN};
  if (a.size() < 2 || b.size() < 2) return result;
  result.df1 = static_cast<double>(a.size() - 1);
  result.df2 = static_cast<double>(b.size() - 1);
  const double va = Variance(a), vb = Variance(b);
  if (va == 0 && vb == 0) return result;
  if (vb == 0) {  // one group without spread: the variances plainly differ
    result.F = std::numeric_limits<double>::infinity();
    result.p = 0.0;
    return result;
  }
  result.F = va / vb;
  boost::math::fisher_f dist(result.df1, result.df2);
  const double lower = boost::math::cdf(dist, result.F);
  const double upper = boost::math::cdf(boost::math::complement(dist, result.F));
  result.p = std::min(1.0, 2.0 * std::min(lower, upper));
  return result;
}

UTest MannWhitneyU(const std::vector<double>& a, const std::vector<double>& b, UMethod method) {
  UTest result{kNaN, kNaN, false};
  const size_t n1 = a.size(), n2 = b.size();
  if (n1 == 0 || n2 == 0) return result;
  std::vector<double> all(a);
  all.insert(all.end(), b.begin(), b.end());
  const auto ranks = Ranks(all);
  double r1 = 0;
  for (size_t i = 0; i < n1; ++i) r1 += ranks[i];
  const double u1 = r1 - static_cast<double>(n1 * (n1 + 1)) / 2.0;
  const double u2 = static_cast<double>(n1 * n2) - u1;
  const double u = std::max(u1, u2);
  result.U = u1;

  // tie term sum(t^3 - t) over groups of equal values
  std::vector<double> sorted(all);
  std::sort(sorted.begin(), sorted.end());
  double tie_term = 0;
  for (size_t i = 0; i < sorted.size();) {
    size_t j = i;
    while (j + 1 < sorted.size() && sorted[j + 1] == sorted[i]) ++j;
    const double t = static_cast<double>(j - i + 1);
    tie_term += t * t * t - t;
    i = j + 1;
  }
  if (method == UMethod::kAuto) method = (std::min(n1, n2) <= 8 && tie_term == 0) ? UMethod::kExact : UMethod::kNormal;

  if (method == UMethod::kExact) {
    result.exact = true;
    const auto counts = UCounts(n1, n2);
    const double total = std::accumulate(counts.begin(), counts.end(), 0.0);
    // P(U >= u), by symmetry the lower tail up to n1 n2 - u (u is an integer without ties)
    const auto k = static_cast<long>(std::llround(static_cast<double>(n1 * n2) - u));
    double tail = 0;
    for (long i = 0; i <= k && i < static_cast<long>(counts.size()); ++i) tail += counts[static_cast<size_t>(i)];
    result.p = std::min(1.0, 2.0 * tail / total);
  } else {
    const double n = static_cast<double>(n1 + n2);
    const double mu = static_cast<double>(n1 * n2) / 2.0;
    const double s = std::sqrt(static_cast<double>(n1 * n2) / 12.0 * ((n + 1) - tie_term / (n * (n - 1))));
    if (s == 0) {  // every value tied: no evidence of a difference (as scipy)
      result.p = 1.0;
      return result;
    }
    const double z = (u - mu - 0.5) / s;
    boost::math::normal normal;
    result.p = std::min(1.0, 2.0 * boost::math::cdf(boost::math::complement(normal, z)));
  }
  return result;
}

Anova OneWayAnova(const std::vector<std::vector<double>>& groups, double alpha) {
  Anova result;
  result.F = result.p = result.ms_between = result.ms_within = kNaN;
  const size_t k = groups.size();
  size_t total_n = 0;
  double grand = 0;
  for (const auto& g : groups) {
    total_n += g.size();
    grand += std::accumulate(g.begin(), g.end(), 0.0);
  }
  if (k < 2 || total_n <= k) return result;
  for (const auto& g : groups)
    if (g.empty()) return result;
  grand /= static_cast<double>(total_n);
  double ss_between = 0, ss_within = 0;
  std::vector<double> means(k);
  for (size_t i = 0; i < k; ++i) {
    means[i] = Mean(groups[i]);
    ss_between += static_cast<double>(groups[i].size()) * (means[i] - grand) * (means[i] - grand);
    for (double x : groups[i]) ss_within += (x - means[i]) * (x - means[i]);
  }
  result.df_between = static_cast<double>(k - 1);
  result.df_within = static_cast<double>(total_n - k);
  result.ms_between = ss_between / result.df_between;
  result.ms_within = ss_within / result.df_within;
  if (result.ms_within > 0) {
    result.F = result.ms_between / result.ms_within;
    boost::math::fisher_f dist(result.df_between, result.df_within);
    result.p = boost::math::cdf(boost::math::complement(dist, result.F));
  }
  boost::math::students_t t_dist(result.df_within);
  const double t_critical = boost::math::quantile(boost::math::complement(t_dist, alpha / 2));
  for (size_t i = 0; i < k; ++i)
    for (size_t j = i + 1; j < k; ++j) {
      PairComparison pair;
      pair.i = i;
      pair.j = j;
      pair.mean_difference = means[i] - means[j];
      const double se = std::sqrt(result.ms_within * (1.0 / static_cast<double>(groups[i].size()) +
                                                      1.0 / static_cast<double>(groups[j].size())));
      pair.plsd = t_critical * se;
      pair.t = se > 0 ? pair.mean_difference / se : kNaN;
      pair.p = se > 0 ? TwoSidedT(pair.t, result.df_within) : kNaN;
      result.pairs.push_back(pair);
    }
  return result;
}

Regression LinearRegression(const std::vector<double>& x, const std::vector<double>& y) {
  Regression result;
  result.n = x.size();
  result.slope = result.intercept = result.r = result.p = result.slope_stderr = result.intercept_stderr = kNaN;
  if (result.n < 3) return result;
  const double n = static_cast<double>(result.n);
  const double mx = Mean(x), my = Mean(y);
  double sxx = 0, sxy = 0, syy = 0;
  for (size_t i = 0; i < result.n; ++i) {
    sxx += (x[i] - mx) * (x[i] - mx);
    sxy += (x[i] - mx) * (y[i] - my);
    syy += (y[i] - my) * (y[i] - my);
  }
  if (sxx == 0) return result;
  result.slope = sxy / sxx;
  result.intercept = my - result.slope * mx;
  const auto c = PearsonOf(x, y);
  result.r = c.r;
  result.p = c.p;
  if (std::isfinite(c.r)) {
    // scipy.stats.linregress: biased (co)variances
    const double ssxm = sxx / n, ssym = syy / n;
    result.slope_stderr = std::sqrt((1 - c.r * c.r) * ssym / ssxm / (n - 2));
    result.intercept_stderr = result.slope_stderr * std::sqrt(ssxm + mx * mx);
  }
  return result;
}

std::string SignificanceMark(double p) {
  if (std::isnan(p)) return "";
  if (p < 0.0001) return "****";
  if (p < 0.001) return "***";
  if (p < 0.01) return "**";
  if (p < 0.05) return "*";
  return "N.S.";
}

}  // namespace skjump::study
