#include "flight/flight_simulator.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <limits>
#include <numbers>
#include <stdexcept>
#include <utility>

#include "core/error.h"
#include "core/string_printf.h"

namespace skjump::flight {
namespace {

TrajectoryPoint MakePoint(double t, const FlightState& s, const FlightState& initial, const AeroSample& a,
                          const SimulationOptions& o) {
  TrajectoryPoint p;
  p.t = t;
  p.CGx = s.x;
  p.CGy = s.y;
  p.DCGx = s.x - initial.x;
  p.DCGy = s.y - initial.y;
  p.Vx = s.Vx;
  p.Vy = s.Vy;
  p.V = std::hypot(s.Vx, s.Vy);
  p.beta = std::atan2(s.Vy, s.Vx) * 180.0 / std::numbers::pi;
  p.S_L = a.S_L;
  p.S_D = a.S_D;
  p.Q_M = a.Q_M;
  const AeroForces f = LiftAndDrag(p.V, a.S_L, a.S_D, o.rho);
  p.L = f.L;
  p.D = f.D;
  p.has_posture = a.has_posture;
  p.posture = a.posture;
  return p;
}

// Cubic Hermite position between two step ends (s in [0, 1]).
std::pair<double, double> HermitePosition(const FlightState& a, const FlightState& b, double h, double s) {
  const double h00 = (1 + 2 * s) * (1 - s) * (1 - s), h10 = s * (1 - s) * (1 - s);
  const double h01 = s * s * (3 - 2 * s), h11 = s * s * (s - 1);
  return {h00 * a.x + h10 * h * a.Vx + h01 * b.x + h11 * h * b.Vx,
          h00 * a.y + h10 * h * a.Vy + h01 * b.y + h11 * h * b.Vy};
}

}  // namespace

AeroAtTime TimeFunctionAeroAt(TimeFunctionAero model) {
  return [model = std::move(model)](double t) {
    AeroSample s;
    s.S_L = model.S_L(t);
    s.S_D = model.S_D(t);
    s.Q_M = std::numeric_limits<double>::quiet_NaN();
    return s;
  };
}

AeroAtTime PostureAeroAt(PostureAeroModel model, PostureSeries series) {
  return [model = std::move(model), series = std::move(series)](double t) {
    AeroSample s;
    s.posture = series.At(t);
    s.has_posture = true;
    const AeroCoefficients c = model.Evaluate(s.posture, "posture at t = " + StringPrintf("%.4g", t) + " s");
    s.S_L = c.S_L;
    s.S_D = c.S_D;
    s.Q_M = c.Q_M;
    return s;
  };
}

const TrajectoryPoint& Trajectory::At(double t) const {
  const long n = std::lround(t / step);
  if (std::abs(n * step - t) > 1e-9 || n < 0 || n + 1 >= static_cast<long>(points.size()))
    throw std::out_of_range("Trajectory::At: no step row at that time");
  return points[n];
}

Trajectory SimulateFlight(const FlightState& initial, const AeroAtTime& aero, const HillProfile& hill,
                          const SimulationOptions& o) {
  if (!(o.step > 0) || !(o.max_time > 0)) throw std::invalid_argument("SimulateFlight: step and max_time must be positive");
  auto above = [&hill](double x, double y) {  // height of the CoG above the profile (x inside it)
    return y - hill.HeightAt(x);
  };
  if (initial.x >= hill.x_min() && initial.x <= hill.x_max() && above(initial.x, initial.y) <= 0)
    throw InputError(hill.name(), "start", "the take-off CoG (" + StringPrintf("%.3f", initial.x) + ", " + StringPrintf("%.3f", initial.y) +
                                               ") m is on or below the landing-hill profile",
                     "check the initial state and the hill");
  Trajectory trajectory;
  trajectory.initial = initial;
  trajectory.step = o.step;
  const double h = o.step;
  // The aerodynamics are a function of time only (posture or time tables), so each sample is
  // computed once per time point and reused by the stages and rows that share it (a step needs
  // t, t + h/2 and t + h; t + h is the next step's t).
  struct Cached {
    double t = std::numeric_limits<double>::quiet_NaN();
    AeroSample sample;
  };
  std::array<Cached, 3> cache;
  int next_slot = 0;
  auto sample_at = [&](double t) -> const AeroSample& {
    for (const auto& c : cache)
      if (c.t == t) return c.sample;
    Cached& slot = cache[next_slot];
    next_slot = (next_slot + 1) % 3;
    slot.sample = aero(t);
    slot.t = t;
    return slot.sample;
  };
  // The last stage (t + h) is taken a hair (1e-6 steps) inside the current step, so that areas
  // that jump at a step boundary (the thesis-implied phases read as steps) act on the step they
  // belong to; for continuous areas the shift changes the landing by far less than a micrometre.
  double step_start = 0.0;
  auto areas_at = [&](double t, const FlightState&) {
    const double inside = std::min(t, step_start + h - 1e-6 * h);
    const AeroSample& a = sample_at(inside);
    return std::pair<double, double>{a.S_L, a.S_D};
  };
  FlightState state = initial;
  const long max_steps = static_cast<long>(std::ceil(o.max_time / h));
  for (long n = 0; n < max_steps; ++n) {
    const double t = n * h;
    trajectory.points.push_back(MakePoint(t, state, initial, sample_at(t), o));
    step_start = t;
    const FlightState next = Rk4Step(state, t, h, areas_at, o.mass, o.rho, o.g);
    if (next.x > hill.x_max())
      throw InputError(hill.name(), "profile", "the CoG path leaves the profile at x = " + StringPrintf("%.2f", hill.x_max()) +
                                                    " m without meeting it (t = " + StringPrintf("%.2f", t) + " s)",
                       "use a hill whose profile reaches the landing, or check the aerodynamics");
    const bool inside_next = next.x >= hill.x_min();
    if (inside_next && above(next.x, next.y) <= 0) {
      // Bisection for the crossing on the step's Hermite interpolant.
      double lo = 0.0, hi = 1.0;
      for (int iteration = 0; iteration < 60; ++iteration) {
        const double mid = 0.5 * (lo + hi);
        const auto [x, y] = HermitePosition(state, next, h, mid);
        const bool is_above = x < hill.x_min() || above(x, y) > 0;
        (is_above ? lo : hi) = mid;
      }
      const double s = hi;
      const auto [x, y] = HermitePosition(state, next, h, s);
      Landing& landing = trajectory.landing;
      landing.t = t + s * h;
      landing.x = x;
      landing.y = y;
      // Velocity from the derivative of the same interpolant.
      const double d00 = 6 * s * s - 6 * s, d10 = 3 * s * s - 4 * s + 1, d01 = -6 * s * s + 6 * s, d11 = 3 * s * s - 2 * s;
      landing.Vx = (d00 * state.x + d01 * next.x) / h + d10 * state.Vx + d11 * next.Vx;
      landing.Vy = (d00 * state.y + d01 * next.y) / h + d10 * state.Vy + d11 * next.Vy;
      landing.distance = hill.ArcLength(std::clamp(x, hill.x_min(), hill.x_max()));
      landing.distance_rounded = RoundDownToStep(landing.distance, o.rounding_step);
      const FlightState at_landing{x, y, landing.Vx, landing.Vy};
      trajectory.points.push_back(MakePoint(landing.t, at_landing, initial, aero(landing.t), o));
      return trajectory;
    }
    state = next;
  }
  throw InputError(hill.name(), "profile", "the CoG path has not met the profile after " + StringPrintf("%.1f", o.max_time) + " s",
                   "check the aerodynamics (lift may exceed weight) and the hill");
}

}  // namespace skjump::flight
