#include "synth/takeoff_push.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace skjump {
namespace {

// 6-point Gauss-Legendre on [-1, 1]: exact for polynomials of degree <= 11.
constexpr std::array<double, 6> kNodes = {-0.9324695142031521, -0.6612093864662645, -0.2386191860831969,
                                          0.2386191860831969, 0.6612093864662645, 0.9324695142031521};
constexpr std::array<double, 6> kWeights = {0.1713244923791704, 0.3607615730481386, 0.4679139345726910,
                                            0.4679139345726910, 0.3607615730481386, 0.1713244923791704};

}  // namespace

double SmoothStep(double x) {
  if (x <= 0) return 0;
  if (x >= 1) return 1;
  return x * x * x * (x * (6 * x - 15) + 10);
}

TakeoffPush::TakeoffPush(const PushParameters& p) : p_(p) {
  if (!(p.t_hold < 0) || !(p.rise1 > 0) || !(p.rise2 > 0) || !(p.unload > 0) || p.unload > -p.t_hold)
    throw std::invalid_argument("take-off push: bad timing parameters");
  breaks_ = {p.t_hold, p.t_hold + p.rise1, p.t_push - p.rise2 / 2, p.t_push + p.rise2 / 2, -p.unload, 0.0};
  for (double& b : breaks_) b = std::clamp(b, p.t_hold, 0.0);
  std::sort(breaks_.begin(), breaks_.end());
  breaks_.erase(std::unique(breaks_.begin(), breaks_.end()), breaks_.end());
  velocity_.assign(breaks_.size(), 0);
  displacement_.assign(breaks_.size(), 0);
  for (size_t i = 1; i < breaks_.size(); ++i) {
    const double h = breaks_[i] - breaks_[i - 1];
    velocity_[i] = velocity_[i - 1] + IntegralA(breaks_[i - 1], breaks_[i]);
    displacement_[i] = displacement_[i - 1] + velocity_[i - 1] * h + MomentA(breaks_[i - 1], breaks_[i]);
  }
}

double TakeoffPush::Acceleration(double t) const {
  if (t < p_.t_hold) return 0;
  const double u1 = SmoothStep((t - p_.t_hold) / p_.rise1);
  const double u2 = SmoothStep((t - p_.t_push) / p_.rise2 + 0.5);
  const double off = SmoothStep((t + p_.unload) / p_.unload);
  return (p_.a1 * u1 + (p_.a2 - p_.a1) * u2 + p_.g_normal) * (1 - off) - p_.g_normal;
}

size_t TakeoffPush::Piece(double t) const {
  const auto it = std::upper_bound(breaks_.begin(), breaks_.end(), t);
  const size_t i = it == breaks_.begin() ? 0 : static_cast<size_t>(it - breaks_.begin()) - 1;
  return std::min(i, breaks_.size() - 1);
}

double TakeoffPush::IntegralA(double from, double to) const {
  const double c = 0.5 * (from + to), r = 0.5 * (to - from);
  double sum = 0;
  for (size_t k = 0; k < kNodes.size(); ++k) sum += kWeights[k] * Acceleration(c + r * kNodes[k]);
  return sum * r;
}

double TakeoffPush::MomentA(double from, double to) const {
  const double c = 0.5 * (from + to), r = 0.5 * (to - from);
  double sum = 0;
  for (size_t k = 0; k < kNodes.size(); ++k) {
    const double s = c + r * kNodes[k];
    sum += kWeights[k] * (to - s) * Acceleration(s);
  }
  return sum * r;
}

double TakeoffPush::Velocity(double t) const {
  if (t <= p_.t_hold) return 0;
  const size_t i = Piece(t);
  return velocity_[i] + IntegralA(breaks_[i], t);
}

double TakeoffPush::Displacement(double t) const {
  if (t <= p_.t_hold) return 0;
  const size_t i = Piece(t);
  return displacement_[i] + velocity_[i] * (t - breaks_[i]) + MomentA(breaks_[i], t);
}

double TakeoffPush::MaxVelocity(double* when) const {
  // h' rises while a > 0; a falls through zero once, during the unloading (and may be negative
  // on the curve, where h' dips below zero first). Candidates: the hold (h' = 0) and the zero
  // of a in the unloading window.
  double lo = -p_.unload, hi = 0;
  double best_t = p_.t_hold, best = 0;
  if (Acceleration(lo) > 0) {
    for (int i = 0; i < 200; ++i) {
      const double mid = 0.5 * (lo + hi);
      (Acceleration(mid) > 0 ? lo : hi) = mid;
    }
    const double v = Velocity(lo);
    if (v > best) best = v, best_t = lo;
  } else {
    // The contact force had already dropped below g_n: scan for the last positive stretch.
    const int n = 4000;
    for (int i = 0; i <= n; ++i) {
      const double t = p_.t_hold + (0 - p_.t_hold) * i / n;
      const double v = Velocity(t);
      if (v > best) best = v, best_t = t;
    }
  }
  if (when) *when = best_t;
  return best;
}

}  // namespace skjump
