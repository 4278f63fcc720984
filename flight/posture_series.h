// posture_series.h — a flight posture as a function of time: one knot series per posture
// variable, interpolated by cubic spline (flight/cubic_spline.h) and held after its last knot
// (the study froze the posture after 1.0 s until the landing), plus "what-if" offsets added to
// a variable over the whole flight (e.g. sigma - 5 deg).
#pragma once

#include <array>
#include <string>
#include <vector>

#include "flight/cubic_spline.h"
#include "flight/posture.h"

namespace skjump::flight {

struct PostureSeries {
  std::array<CubicSpline, kPostureVariables> variables;  ///< alpha..phi; each needs at least one knot
  std::array<double, kPostureVariables> offsets{};      ///< added after interpolation (deg)

  Posture At(double t) const;
  /// Latest knot time over the variables (after it the whole posture is held).
  double LastKnotTime() const;
};

/// Parses "sigma=-5" (or "alpha=+2.5"); throws skjump::UsageError.
std::pair<int, double> ParseWhatIf(const std::string& text);

}  // namespace skjump::flight
