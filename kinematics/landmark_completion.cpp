#include "kinematics/landmark_completion.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

namespace skjump {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

bool Seen(const Eigen::Vector2d& p) { return std::isfinite(p.x()) && std::isfinite(p.y()); }

// Seen and not flagged by the tracker (quality NaN = not known = trusted).
struct Trust {
  const LandmarkSeries& s;
  double min_quality;
  bool operator()(int l, size_t r) const { return Seen(s.points[l][r]) && !(s.quality[l][r] < min_quality); }
};

double Median(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  const size_t m = v.size() / 2;
  return v.size() % 2 ? v[m] : 0.5 * (v[m - 1] + v[m]);
}

double Cross(const Eigen::Vector2d& a, const Eigen::Vector2d& b) { return a.x() * b.y() - a.y() * b.x(); }

Eigen::Vector2d Perp(const Eigen::Vector2d& u) { return {-u.y(), u.x()}; }

std::string Count(int n) { return std::to_string(n) + (n == 1 ? " frame" : " frames"); }

// One end of the ski (`target`) from the rigid ski group: its coordinates in the frame with
// origin toe and x-axis along toe -> `axis` (the other end). References and inputs come from
// `observed`, so a point completed into `s` never serves as either.
CompletedLandmark CompleteSkiEnd(const LandmarkSeries& observed, LandmarkSeries& s, int toe, int axis, int target,
                                 const LandmarkCompletionOptions& o) {
  const std::string& target_name = observed.names[target];
  CompletedLandmark c{target_name, "rigid ski group (toe, " + observed.names[axis] + ")", {}, 0, {}, {}, {}, ""};
  const auto& P = observed.points;
  const Trust ok{observed, o.min_quality};
  std::vector<double> along, across;
  for (size_t r = 0; r < observed.rows(); ++r) {
    if (!ok(toe, r) || !ok(axis, r) || !ok(target, r)) continue;
    const Eigen::Vector2d x = P[axis][r] - P[toe][r];
    if (!(x.norm() > 0)) continue;
    const Eigen::Vector2d e = x.normalized(), d = P[target][r] - P[toe][r];
    along.push_back(d.dot(e));
    across.push_back(d.dot(Perp(e)));
  }
  c.reference_frames = static_cast<int>(along.size());
  if (c.reference_frames < o.min_reference_frames) {
    c.problem = "only " + Count(c.reference_frames) + " with toe, ski_tip and ski_tail seen (needs " +
                std::to_string(o.min_reference_frames) + "): the " + target_name + " is not completed";
    return c;
  }
  const double a = Median(along), b = Median(across);
  c.geometry = {a, b};
  for (size_t r = 0; r < observed.rows(); ++r) {
    if (ok(target, r) || !ok(toe, r) || !ok(axis, r)) continue;
    const Eigen::Vector2d x = P[axis][r] - P[toe][r];
    if (!(x.norm() > 0)) continue;
    const Eigen::Vector2d e = x.normalized();
    if (Seen(P[target][r])) c.replaced_flagged.push_back(observed.frames[r]);
    s.points[target][r] = P[toe][r] + a * e + b * Perp(e);
    s.quality[target][r] = kNaN;
    c.frames.push_back(observed.frames[r]);
  }
  return c;
}

// Ankle from the circles around the knee (shank) and the toe (foot).
CompletedLandmark CompleteAnkle(LandmarkSeries& s, int knee, int ankle, int toe, const LandmarkCompletionOptions& o) {
  CompletedLandmark c{"ankle", "knee-toe circles", {}, 0, {}, {}, {}, ""};
  const auto& P = s.points;
  const Trust ok{s, o.min_quality};
  std::vector<double> shank, foot;
  int positive = 0;
  for (size_t r = 0; r < s.rows(); ++r) {
    if (!ok(knee, r) || !ok(ankle, r) || !ok(toe, r)) continue;
    shank.push_back((P[ankle][r] - P[knee][r]).norm());
    foot.push_back((P[toe][r] - P[ankle][r]).norm());
    if (Cross(P[toe][r] - P[knee][r], P[ankle][r] - P[knee][r]) > 0) ++positive;
  }
  c.reference_frames = static_cast<int>(shank.size());
  if (c.reference_frames < o.min_reference_frames) {
    c.problem = "only " + Count(c.reference_frames) + " with knee, ankle and toe seen (needs " +
                std::to_string(o.min_reference_frames) + "): the ankle is not completed";
    return c;
  }
  const double l1 = Median(shank), l2 = Median(foot);
  const double side = 2 * positive >= c.reference_frames ? 1.0 : -1.0;
  c.geometry = {l1, l2, side};
  for (size_t r = 0; r < s.rows(); ++r) {
    if (ok(ankle, r) || !ok(knee, r) || !ok(toe, r)) continue;
    const Eigen::Vector2d kt = P[toe][r] - P[knee][r];
    const double d = kt.norm();
    if (!(d > 0) || d > l1 + l2 + o.circle_tolerance || d < std::abs(l1 - l2) - o.circle_tolerance) {
      c.unreachable.push_back(s.frames[r]);
      continue;
    }
    const Eigen::Vector2d u = kt / d;
    // Within the tolerance the distance is taken at the nearest reachable one (tangent circles).
    const double dc = std::clamp(d, std::abs(l1 - l2), l1 + l2);
    const double a = (l1 * l1 - l2 * l2 + dc * dc) / (2 * dc);  // along knee->toe from the knee
    const double h = std::sqrt(std::max(0.0, l1 * l1 - a * a));
    if (Seen(P[ankle][r])) c.replaced_flagged.push_back(s.frames[r]);
    s.points[ankle][r] = P[knee][r] + a * u + side * h * Perp(u);
    s.quality[ankle][r] = kNaN;
    c.frames.push_back(s.frames[r]);
  }
  return c;
}

}  // namespace

LandmarkCompletion CompleteHiddenLandmarks(const LandmarkSeries& world, const LandmarkCompletionOptions& options) {
  if (world.unit != LandmarkUnit::kMetres)
    throw std::invalid_argument("CompleteHiddenLandmarks needs landmarks in metres (world coordinates)");
  LandmarkCompletion out;
  out.series = world;
  LandmarkSeries& s = out.series;
  s.quality.resize(s.names.size());
  for (auto& q : s.quality) q.resize(s.rows(), kNaN);
  const int knee = s.IndexOf("knee"), ankle = s.IndexOf("ankle"), toe = s.IndexOf("toe"), tip = s.IndexOf("ski_tip"),
            tail = s.IndexOf("ski_tail");
  // The references come from the observed series only: the ski ends are measured on `observed`,
  // and the ankle's inputs (knee, toe) are never completed.
  LandmarkSeries observed = s;
  if (toe >= 0 && tip >= 0 && tail >= 0) {
    out.completed.push_back(CompleteSkiEnd(observed, s, toe, tip, tail, options));
    out.completed.push_back(CompleteSkiEnd(observed, s, toe, tail, tip, options));
  }
  if (knee >= 0 && ankle >= 0 && toe >= 0) out.completed.push_back(CompleteAnkle(s, knee, ankle, toe, options));
  return out;
}

}  // namespace skjump
