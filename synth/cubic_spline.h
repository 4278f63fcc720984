#pragma once
// An interpolating cubic spline y(x) through knots, C2 inside, with a clamped (given slope) or
// natural (zero curvature) condition at each end; straight-line continuation outside the knots.
// The synthetic posture curves (tau, kappa, gamma over the first metres of flight) are these.
#include <optional>
#include <vector>

namespace skjump {

class CubicSpline {
 public:
  CubicSpline() = default;
  // Knots with strictly increasing x (at least 2). A slope given for an end clamps it; without
  // one that end is natural. Throws std::invalid_argument for bad knots.
  CubicSpline(std::vector<double> x, std::vector<double> y, std::optional<double> slope_start = std::nullopt,
              std::optional<double> slope_end = std::nullopt);

  double operator()(double x) const { return Value(x); }
  double Value(double x) const;
  double Slope(double x) const;
  double Curvature(double x) const;  // second derivative
  bool empty() const { return x_.empty(); }

 private:
  size_t Segment(double x) const;
  std::vector<double> x_, y_, m_;  // m_: second derivatives at the knots
};

}  // namespace skjump
