// cubic_spline.h — interpolating cubic spline with MATLAB's not-a-knot end conditions (the
// study interpolated its posture knots with MATLAB 7.1's spline, thesis 5.2.3.c).
// Three knots give the parabola through them, two the straight line, one a constant.
// Outside [t_first, t_last] the end value is held (not extrapolated): the study froze the
// posture after its last knot until the landing.
#pragma once

#include <vector>

namespace skjump::flight {

class CubicSpline {
 public:
  CubicSpline() = default;
  /// t strictly increasing, at least one knot; throws std::invalid_argument otherwise.
  CubicSpline(std::vector<double> t, std::vector<double> y);
  double Value(double t) const;
  /// dy/dt (0 outside the knots, where the value is held).
  double Derivative(double t) const;
  double first_time() const { return t_.front(); }
  double last_time() const { return t_.back(); }
  const std::vector<double>& times() const { return t_; }
  const std::vector<double>& values() const { return y_; }
  bool empty() const { return t_.empty(); }

 private:
  std::vector<double> t_, y_, slope_;  // Hermite form: value and slope at each knot
};

}  // namespace skjump::flight
