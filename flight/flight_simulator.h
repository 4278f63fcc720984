// flight_simulator.h — the study's early-flight simulation (5.2.3, equations 10-15): planar CoG
// motion under gravity, lift and drag, RK4 with a fixed step (0.01 s in the study), from the
// take-off state to the landing where the CoG path meets the landing-hill profile.
//
// The aerodynamics enter as a function of flight time returning S_L, S_D (and Q_M, which is
// reported but, as in the study, does not act: rotation is ignored). Both aerodynamic models fit
// that shape: a time-function model directly, a posture model through a posture series.
//
// Pure: value types in, a trajectory out; no I/O.
#pragma once

#include <functional>
#include <string>
#include <vector>

#include "flight/aero_model.h"
#include "flight/flight_equations.h"
#include "flight/hill_profile.h"
#include "flight/posture.h"
#include "flight/posture_series.h"
#include "flight/time_function_aero.h"

namespace skjump::flight {

/// What the aerodynamics give at one instant.
struct AeroSample {
  double S_L = 0.0;
  double S_D = 0.0;
  double Q_M = 0.0;         ///< NaN when the model has none
  bool has_posture = false;
  Posture posture;          ///< the posture the areas belong to (posture models)
};
using AeroAtTime = std::function<AeroSample(double t)>;

/// A time-function model as AeroAtTime (Q_M NaN).
AeroAtTime TimeFunctionAeroAt(TimeFunctionAero model);
/// A posture model driven by a posture series; evaluation outside the model's domain throws
/// OutsideDomainError naming the time.
AeroAtTime PostureAeroAt(PostureAeroModel model, PostureSeries series);

struct SimulationOptions {
  double step = 0.01;          ///< s (the study's RK4 step)
  double max_time = 30.0;      ///< s; a flight that has not landed by then is an error
  double mass = kStudyMass;    ///< kg
  double rho = kStudyRho;      ///< kg/m^3
  double g = kStudyGravity;    ///< m/s^2
  double rounding_step = 0.5;  ///< m, the rules' distance step
};

/// One row of the output (docs/kinematic_quantities.md names). beta in degrees.
struct TrajectoryPoint {
  double t = 0, CGx = 0, CGy = 0, DCGx = 0, DCGy = 0, Vx = 0, Vy = 0, V = 0, beta = 0;
  double S_L = 0, S_D = 0, Q_M = 0, L = 0, D = 0;
  bool has_posture = false;
  Posture posture;
};

struct Landing {
  double t = 0, x = 0, y = 0, Vx = 0, Vy = 0;
  double distance = 0;          ///< along the profile from its start below the edge (m)
  double distance_rounded = 0;  ///< rounded down to the rules' step
};

struct Trajectory {
  std::vector<TrajectoryPoint> points;  ///< at t = n * step up to the last step before the landing, then the landing
  Landing landing;
  FlightState initial;
  double step = 0.01;
  /// The step row at time t (t a multiple of the step, within the flight); throws std::out_of_range.
  const TrajectoryPoint& At(double t) const;
};

/// Integrates from `initial` at t = 0 until the CoG meets `hill`. The crossing inside the last
/// step is located on the cubic Hermite interpolant of the step (positions and velocities at both
/// ends), so the landing is fourth-order accurate like the steps.
/// Throws InputError when the start is below the profile, when the path leaves the profile's
/// x range without meeting it, or when it has not landed after max_time.
Trajectory SimulateFlight(const FlightState& initial, const AeroAtTime& aero, const HillProfile& hill,
                          const SimulationOptions& options = {});

}  // namespace skjump::flight
