#include "synth/cubic_spline.h"

#include <algorithm>
#include <stdexcept>

namespace skjump {

CubicSpline::CubicSpline(std::vector<double> x, std::vector<double> y, std::optional<double> slope_start,
                         std::optional<double> slope_end)
    : x_(std::move(x)), y_(std::move(y)) {
  const size_t n = x_.size();
  if (n < 2 || y_.size() != n) throw std::invalid_argument("cubic spline: need at least two knots with values");
  for (size_t i = 1; i < n; ++i)
    if (!(x_[i] > x_[i - 1])) throw std::invalid_argument("cubic spline: knots must be strictly increasing");
  // Tridiagonal system for the second derivatives m (Thomas algorithm).
  std::vector<double> lower(n, 0), diag(n, 1), upper(n, 0), rhs(n, 0);
  for (size_t i = 1; i + 1 < n; ++i) {
    const double h0 = x_[i] - x_[i - 1], h1 = x_[i + 1] - x_[i];
    lower[i] = h0 / 6;
    diag[i] = (h0 + h1) / 3;
    upper[i] = h1 / 6;
    rhs[i] = (y_[i + 1] - y_[i]) / h1 - (y_[i] - y_[i - 1]) / h0;
  }
  const double hs = x_[1] - x_[0], he = x_[n - 1] - x_[n - 2];
  if (slope_start) {  // y'(x0) = s: (y1 - y0)/h - h (2 m0 + m1)/6 = s
    diag[0] = hs / 3;
    upper[0] = hs / 6;
    rhs[0] = (y_[1] - y_[0]) / hs - *slope_start;
  }
  if (slope_end) {  // y'(xn) = s: (yn - yn-1)/h + h (mn-1 + 2 mn)/6 = s
    lower[n - 1] = he / 6;
    diag[n - 1] = he / 3;
    rhs[n - 1] = *slope_end - (y_[n - 1] - y_[n - 2]) / he;
  }
  for (size_t i = 1; i < n; ++i) {
    const double w = lower[i] / diag[i - 1];
    diag[i] -= w * upper[i - 1];
    rhs[i] -= w * rhs[i - 1];
  }
  m_.assign(n, 0);
  m_[n - 1] = rhs[n - 1] / diag[n - 1];
  for (size_t i = n - 1; i-- > 0;) m_[i] = (rhs[i] - upper[i] * m_[i + 1]) / diag[i];
}

size_t CubicSpline::Segment(double x) const {
  const auto it = std::upper_bound(x_.begin(), x_.end(), x);
  const size_t i = it == x_.begin() ? 0 : static_cast<size_t>(it - x_.begin()) - 1;
  return std::min(i, x_.size() - 2);
}

double CubicSpline::Value(double x) const {
  if (x < x_.front()) return y_.front() + Slope(x_.front()) * (x - x_.front());
  if (x > x_.back()) return y_.back() + Slope(x_.back()) * (x - x_.back());
  const size_t i = Segment(x);
  const double h = x_[i + 1] - x_[i], a = (x_[i + 1] - x) / h, b = (x - x_[i]) / h;
  return a * y_[i] + b * y_[i + 1] + ((a * a * a - a) * m_[i] + (b * b * b - b) * m_[i + 1]) * h * h / 6;
}

double CubicSpline::Slope(double x) const {
  const double xc = std::clamp(x, x_.front(), x_.back());
  const size_t i = Segment(xc);
  const double h = x_[i + 1] - x_[i], a = (x_[i + 1] - xc) / h, b = (xc - x_[i]) / h;
  return (y_[i + 1] - y_[i]) / h + ((1 - 3 * a * a) * m_[i] + (3 * b * b - 1) * m_[i + 1]) * h / 6;
}

double CubicSpline::Curvature(double x) const {
  if (x < x_.front() || x > x_.back()) return 0;
  const size_t i = Segment(x);
  const double h = x_[i + 1] - x_[i], a = (x_[i + 1] - x) / h, b = (x - x_[i]) / h;
  return a * m_[i] + b * m_[i + 1];
}

}  // namespace skjump
