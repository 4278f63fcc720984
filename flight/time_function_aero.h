// time_function_aero.h — lift and drag areas given as functions of flight time, S_L(t), S_D(t),
// as in the simulations of Mueller et al. (1996) and Schmoelzer & Mueller (2002/2005) that the
// study followed. The default stand-in model until a verified posture model exists is derived
// from the study's own results (data/aero/thesis_implied_areas.json): per flight model, constant
// areas per phase (0-0.2, 0.2-0.6, 0.6-1.0 s) that make equations 10-15 reproduce the reported
// velocities.
//
// Two readings of those phase values are offered:
//   - kSteps: the literal one, constant within each phase and jumping at the phase boundaries.
//   - kPhaseMeans (default): the phase values are the means over each phase of a continuous,
//     piecewise-linear S(t) with knots at the phase boundaries; the one free value is chosen to
//     make the slope changes at the inner knots as small as possible (least squares). Areas of a
//     continuously changing posture do not jump, and this reading reproduces the reported
//     displacements (Fig. 48) as well as the velocities (Fig. 45), which the steps do not
//     (they miss DCGy at 1.0 s by 0.03-0.04 m).
// After the last time the last value is held (the study froze the posture after 1.0 s).
#pragma once

#include <string>
#include <vector>

namespace skjump::flight {

/// One phase of constant (or mean) areas.
struct AreaPhase {
  double t_from = 0.0;
  double t_to = 0.0;
  double S_L = 0.0;
  double S_D = 0.0;
};

enum class PhaseReading { kSteps, kPhaseMeans };

class TimeFunctionAero {
 public:
  enum class Kind { kLinear, kSteps };
  TimeFunctionAero() = default;
  /// Knots with linear interpolation between them (t strictly increasing, at least one knot).
  static TimeFunctionAero Linear(std::vector<double> t, std::vector<double> S_L, std::vector<double> S_D);
  /// Contiguous phases (t_to of one = t_from of the next), read as described above.
  static TimeFunctionAero FromPhases(const std::vector<AreaPhase>& phases, PhaseReading reading);

  /// Areas at time t (s); held before the first and after the last knot.
  double S_L(double t) const;
  double S_D(double t) const;
  Kind kind() const { return kind_; }
  const std::vector<double>& times() const { return t_; }
  const std::vector<double>& lift() const { return lift_; }
  const std::vector<double>& drag() const { return drag_; }
  /// Mean of S_L (or S_D when `drag`) over [a, b], exact for either kind.
  double Mean(double a, double b, bool drag) const;

 private:
  double At(const std::vector<double>& values, double t) const;
  Kind kind_ = Kind::kLinear;
  std::vector<double> t_, lift_, drag_;  // kSteps: value i holds on [t_i, t_{i+1})
};

/// The knot values v_0..v_N of a continuous piecewise-linear function whose means over the
/// phases [b_i, b_{i+1}] are `means`, with the free value chosen to minimise the sum of squared
/// slope changes. `bounds` has means.size() + 1 increasing entries.
std::vector<double> KnotsFromPhaseMeans(const std::vector<double>& bounds, const std::vector<double>& means);

}  // namespace skjump::flight
