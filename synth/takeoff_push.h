#pragma once
// The take-off push: the CoG's acceleration normal to the in-run, a(t) = h''(t), from the end of
// the loading ramp to the edge (t = 0), and its exact integrals h'(t) and h(t) - h_hold.
//
//   a(t) = (a1 U1(t) + (a2 - a1) U2(t) + g_n) (1 - Uoff(t)) - g_n      for t_hold <= t <= 0
//   a(t) = 0                                                          for t < t_hold
//
// U are C2 smooth steps (6x^5 - 15x^4 + 10x^3): U1 brings in the level a1 held on the curve over
// `rise1` after t_hold (negative for a jumper who lets the centrifugal load sink him a little,
// positive for one who pushes early), U2 raises it to the push level a2 over `rise2` centred at
// `t_push`, and Uoff ends the contact in the last `unload` seconds: the normal contact force
// m (a + g_n) falls to zero at the edge, where the CoG becomes ballistic. a(t) is a polynomial
// of degree <= 10 between its break points, so h' and h are integrated exactly (6-point
// Gauss-Legendre per piece).
#include <array>
#include <cstddef>
#include <vector>

namespace skjump {

struct PushParameters {
  double t_hold = -0.4;   // s, the crouch is held (a = 0) until the plate carries the full load
  double a1 = 0;          // m/s^2, level on the curve
  double rise1 = 0.04;    // s
  double a2 = 10;         // m/s^2, push level
  double t_push = -0.15;  // s, centre of the push's rise
  double rise2 = 0.10;    // s
  double unload = 0.006;  // s, contact force falls to zero over the last `unload` s
  double g_normal = 9.65; // m/s^2, g cos(slope) on the table, where the unloading happens
};

// C2 smooth step of x: 0 below 0, 1 above 1.
double SmoothStep(double x);

class TakeoffPush {
 public:
  TakeoffPush() = default;
  explicit TakeoffPush(const PushParameters& parameters);
  const PushParameters& parameters() const { return p_; }

  // Net normal acceleration a(t) (m/s^2); 0 before t_hold. Valid for t <= 0.
  double Acceleration(double t) const;
  // CoG velocity normal to the in-run, h'(t) (m/s), 0 before t_hold.
  double Velocity(double t) const;
  // Normal displacement since the hold, h(t) - h_hold (m).
  double Displacement(double t) const;
  // The maximum of h' on t <= 0 and its time.
  double MaxVelocity(double* when = nullptr) const;

 private:
  size_t Piece(double t) const;
  double IntegralA(double from, double to) const;        // int a
  double MomentA(double from, double to) const;          // int (to - s) a(s) ds
  PushParameters p_;
  std::vector<double> breaks_;    // sorted break points from t_hold to 0
  std::vector<double> velocity_;  // h' at each break
  std::vector<double> displacement_;
};

}  // namespace skjump
