#include "flight/cubic_spline.h"

#include <algorithm>
#include <stdexcept>

namespace skjump::flight {

CubicSpline::CubicSpline(std::vector<double> t, std::vector<double> y) : t_(std::move(t)), y_(std::move(y)) {
  const size_t n = t_.size();
  if (n == 0 || y_.size() != n) throw std::invalid_argument("CubicSpline: needs matching, non-empty t and y");
  for (size_t i = 1; i < n; ++i)
    if (!(t_[i] > t_[i - 1])) throw std::invalid_argument("CubicSpline: t must increase strictly");
  slope_.assign(n, 0.0);
  if (n == 1) return;
  std::vector<double> h(n - 1), d(n - 1);
  for (size_t i = 0; i + 1 < n; ++i) {
    h[i] = t_[i + 1] - t_[i];
    d[i] = (y_[i + 1] - y_[i]) / h[i];
  }
  if (n == 2) {
    slope_[0] = slope_[1] = d[0];
    return;
  }
  if (n == 3) {  // the parabola through the three points
    const double c = (d[1] - d[0]) / (t_[2] - t_[0]);
    slope_[0] = d[0] - c * h[0];
    slope_[1] = d[0] + c * h[0];
    slope_[2] = d[1] + c * h[1];
    return;
  }
  // Tridiagonal system for the slopes (continuity of the second derivative at inner knots) with
  // not-a-knot ends (continuity of the third derivative at the second and second-last knots).
  std::vector<double> lower(n, 0.0), diag(n, 0.0), upper(n, 0.0), rhs(n, 0.0);
  diag[0] = h[1];
  upper[0] = h[0] + h[1];
  rhs[0] = ((h[0] + 2 * upper[0]) * h[1] * d[0] + h[0] * h[0] * d[1]) / upper[0];
  for (size_t i = 1; i + 1 < n; ++i) {
    lower[i] = h[i];
    diag[i] = 2 * (h[i - 1] + h[i]);
    upper[i] = h[i - 1];
    rhs[i] = 3 * (h[i] * d[i - 1] + h[i - 1] * d[i]);
  }
  const double hs = h[n - 2] + h[n - 3];
  lower[n - 1] = hs;
  diag[n - 1] = h[n - 3];
  rhs[n - 1] = (h[n - 2] * h[n - 2] * d[n - 3] + (2 * hs + h[n - 2]) * h[n - 3] * d[n - 2]) / hs;
  // Thomas algorithm (the matrix is diagonally dominant in its interior rows).
  for (size_t i = 1; i < n; ++i) {
    const double w = lower[i] / diag[i - 1];
    diag[i] -= w * upper[i - 1];
    rhs[i] -= w * rhs[i - 1];
  }
  slope_[n - 1] = rhs[n - 1] / diag[n - 1];
  for (size_t i = n - 1; i-- > 0;) slope_[i] = (rhs[i] - upper[i] * slope_[i + 1]) / diag[i];
}

double CubicSpline::Value(double t) const {
  if (t <= t_.front()) return y_.front();
  if (t >= t_.back()) return y_.back();
  const size_t i = std::upper_bound(t_.begin(), t_.end(), t) - t_.begin() - 1;
  const double h = t_[i + 1] - t_[i], s = (t - t_[i]) / h;
  const double h00 = (1 + 2 * s) * (1 - s) * (1 - s), h10 = s * (1 - s) * (1 - s);
  const double h01 = s * s * (3 - 2 * s), h11 = s * s * (s - 1);
  return h00 * y_[i] + h10 * h * slope_[i] + h01 * y_[i + 1] + h11 * h * slope_[i + 1];
}

double CubicSpline::Derivative(double t) const {
  if (t <= t_.front() || t >= t_.back()) return 0.0;
  const size_t i = std::upper_bound(t_.begin(), t_.end(), t) - t_.begin() - 1;
  const double h = t_[i + 1] - t_[i], s = (t - t_[i]) / h;
  const double d00 = 6 * s * s - 6 * s, d10 = 3 * s * s - 4 * s + 1, d01 = -6 * s * s + 6 * s, d11 = 3 * s * s - 2 * s;
  return (d00 * y_[i] + d01 * y_[i + 1]) / h + d10 * slope_[i] + d11 * slope_[i + 1];
}

}  // namespace skjump::flight
