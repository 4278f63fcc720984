#include "synth/truth_posture.h"

#include <cmath>
#include <numbers>

namespace skjump {
namespace {

constexpr double kDeg = std::numbers::pi / 180.0;
enum : int { kShoulder = 0, kHip, kKnee, kAnkle, kToe, kSkiTip, kSkiTail };

double Ang(const Eigen::Vector2d& v) { return std::atan2(v.y(), v.x()) / kDeg; }

}  // namespace

double InteriorAngle(const Eigen::Vector2d& a, const Eigen::Vector2d& b, const Eigen::Vector2d& c) {
  const Eigen::Vector2d u = a - b, w = c - b;
  return std::atan2(std::abs(u.x() * w.y() - u.y() * w.x()), u.dot(w)) / kDeg;
}

TruthPosture ComputeTruthPosture(const std::array<Eigen::Vector2d, 7>& p, const Eigen::Vector2d& velocity) {
  TruthPosture q;
  q.beta = Ang(velocity);
  q.gamma = Ang(p[kSkiTip] - p[kSkiTail]);
  q.alpha = q.gamma - q.beta;
  q.tau = Ang(p[kHip] - p[kAnkle]);
  q.kappa = Ang(p[kShoulder] - p[kHip]);
  q.theta = q.tau - q.gamma;
  q.epsilon = 180 + q.kappa - q.tau;
  q.sigma = 180 - q.epsilon;
  q.knee = InteriorAngle(p[kHip], p[kKnee], p[kAnkle]);
  q.hip = InteriorAngle(p[kShoulder], p[kHip], p[kKnee]);
  q.thigh = Ang(p[kHip] - p[kKnee]);
  q.shank = Ang(p[kKnee] - p[kAnkle]);
  q.foot = Ang(p[kAnkle] - p[kToe]);
  return q;
}

const std::vector<std::string>& TruthPostureNames() {
  static const std::vector<std::string> names = {"beta",    "gamma", "alpha", "tau",   "kappa", "theta", "epsilon",
                                                 "sigma",   "knee",  "hip",   "thigh", "shank", "foot"};
  return names;
}

std::vector<double> TruthPostureValues(const TruthPosture& q) {
  return {q.beta, q.gamma, q.alpha, q.tau, q.kappa, q.theta, q.epsilon, q.sigma, q.knee, q.hip, q.thigh, q.shank, q.foot};
}

}  // namespace skjump
