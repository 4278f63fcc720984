// flight_equations.h — the right-hand side of the study's flight equations (thesis 5.2.3.a,
// equations 10-15): planar motion of the jumper-ski centre of gravity under gravity, lift and
// drag. Rotation is ignored, as in the study (Mueller 1996; Schmoelzer 2002/2005), so the
// pitching moment does not enter.
//
//   dx/dt  = Vx                                   (14)
//   dy/dt  = Vy                                   (15)
//   dVx/dt = (-D cos(beta) - L sin(beta)) / m     (10)
//   dVy/dt = (-D sin(beta) + L cos(beta)) / m - g (11)
//   L = rho V^2 S_L / 2,  D = rho V^2 S_D / 2     (12, 13)
//
// beta is the angle of the CoG velocity to the horizontal (docs/kinematic_quantities.md §2), V = |(Vx, Vy)|.
// World frame: origin at the take-off edge, X forward, Y up (m).
//
// Pure header: no I/O, no state. The simulator (flight/flight_simulator.h) and the synthetic
// trial generator both use these functions so that a synthetic flight obeys the same physics.
#pragma once

#include <cmath>

namespace skjump::flight {

/// The study's constants (thesis 5.2.3.a, Table 6): total mass with equipment, air density, gravity.
inline constexpr double kStudyMass = 72.1;     // kg
inline constexpr double kStudyRho = 1.225;     // kg/m^3
inline constexpr double kStudyGravity = 9.81;  // m/s^2

/// The CoG state of the planar flight.
struct FlightState {
  double x = 0.0;   ///< CGx (m)
  double y = 0.0;   ///< CGy (m)
  double Vx = 0.0;  ///< m/s
  double Vy = 0.0;  ///< m/s
};

/// Time derivative of a FlightState (same fields: dx/dt = Vx, ..., dVy/dt).
struct FlightStateRate {
  double dx = 0.0;
  double dy = 0.0;
  double dVx = 0.0;
  double dVy = 0.0;
};

/// Lift and drag (N) for a speed V (m/s) and areas S_L, S_D (m^2): equations 12 and 13.
struct AeroForces {
  double L = 0.0;
  double D = 0.0;
};
inline AeroForces LiftAndDrag(double V, double S_L, double S_D, double rho = kStudyRho) {
  const double q = 0.5 * rho * V * V;
  return {q * S_L, q * S_D};
}

/// Equations 10, 11, 14, 15. S_L, S_D in m^2, mass in kg, rho in kg/m^3, g in m/s^2.
/// Written with cos(beta) = Vx/V and sin(beta) = Vy/V so that it needs no trigonometry and is
/// well defined for every V > 0 (at V = 0 the aerodynamic forces vanish and only gravity acts).
inline FlightStateRate FlightDerivative(const FlightState& s, double S_L, double S_D,
                                        double mass = kStudyMass, double rho = kStudyRho,
                                        double g = kStudyGravity) {
  const double V = std::hypot(s.Vx, s.Vy);
  // (1/2 rho V^2 S) * (Vx / V) = 1/2 rho V S Vx
  const double k = 0.5 * rho * V / mass;
  FlightStateRate r;
  r.dx = s.Vx;
  r.dy = s.Vy;
  r.dVx = -k * (S_D * s.Vx + S_L * s.Vy);
  r.dVy = k * (S_L * s.Vx - S_D * s.Vy) - g;
  return r;
}

/// One classical fourth-order Runge-Kutta step of length h (s). The areas are asked for at the
/// step's start, midpoint and end (areas_at(t, state) returns {S_L, S_D}), so areas that vary
/// with time or with the state are integrated to fourth order.
template <typename AreasAt>  // AreasAt: callable (double t, const FlightState&) -> std::pair-like {S_L, S_D}
FlightState Rk4Step(const FlightState& s, double t, double h, AreasAt&& areas_at,
                    double mass = kStudyMass, double rho = kStudyRho, double g = kStudyGravity) {
  auto f = [&](double tt, const FlightState& st) {
    const auto a = areas_at(tt, st);
    return FlightDerivative(st, a.first, a.second, mass, rho, g);
  };
  auto add = [](const FlightState& st, const FlightStateRate& r, double c) {
    return FlightState{st.x + c * r.dx, st.y + c * r.dy, st.Vx + c * r.dVx, st.Vy + c * r.dVy};
  };
  const FlightStateRate k1 = f(t, s);
  const FlightStateRate k2 = f(t + 0.5 * h, add(s, k1, 0.5 * h));
  const FlightStateRate k3 = f(t + 0.5 * h, add(s, k2, 0.5 * h));
  const FlightStateRate k4 = f(t + h, add(s, k3, h));
  return FlightState{s.x + h / 6.0 * (k1.dx + 2.0 * k2.dx + 2.0 * k3.dx + k4.dx),
                     s.y + h / 6.0 * (k1.dy + 2.0 * k2.dy + 2.0 * k3.dy + k4.dy),
                     s.Vx + h / 6.0 * (k1.dVx + 2.0 * k2.dVx + 2.0 * k3.dVx + k4.dVx),
                     s.Vy + h / 6.0 * (k1.dVy + 2.0 * k2.dVy + 2.0 * k3.dVy + k4.dVy)};
}

}  // namespace skjump::flight
