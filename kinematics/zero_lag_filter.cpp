#include "kinematics/zero_lag_filter.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

#include "kinematics/butterworth.h"

namespace skjump {
namespace {

// Least-squares quadratic through (i, y[i]) for i = 0..m-1, as coefficients c0 + c1 i + c2 i^2,
// evaluated through centred abscissae for conditioning.
struct Quadratic {
  double centre = 0, c0 = 0, c1 = 0, c2 = 0;
  double operator()(double i) const {
    const double u = i - centre;
    return c0 + u * (c1 + u * c2);
  }
};

Quadratic FitQuadratic(const double* y, int m) {
  Quadratic q;
  q.centre = (m - 1) / 2.0;
  // Normal equations in u = i - centre (odd moments vanish).
  double s0 = m, s2 = 0, s4 = 0, t0 = 0, t1 = 0, t2 = 0;
  for (int i = 0; i < m; ++i) {
    const double u = i - q.centre;
    s2 += u * u;
    s4 += u * u * u * u;
    t0 += y[i];
    t1 += u * y[i];
    t2 += u * u * y[i];
  }
  if (m < 3) {  // a line (or a constant)
    q.c1 = s2 > 0 ? t1 / s2 : 0;
    q.c0 = t0 / s0;
    return q;
  }
  q.c1 = t1 / s2;
  const double det = s0 * s4 - s2 * s2;
  q.c0 = (t0 * s4 - t2 * s2) / det;
  q.c2 = (s0 * t2 - s2 * t0) / det;
  return q;
}

}  // namespace

const char* EdgeHandlingName(EdgeHandling edge) {
  switch (edge) {
    case EdgeHandling::kScipy: return "scipy";
    case EdgeHandling::kOdd: return "odd";
    case EdgeHandling::kQuadratic: return "quadratic";
  }
  return "?";
}

int MinimumFilterRun(int order) { return 3 * (order + 1) + 1; }

std::vector<double> ZeroLagLowPass(const std::vector<double>& x, int order, double per_pass_hz, double fs,
                                   EdgeHandling edge) {
  const int len = static_cast<int>(x.size());
  if (len < MinimumFilterRun(order))
    throw std::invalid_argument("a run of " + std::to_string(len) + " samples is too short to filter (needs " +
                                std::to_string(MinimumFilterRun(order)) + ")");
  const ButterworthCoefficients c = ButterworthLowPass(order, per_pass_hz, fs);
  if (edge == EdgeHandling::kScipy) return FiltFilt(c, x);
  const int settle = static_cast<int>(std::ceil(4 * fs / per_pass_hz));
  if (edge == EdgeHandling::kOdd) return FiltFilt(c, x, std::max(FiltFiltPadLength(c), std::min(settle, len - 1)));
  const int pad = std::max(FiltFiltPadLength(c), settle);
  const int m = std::clamp(static_cast<int>(std::ceil(0.6 * fs / per_pass_hz)), 3, len);
  const Quadratic left = FitQuadratic(x.data(), m);
  const Quadratic right = FitQuadratic(x.data() + len - m, m);
  std::vector<double> ext;
  ext.reserve(len + 2 * pad);
  for (int i = -pad; i < 0; ++i) ext.push_back(left(i));
  ext.insert(ext.end(), x.begin(), x.end());
  for (int i = 0; i < pad; ++i) ext.push_back(right(m + i));
  return FiltFiltExtended(c, std::move(ext), pad);
}

}  // namespace skjump
