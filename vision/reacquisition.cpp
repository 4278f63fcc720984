#include "vision/reacquisition.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace skjump {

std::optional<Rigid2> FitRigid(const std::vector<Eigen::Vector2d>& from, const std::vector<Eigen::Vector2d>& to) {
  if (from.size() != to.size() || from.size() < 2) return std::nullopt;
  Eigen::Vector2d cf = Eigen::Vector2d::Zero(), ct = Eigen::Vector2d::Zero();
  for (size_t i = 0; i < from.size(); ++i) {
    cf += from[i];
    ct += to[i];
  }
  cf /= double(from.size());
  ct /= double(to.size());
  // The rotation angle maximising sum of (R a_i) . b_i: atan2(sum a x b, sum a . b).
  double dot = 0, cross = 0, spread = 0;
  for (size_t i = 0; i < from.size(); ++i) {
    const Eigen::Vector2d a = from[i] - cf, b = to[i] - ct;
    dot += a.dot(b);
    cross += a.x() * b.y() - a.y() * b.x();
    spread += a.squaredNorm();
  }
  if (spread < 1e-6 || std::hypot(dot, cross) < 1e-9) return std::nullopt;
  const double angle = std::atan2(cross, dot);
  Rigid2 rigid;
  rigid.rotation << std::cos(angle), -std::sin(angle), std::sin(angle), std::cos(angle);
  rigid.translation = ct - rigid.rotation * cf;
  return rigid;
}

CandidateChoice ChooseCandidate(const std::vector<ReacquireCandidate>& candidates, const Eigen::Vector2d& predicted,
                                double max_distance, const std::vector<LengthConstraint>& constraints,
                                const std::vector<Eigen::Vector2d>& occupied, double min_separation, double margin) {
  CandidateChoice choice;
  double best = std::numeric_limits<double>::infinity(), runner_up = best;
  for (size_t i = 0; i < candidates.size(); ++i) {
    const Eigen::Vector2d& p = candidates[i].position;
    if (!p.allFinite()) continue;
    const double distance = (p - predicted).norm();
    if (distance > max_distance) continue;
    bool ok = true;
    for (const auto& c : constraints)
      if (std::abs((p - c.anchor).norm() - c.length) > c.tolerance_px) ok = false;
    for (const auto& o : occupied)
      if ((p - o).norm() < min_separation) ok = false;
    if (!ok) continue;
    ++choice.plausible;
    if (distance < best) {
      runner_up = best;
      best = distance;
      choice.index = static_cast<int>(i);
    } else {
      runner_up = std::min(runner_up, distance);
    }
  }
  if (choice.plausible > 1 && runner_up - best < margin) {
    choice.ambiguous = true;
    choice.index = -1;
  }
  return choice;
}

}  // namespace skjump
