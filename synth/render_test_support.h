#pragma once
// Test support for the render_*_test.cpp files: simple, plausible athlete poses (not the motion
// model of synth/, which has its own tests), so the renderer can be checked on its own.
#include <cmath>

#include "core/inrun_profile.h"
#include "synth/body_pose.h"

namespace skjump::render_test {

// A pose given in a local frame (u along `forward`, w perpendicular, up) placed with the ski's
// running surface point under the ankle at `base`. Angles in degrees: shank from u, knee
// (shank-thigh), trunk from u.
inline BodyPose PoseAt(const Eigen::Vector2d& base, const Eigen::Vector2d& forward, double shank_deg, double knee_deg,
                       double trunk_deg) {
  const Eigen::Vector2d u = forward.normalized(), w(-u.y(), u.x());
  auto at = [&](double a, double b) -> Eigen::Vector2d { return base + a * u + b * w; };
  auto dir = [](double deg) { return Eigen::Vector2d(std::cos(deg * M_PI / 180), std::sin(deg * M_PI / 180)); };
  const Eigen::Vector2d ankle_l(0, 0.10);
  const Eigen::Vector2d knee_l = ankle_l + 0.43 * dir(shank_deg);
  const Eigen::Vector2d hip_l = knee_l + 0.43 * dir(shank_deg + 180 - knee_deg);
  const Eigen::Vector2d shoulder_l = hip_l + 0.50 * dir(trunk_deg);
  const Eigen::Vector2d head_l = shoulder_l + 0.22 * dir(trunk_deg + 5);
  const Eigen::Vector2d hand_l = shoulder_l + 0.55 * dir(trunk_deg + 180 + 12);
  BodyPose pose;
  auto local = [&](const Eigen::Vector2d& p) { return at(p.x(), p.y()); };
  pose.landmarks = {local(shoulder_l), local(hip_l), local(knee_l), local(ankle_l), at(0.17, 0.03), at(1.45, 0.03),
                    at(-1.05, 0.03)};
  pose.head = local(head_l);
  pose.hand = local(hand_l);
  pose.heel = at(-0.12, 0.03);
  return pose;
}

// The in-run crouch with the ankle at along-track distance s before the edge.
inline BodyPose InrunPose(const InrunProfile& hill, double s) {
  return PoseAt(hill.SurfacePoint(s), hill.Tangent(s), 50, 80, 20);
}

// An extended flight pose with the ankle near world (x, y), skis 10 deg nose-up of the path.
inline BodyPose FlightPose(double x, double y) {
  return PoseAt({x, y - 0.10}, {std::cos(0.05), std::sin(0.05)}, 75, 160, 40);
}

// A smooth motion at `speed` (m/s): the in-run crouch sliding down the in-run (ankle at
// s = -speed * t), then gliding on along the take-off direction in the same posture.
inline PoseFunction MovingPose(const InrunProfile& hill, double speed) {
  return [&hill, speed](double t) {
    const double s = -speed * t;
    if (s >= 0) return InrunPose(hill, s);
    BodyPose pose = InrunPose(hill, 0);
    const Eigen::Vector2d shift = -s * hill.Tangent(0);
    for (auto& p : pose.landmarks) p += shift;
    pose.head += shift;
    pose.hand += shift;
    pose.heel += shift;
    return pose;
  };
}

}  // namespace skjump::render_test

#include <opencv2/core.hpp>
#include <optional>
#include <vector>

namespace skjump::render_test {

// "Simple thresholding": the centroid of the bright connected blob (mean of B, G, R above
// `threshold`) that contains the pixel nearest `expected`, searched within `radius` px.
// Empty when no such blob exists. `weighted` uses (grey - floor) as weights instead of 1.
inline std::optional<Eigen::Vector2d> BlobCentroid(const cv::Mat& bgr, const Eigen::Vector2d& expected, double radius,
                                                   double threshold, bool weighted = false, double floor = 15) {
  const int cx = static_cast<int>(std::lround(expected.x())), cy = static_cast<int>(std::lround(expected.y()));
  const int r = static_cast<int>(std::ceil(radius));
  auto grey = [&](int x, int y) {
    const cv::Vec3b& v = bgr.at<cv::Vec3b>(y, x);
    return (v[0] + v[1] + v[2]) / 3.0;
  };
  auto inside = [&](int x, int y) {
    return x >= 0 && y >= 0 && x < bgr.cols && y < bgr.rows && std::abs(x - cx) <= r && std::abs(y - cy) <= r;
  };
  if (!inside(cx, cy) || grey(cx, cy) <= threshold) return std::nullopt;
  std::vector<std::pair<int, int>> stack{{cx, cy}};
  std::vector<char> seen((2 * r + 1) * (2 * r + 1), 0);
  seen[(cy - cy + r) * (2 * r + 1) + (cx - cx + r)] = 1;
  double sx = 0, sy = 0, sw = 0;
  while (!stack.empty()) {
    const auto [x, y] = stack.back();
    stack.pop_back();
    const double w = weighted ? grey(x, y) - floor : 1.0;
    sx += w * x;
    sy += w * y;
    sw += w;
    for (const auto& [dx, dy] : {std::pair{1, 0}, std::pair{-1, 0}, std::pair{0, 1}, std::pair{0, -1}}) {
      const int nx = x + dx, ny = y + dy;
      if (!inside(nx, ny)) continue;
      char& s = seen[(ny - cy + r) * (2 * r + 1) + (nx - cx + r)];
      if (s || grey(nx, ny) <= threshold) continue;
      s = 1;
      stack.push_back({nx, ny});
    }
  }
  return Eigen::Vector2d(sx / sw, sy / sw);
}

}  // namespace skjump::render_test
