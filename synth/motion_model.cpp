#include "synth/motion_model.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <numbers>
#include <stdexcept>
#include <string>

#include "core/error.h"
#include "flight/flight_equations.h"

namespace skjump {
namespace {

constexpr double kDeg = std::numbers::pi / 180.0;
constexpr int kAnkle = 3;

// Quintic from (y0, slope 0, curvature 0) at t0 to (y1, slope v1, curvature 0) at t1.
double Transition(double t, double t0, double t1, double y0, double y1, double v1) {
  if (t <= t0) return y0;
  const double span = t1 - t0;
  const double x = std::min((t - t0) / span, 1.0);
  const double h0 = x * x * x * (x * (6 * x - 15) + 10);
  const double h1 = x * x * x * (x * (7 - 3 * x) - 4);
  return y0 + (y1 - y0) * h0 + v1 * span * h1;
}

double Lerp(double x, double x0, double x1, double y0, double y1) {
  return y0 + (y1 - y0) * std::clamp((x - x0) / (x1 - x0), 0.0, 1.0);
}

// The force style: the net normal acceleration held on the transition curve. Low F2/F1 (K.F.,
// 1.04-1.09) pushes already on the curve; high F2/F1 (N.K., 1.50) lets the centrifugal load sink
// him a little and pushes late (thesis 3.3.5, Fig. 15).
double CurveLevelForStyle(double f2_f1) {
  if (f2_f1 <= 1.28) return Lerp(f2_f1, 1.05, 1.28, 2.5, -0.3);
  return Lerp(f2_f1, 1.28, 1.5, -0.3, -0.9);
}

double Cubic(double y0, double d0, double y1, double d1, double h, double x) {
  // Hermite on [0, h] at x in [0, h] with slopes d0, d1.
  const double u = x / h, u2 = u * u, u3 = u2 * u;
  return (2 * u3 - 3 * u2 + 1) * y0 + (u3 - 2 * u2 + u) * h * d0 + (-2 * u3 + 3 * u2) * y1 + (u3 - u2) * h * d1;
}

}  // namespace

SynthMotion::SynthMotion(const InrunProfile& hill, const BodyGeometry& body, const ImpliedAreas& aero,
                         const SynthMotionSettings& settings)
    : hill_(hill), body_(body), aero_(aero), settings_(settings) {
  const PosturePreset& preset = settings_.preset;
  mass_ = body_.model.total_mass;
  const double v0 = preset.edge_speed;
  if (!(v0 > 5 && v0 < 40)) throw UsageError("edge speed must be between 5 and 40 m/s");
  t_begin_ = -(13.0 + 0.3 * v0) / v0;
  t_flight_max_ = 0.45;

  // Take-off posture from the first knot.
  if (preset.knots.empty() || std::abs(preset.knots.front().at) > 1e-12)
    throw std::invalid_argument("posture preset: the first knot must be at take-off");
  const PostureKnot& k0 = preset.knots.front();
  if (!k0.gamma) throw std::invalid_argument("posture preset: gamma at take-off is required");
  angles0_.gamma = *k0.gamma;
  angles0_.tau = k0.tau ? *k0.tau : k0.theta ? *k0.theta + angles0_.gamma : std::nan("");
  angles0_.kappa = k0.kappa ? *k0.kappa : k0.epsilon ? *k0.epsilon - 180 + angles0_.tau : std::nan("");
  angles0_.knee = preset.knee_0;
  angles0_.heel_lift = 0;
  if (!std::isfinite(angles0_.tau) || !std::isfinite(angles0_.kappa))
    throw std::invalid_argument("posture preset: tau and kappa at take-off cannot be derived");

  // The tail on the table where the ankle's X is 0.
  auto ankle_x_for_tail = [&](double s_tail) {
    return BuildPose(body_, angles0_, hill_.SurfacePoint(s_tail)).landmarks[kAnkle].x();
  };
  double s = body_.toe_x;
  for (int i = 0; i < 50; ++i) {
    const double f = ankle_x_for_tail(s);
    const double d = (ankle_x_for_tail(s + 1e-6) - ankle_x_for_tail(s - 1e-6)) / 2e-6;
    s -= f / d;
    if (std::abs(f) < 1e-14) break;
  }
  s_tail0_ = s;
  const Eigen::Vector2d p0 = PoseCentreOfGravity(body_, BuildPose(body_, angles0_, hill_.SurfacePoint(s_tail0_)));
  // Curvilinear coordinates of the take-off CoG: foot point s with (P - S(s)).T(s) = 0.
  double sc = -p0.x() / std::cos(hill_.SlopeDeg(0) * kDeg);
  for (int i = 0; i < 50; ++i) {
    const Eigen::Vector2d d = p0 - hill_.SurfacePoint(sc);
    const double f = d.dot(hill_.Tangent(sc));
    const double h = d.dot(hill_.Normal(sc));
    sc -= f / (1 - h / hill_.Radius(sc));
    if (std::abs(f) < 1e-14) break;
  }
  s_c0_ = sc;
  h0_ = (p0 - hill_.SurfacePoint(s_c0_)).dot(hill_.Normal(s_c0_));

  // Fixed point over the timing that the pieces depend on each other through.
  t_ankle10_ = -(hill_.plate_start() + 0.1) / v0;
  t_ankle62_ = -hill_.pieces().back().s_from / v0;
  knot_times_.clear();
  for (const auto& knot : preset.knots)
    knot_times_.push_back(preset.knots_by_time ? knot.at : knot.at / (v0 * std::cos(hill_.SlopeDeg(0) * kDeg)));
  {
    PushParameters first;
    first.t_hold = t_ankle10_ + settings_.load_delay + settings_.load_ramp + 0.002;
    first.a1 = 0, first.a2 = 10, first.t_push = -0.15;
    first.rise1 = settings_.push_rise1, first.rise2 = settings_.push_rise2, first.unload = settings_.push_unload;
    first.g_normal = g_ * std::cos(hill_.SlopeDeg(0) * kDeg);
    push_ = TakeoffPush(first);
    h_hold_ = h0_ - push_.Displacement(0);
    BuildTrackTable();
  }
  bool converged = false;
  for (int pass = 0; pass < 40 && !converged; ++pass) {
    DesignPush();
    h_hold_ = h0_ - push_.Displacement(0);
    BuildTrackTable();
    BuildFlightTable();
    BuildFlightSplines();
    const double old_rate = knee_rate0_;
    BuildInrunTable();
    const double old10 = t_ankle10_, old62 = t_ankle62_;
    t_ankle10_ = TimeAnkleReachesX(hill_.SurfacePoint(hill_.plate_start()).x());
    t_ankle62_ = TimeAnkleReachesX(hill_.SurfacePoint(hill_.pieces().back().s_from).x());
    double change = std::max(std::abs(t_ankle10_ - old10), std::abs(t_ankle62_ - old62));
    if (!preset.knots_by_time) {
      for (size_t k = 1; k < preset.knots.size(); ++k) {
        const double t = TimeAnkleReachesX(preset.knots[k].at);
        if (!std::isfinite(t)) throw UsageError("the synthetic flight does not reach " + std::to_string(preset.knots[k].at) + " m");
        change = std::max(change, std::abs(t - knot_times_[k]));
        knot_times_[k] = t;
      }
    }
    change = std::max(change, std::abs(knee_rate0_ - old_rate) * 1e-4);
    converged = change < 1e-11;
  }
  if (!converged) throw std::runtime_error("synthetic motion: the timing fixed point did not converge");
  t_end_ = TimeAnkleReachesX(settings_.end_distance);
  if (!std::isfinite(t_end_)) throw UsageError("the synthetic flight does not reach the end distance");
  crouch_knee_ = SolveInrun(t_load_ - 1e-3, InrunGuess(t_load_ - 1e-3)).knee;
  // A force style whose push is too long or too strong for the take-off posture needs a crouch
  // no jumper holds: refuse it rather than generate it.
  double min_knee = 180;
  for (const auto& x : inrun_) min_knee = std::min(min_knee, x.knee);
  if (crouch_knee_ < 45 || crouch_knee_ > 100 || min_knee < 40) {
    char text[300];
    std::snprintf(text, sizeof text,
                  "F2/F1 = %.3g with Vmax = %.3g m/s and the %s take-off needs an in-run crouch with the knee at "
                  "%.0f deg (a plausible crouch is 45-100 deg); choose another --f2-f1, --vmax or --posture",
                  preset.f2_f1, preset.vmax, preset.name.c_str(), crouch_knee_);
    throw UsageError(text);
  }
}

// ---- in-run CoG path ----

void SynthMotion::BuildTrackTable() {
  const double v0 = settings_.preset.edge_speed, at = settings_.tangential_acceleration;
  auto rate = [&](double t, double s) {
    const double r = hill_.Radius(s);
    const double h = h_hold_ + push_.Displacement(t);
    return -(v0 + at * t) / (std::isfinite(r) ? 1 - h / r : 1.0);
  };
  auto rk4 = [&](double t, double s, double dt) {
    const double k1 = rate(t, s), k2 = rate(t + dt / 2, s + dt / 2 * k1), k3 = rate(t + dt / 2, s + dt / 2 * k2);
    const double k4 = rate(t + dt, s + dt * k3);
    return s + dt / 6 * (k1 + 2 * k2 + 2 * k3 + k4);
  };
  const int n = static_cast<int>(std::ceil(-t_begin_ / track_dt_)) + 2;
  track_s_.assign(n, 0);
  track_rate_.assign(n, 0);
  // Node i at t = -i dt, integrated backwards from the take-off; a step that crosses a piece
  // boundary (where 1/r jumps) is split into small sub-steps.
  double s = s_c0_;
  track_s_[0] = s;
  track_rate_[0] = rate(0, s);
  for (int i = 1; i < n; ++i) {
    const double t = -(i - 1) * track_dt_;
    double next = rk4(t, s, -track_dt_);
    if (hill_.PieceAt(next) != hill_.PieceAt(s) && next > 0 && s > 0) {
      const int sub = 256;
      next = s;
      for (int j = 0; j < sub; ++j) next = rk4(t - j * track_dt_ / sub, next, -track_dt_ / sub);
    }
    s = next;
    track_s_[i] = s;
    track_rate_[i] = rate(-i * track_dt_, s);
  }
}

double SynthMotion::CogAlongTrack(double t) const {
  const double x = std::clamp(-t / track_dt_, 0.0, static_cast<double>(track_s_.size() - 2));
  const size_t i = std::min(static_cast<size_t>(x), track_s_.size() - 2);
  // Nodes i (t = -i dt) and i+1; parametrise by elapsed time from node i+1 forwards.
  const double t1 = -static_cast<double>(i + 1) * track_dt_;
  return Cubic(track_s_[i + 1], track_rate_[i + 1], track_s_[i], track_rate_[i], track_dt_, t - t1);
}

double SynthMotion::CogTrackSpeed(double t) const {
  const double s = CogAlongTrack(t);
  const double r = hill_.Radius(s);
  const double v = settings_.preset.edge_speed + settings_.tangential_acceleration * t;
  return v / (std::isfinite(r) ? 1 - NormalHeight(t) / r : 1.0);
}

double SynthMotion::NormalHeight(double t) const { return h_hold_ + push_.Displacement(std::min(t, 0.0)); }
double SynthMotion::NormalVelocity(double t) const { return push_.Velocity(std::min(t, 0.0)); }
double SynthMotion::NormalAcceleration(double t) const { return push_.Acceleration(std::min(t, 0.0)); }

Eigen::Vector2d SynthMotion::InrunTarget(double t) const {
  const double s = CogAlongTrack(t);
  return hill_.SurfacePoint(s) + NormalHeight(t) * hill_.Normal(s);
}

double SynthMotion::ContactForce(double t) const {
  if (t >= 0) return 0;
  const double s = CogAlongTrack(t);
  const double r = hill_.Radius(s);
  const double v = CogTrackSpeed(t);
  const double centripetal = std::isfinite(r) ? v * v / r : 0.0;
  return mass_ * (NormalAcceleration(t) + g_ * std::cos(hill_.SlopeDeg(s) * kDeg) + centripetal);
}

double SynthMotion::PlateFraction(double t) const {
  const double x = (t - t_load_) / settings_.load_ramp;
  if (x <= 0) return 0;
  if (x >= 1) return 1;
  return x * x * x * x * (5 - 4 * x);
}

// ---- the push design: F2/F1 and Vmax ----

void SynthMotion::DesignPush() {
  const PosturePreset& preset = settings_.preset;
  t_load_ = t_ankle10_ + settings_.load_delay;
  PushParameters p;
  p.t_hold = t_load_ + settings_.load_ramp + 0.002;
  p.rise1 = settings_.push_rise1, p.rise2 = settings_.push_rise2, p.unload = settings_.push_unload;
  p.g_normal = g_ * std::cos(hill_.SlopeDeg(0) * kDeg);
  p.a1 = CurveLevelForStyle(preset.f2_f1);
  // Windows by the ankle's place (the photocells' view): curve [10, 6.2], table [6.2, 0].
  const double dt = 1e-4;
  const int n = static_cast<int>(std::ceil((0 - t_ankle10_) / dt));
  std::vector<double> times(n), base(n), share(n);
  for (int i = 0; i < n; ++i) {
    const double t = t_ankle10_ + i * dt;
    const double s = CogAlongTrack(t);
    const double r = hill_.Radius(s);
    const double v = CogTrackSpeed(t);
    times[i] = t;
    base[i] = g_ * std::cos(hill_.SlopeDeg(s) * kDeg) + (std::isfinite(r) ? v * v / r : 0.0);
    share[i] = PlateFraction(t);
  }
  double curve_base = 0;
  for (int i = 0; i < n; ++i)
    if (times[i] <= t_ankle62_) curve_base = std::max(curve_base, base[i]);
  auto peaks = [&](const TakeoffPush& push) {
    double f1 = -1e9, f2 = -1e9;
    for (int i = 0; i < n; ++i) {
      const double f = share[i] * (base[i] + push.Acceleration(times[i]));
      if (times[i] <= t_ankle62_) f1 = std::max(f1, f); else f2 = std::max(f2, f);
    }
    return std::pair<double, double>(f1, f2);
  };
  auto with_push_at = [&](double t_push) {
    PushParameters q = p;
    q.t_push = t_push;
    q.a2 = preset.f2_f1 * (curve_base + q.a1) - p.g_normal;
    for (int i = 0; i < 60; ++i) {
      const auto [f1, f2] = peaks(TakeoffPush(q));
      const double step = preset.f2_f1 * f1 - f2;
      q.a2 += step;
      if (std::abs(step) < 1e-12) break;
    }
    return TakeoffPush(q);
  };
  double lo = t_ankle62_, hi = -p.unload - p.rise2 / 2;
  const double v_early = with_push_at(lo).MaxVelocity(), v_late = with_push_at(hi).MaxVelocity();
  if (!(preset.vmax <= v_early && preset.vmax >= v_late)) {
    char text[300];
    std::snprintf(text, sizeof text,
                  "a take-off with F2/F1 = %.3g and Vmax = %.3g m/s cannot be produced on this table "
                  "(with that F2/F1 Vmax can be %.2f to %.2f m/s)",
                  preset.f2_f1, preset.vmax, v_late, v_early);
    throw UsageError(text);
  }
  for (int i = 0; i < 80; ++i) {  // Vmax falls as the push comes later
    const double mid = 0.5 * (lo + hi);
    (with_push_at(mid).MaxVelocity() > preset.vmax ? lo : hi) = mid;
  }
  push_ = with_push_at(0.5 * (lo + hi));
}

// ---- flight ----

void SynthMotion::BuildFlightTable() {
  const double s = s_c0_;
  const Eigen::Vector2d p0 = hill_.SurfacePoint(s) + h0_ * hill_.Normal(s);
  const Eigen::Vector2d v0 = settings_.preset.edge_speed * hill_.Tangent(s) + push_.Velocity(0) * hill_.Normal(s);
  const int n = static_cast<int>(std::ceil(t_flight_max_ / flight_dt_)) + 1;
  flight_state_.assign(n, {});
  flight::FlightState state{p0.x(), p0.y(), v0.x(), v0.y()};
  for (int i = 0; i < n; ++i) {
    const double t = i * flight_dt_;
    flight_state_[i] = {state.x, state.y, state.Vx, state.Vy};
    // Areas are constant within a step (phase boundaries fall on steps; the midpoint decides).
    const double mid = t + flight_dt_ / 2;
    state = flight::Rk4Step(state, t, flight_dt_, [&](double, const flight::FlightState&) { return aero_.At(mid); },
                            mass_, flight::kStudyRho, g_);
  }
}

CogState SynthMotion::Cog(double t) const {
  CogState out;
  if (t <= 0) {
    const double s = CogAlongTrack(t);
    out.position = hill_.SurfacePoint(s) + NormalHeight(t) * hill_.Normal(s);
    out.velocity = (settings_.preset.edge_speed + settings_.tangential_acceleration * t) * hill_.Tangent(s) +
                   NormalVelocity(t) * hill_.Normal(s);
    return out;
  }
  const double x = std::min(t / flight_dt_, static_cast<double>(flight_state_.size() - 2));
  const size_t i = static_cast<size_t>(x);
  const double u = t - i * flight_dt_;
  const auto& a = flight_state_[i];
  const auto& b = flight_state_[i + 1];
  // Exact derivatives at both nodes of this step (the step's own areas).
  const auto [sl, sd] = aero_.At(i * flight_dt_ + flight_dt_ / 2);
  auto deriv = [&, sl = sl, sd = sd](const std::array<double, 4>& st) {
    const auto r = flight::FlightDerivative({st[0], st[1], st[2], st[3]}, sl, sd, mass_, flight::kStudyRho, g_);
    return std::array<double, 4>{r.dx, r.dy, r.dVx, r.dVy};
  };
  const auto da = deriv(a), db = deriv(b);
  double v[4];
  for (int k = 0; k < 4; ++k) v[k] = Cubic(a[k], da[k], b[k], db[k], flight_dt_, u);
  out.position = {v[0], v[1]};
  out.velocity = {v[2], v[3]};
  return out;
}

void SynthMotion::BuildFlightSplines() {
  const PosturePreset& preset = settings_.preset;
  auto beta_at = [&](double t) {
    const Eigen::Vector2d v = t <= 0 ? Cog(0).velocity : Cog(t).velocity;
    return std::atan2(v.y(), v.x()) / kDeg;
  };
  std::vector<double> tg, vg;
  for (size_t k = 0; k < preset.knots.size(); ++k) {
    const PostureKnot& knot = preset.knots[k];
    const double t = knot_times_[k];
    if (knot.gamma && knot.alpha) {
      // Both given: split the disagreement with the simulated beta evenly.
      const double miss = (*knot.gamma - beta_at(t)) - *knot.alpha;
      tg.push_back(t), vg.push_back(*knot.gamma - miss / 2);
    } else if (knot.gamma) {
      tg.push_back(t), vg.push_back(*knot.gamma);
    } else if (knot.alpha) {
      tg.push_back(t), vg.push_back(*knot.alpha + beta_at(t));
    }
  }
  gamma_ = CubicSpline(tg, vg);
  std::vector<double> tt, vt;
  for (size_t k = 0; k < preset.knots.size(); ++k) {
    const PostureKnot& knot = preset.knots[k];
    const double t = knot_times_[k];
    if (knot.tau) tt.push_back(t), vt.push_back(*knot.tau);
    else if (knot.theta) tt.push_back(t), vt.push_back(*knot.theta + gamma_(t));
    else if (knot.epsilon && knot.kappa) tt.push_back(t), vt.push_back(180 + *knot.kappa - *knot.epsilon);
  }
  tau_ = CubicSpline(tt, vt, preset.tau_dot_0);
  std::vector<double> tk, vk;
  for (size_t k = 0; k < preset.knots.size(); ++k) {
    const PostureKnot& knot = preset.knots[k];
    const double t = knot_times_[k];
    if (knot.kappa) tk.push_back(t), vk.push_back(*knot.kappa);
    else if (knot.epsilon) tk.push_back(t), vk.push_back(*knot.epsilon - 180 + tau_(t));
  }
  kappa_ = CubicSpline(tk, vk);
  // In-run transitions (leg and trunk relative to the in-run surface under the skis, the skis'
  // lift relative to it) end on the flight's values and slopes. The surface's direction is
  // constant near the edge, so the slopes carry over unchanged.
  const double chord0 = ChordAngle(s_tail0_);
  theta0_ = angles0_.tau - chord0;
  trunk0_ = angles0_.kappa - chord0;
  theta_rate0_ = tau_.Slope(0);
  trunk_rate0_ = kappa_.Slope(0);
  lift0_ = angles0_.gamma - chord0;
  lift_rate0_ = gamma_.Slope(0);
}

double SynthMotion::FlightKnee(double t) const {
  const double k0 = angles0_.knee;
  return k0 + knee_rate0_ * knee_time_ * (1 - std::exp(-t / knee_time_));
}

BodyAngles SynthMotion::FlightAngles(double t) const {
  BodyAngles a;
  a.gamma = gamma_(t);
  a.tau = tau_(t);
  a.kappa = kappa_(t);
  a.knee = FlightKnee(t);
  a.heel_lift = settings_.heel_lift * SmoothStep(t / settings_.heel_lift_time);
  return a;
}

// ---- in-run posture ----

double SynthMotion::ChordAngle(double s_tail) const {
  const Eigen::Vector2d tail = hill_.SurfacePoint(s_tail);
  double s = s_tail - body_.ski_length;
  for (int i = 0; i < 20; ++i) {
    const Eigen::Vector2d d = hill_.SurfacePoint(s) - tail;
    const double len = d.norm();
    const double f = len - body_.ski_length;
    if (std::abs(f) < 1e-14) break;
    s -= f / (-(d / len).dot(hill_.Tangent(s)));
  }
  return AngleOf(hill_.SurfacePoint(s) - tail);
}

BodyAngles SynthMotion::InrunAngles(double t, double s_tail, double knee) const {
  const SynthMotionSettings& c = settings_;
  BodyAngles a;
  const double chord = ChordAngle(s_tail);
  a.gamma = chord + Transition(t, -c.lift_time, 0, 0, lift0_, lift_rate0_);
  a.tau = Transition(t, c.extension_start, 0, c.preset.crouch_theta, theta0_, theta_rate0_) + chord;
  a.kappa = Transition(t, c.extension_start, 0, c.preset.crouch_trunk, trunk0_, trunk_rate0_) + chord;
  a.knee = knee;
  a.heel_lift = 0;
  return a;
}

BodyPose SynthMotion::InrunPose(double t, const InrunSolution& x) const {
  return BuildPose(body_, InrunAngles(t, x.s_tail, x.knee), hill_.SurfacePoint(x.s_tail));
}

SynthMotion::InrunSolution SynthMotion::SolveInrun(double t, InrunSolution x) const {
  const Eigen::Vector2d target = InrunTarget(t);
  // Returns a vector, not the Eigen expression: that would refer to the destroyed centre-of-gravity temporary.
  auto residual = [&](const InrunSolution& y) -> Eigen::Vector2d {
    return PoseCentreOfGravity(body_, InrunPose(t, y)) - target;
  };
  for (int i = 0; i < 40; ++i) {
    const Eigen::Vector2d r = residual(x);
    if (r.norm() < 1e-13) return x;
    const double ds = 1e-6, dk = 1e-5;
    Eigen::Matrix2d j = Eigen::Matrix2d::Zero();
    j.col(0) = (residual({x.s_tail + ds, x.knee}) - residual({x.s_tail - ds, x.knee})) / (2 * ds);
    j.col(1) = (residual({x.s_tail, x.knee + dk}) - residual({x.s_tail, x.knee - dk})) / (2 * dk);
    const Eigen::Vector2d step = j.partialPivLu().solve(r);
    x.s_tail -= step.x();
    x.knee -= step.y();
    if (!(x.knee > 20 && x.knee < 179.5))
      throw std::domain_error("the in-run posture needs a knee angle outside 20-179.5 deg at t = " + std::to_string(t) + " s");
  }
  if (residual(x).norm() < 1e-10) return x;
  throw std::runtime_error("synthetic motion: in-run posture did not converge at t = " + std::to_string(t));
}

void SynthMotion::BuildInrunTable() {
  const int n = static_cast<int>(std::ceil(-t_begin_ / inrun_dt_)) + 2;
  inrun_.assign(n, {});
  inrun_[0] = {s_tail0_, angles0_.knee};
  try {
    for (int i = 1; i < n; ++i) {
      InrunSolution guess = inrun_[i - 1];
      if (i >= 2) {
        guess.s_tail = 2 * inrun_[i - 1].s_tail - inrun_[i - 2].s_tail;
        guess.knee = 2 * inrun_[i - 1].knee - inrun_[i - 2].knee;
      }
      inrun_[i] = SolveInrun(-i * inrun_dt_, guess);
    }
    const double d = 1e-5;
    const double k1 = SolveInrun(-d, inrun_[0]).knee, k2 = SolveInrun(-2 * d, inrun_[0]).knee;
    knee_rate0_ = (3 * angles0_.knee - 4 * k1 + k2) / (2 * d);
  } catch (const std::domain_error& e) {
    throw UsageError(std::string("the requested take-off cannot be posed: ") + e.what() +
                     "; choose another --f2-f1, --vmax or --posture");
  }
  const double remaining = settings_.knee_flight - angles0_.knee;
  if (!(knee_rate0_ > 1) || !(remaining > 0))
    throw UsageError("the requested take-off does not extend the knee at the edge; choose another --vmax or --f2-f1");
  knee_time_ = remaining / knee_rate0_;
}

SynthMotion::InrunSolution SynthMotion::InrunGuess(double t) const {
  const double x = std::clamp(-t / inrun_dt_, 0.0, static_cast<double>(inrun_.size() - 2));
  const size_t i = std::min(static_cast<size_t>(x), inrun_.size() - 2);
  const double f = x - i;
  return {inrun_[i].s_tail + f * (inrun_[i + 1].s_tail - inrun_[i].s_tail),
          inrun_[i].knee + f * (inrun_[i + 1].knee - inrun_[i].knee)};
}

// ---- public evaluation ----

BodyAngles SynthMotion::Angles(double t) const {
  if (t > 0) return FlightAngles(t);
  const InrunSolution x = SolveInrun(t, InrunGuess(t));
  return InrunAngles(t, x.s_tail, x.knee);
}

BodyPose SynthMotion::Pose(double t) const {
  if (t <= 0) return InrunPose(t, SolveInrun(t, InrunGuess(t)));
  const BodyPose local = BuildPose(body_, FlightAngles(t), Eigen::Vector2d::Zero());
  return Translated(local, Cog(t).position - PoseCentreOfGravity(body_, local));
}

double SynthMotion::AnkleX(double t) const { return Pose(t).landmarks[kAnkle].x(); }

double SynthMotion::SurfaceSOfX(double x) const {
  double s = -x / std::cos(hill_.SlopeDeg(0) * kDeg);
  for (int i = 0; i < 50; ++i) {
    const double f = hill_.SurfacePoint(s).x() - x;
    if (std::abs(f) < 1e-13) break;
    s -= f / -std::cos(hill_.SlopeDeg(s) * kDeg);
  }
  return s;
}

double SynthMotion::AnkleS(double t) const { return SurfaceSOfX(AnkleX(t)); }

double SynthMotion::TimeAnkleReachesX(double x) const {
  double lo = t_begin_, hi = t_flight_max_ - 2 * flight_dt_;
  if (AnkleX(lo) >= x || AnkleX(hi) < x) return std::numeric_limits<double>::quiet_NaN();
  for (int i = 0; i < 100 && hi - lo > 1e-14; ++i) {
    const double mid = 0.5 * (lo + hi);
    (AnkleX(mid) < x ? lo : hi) = mid;
  }
  return 0.5 * (lo + hi);
}

}  // namespace skjump
