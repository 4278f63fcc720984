#include "kinematics/angles.h"

#include <algorithm>
#include <cmath>
#include <numbers>

#include "kinematics/gap_filling.h"

namespace skjump {

namespace {
constexpr double kDegPerRad = 180.0 / std::numbers::pi;
}

double DirectionDeg(const Eigen::Vector2d& v) { return std::atan2(v.y(), v.x()) * kDegPerRad; }

double InteriorAngleDeg(const Eigen::Vector2d& a, const Eigen::Vector2d& vertex, const Eigen::Vector2d& b) {
  const Eigen::Vector2d u = a - vertex, w = b - vertex;
  // atan2 of |cross| and dot is accurate near 0 and 180 degrees, where acos is not.
  return std::atan2(std::abs(u.x() * w.y() - u.y() * w.x()), u.dot(w)) * kDegPerRad;
}

double WrapDeg(double a, double lowest) {
  double w = std::fmod(a - lowest, 360.0);
  if (w < 0) w += 360.0;
  return w + lowest;
}

void UnwrapDeg(std::vector<double>& angles, double lowest) {
  for (const SampleRun& run : FiniteRuns(angles)) {
    for (size_t i = run.begin + 1; i < run.end; ++i) {
      double step = angles[i] - angles[i - 1];
      if (step >= 180 || step < -180) step = WrapDeg(step, -180.0);  // rare: keeps fmod off the common path
      angles[i] = angles[i - 1] + step;
    }
    std::vector<double> sorted(angles.begin() + run.begin, angles.begin() + run.end);
    std::nth_element(sorted.begin(), sorted.begin() + sorted.size() / 2, sorted.end());
    const double median = sorted[sorted.size() / 2];
    const double shift = WrapDeg(median, lowest) - median;  // a multiple of 360
    const double turns = std::round(shift / 360.0) * 360.0;
    for (size_t i = run.begin; i < run.end; ++i) angles[i] += turns;
  }
}

}  // namespace skjump
