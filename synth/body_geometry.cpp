#include "synth/body_geometry.h"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <stdexcept>

#include "core/error.h"
#include "core/landmarks.h"

namespace skjump {
namespace {

constexpr double kDeg = std::numbers::pi / 180.0;

enum : int { kShoulder = 0, kHip, kKnee, kAnkle, kToe, kSkiTip, kSkiTail };

Eigen::Vector2d Rotated(const Eigen::Vector2d& v, double deg) {
  const double c = std::cos(deg * kDeg), s = std::sin(deg * kDeg);
  return {c * v.x() - s * v.y(), s * v.x() + c * v.y()};
}

}  // namespace

Eigen::Vector2d Direction(double deg) { return {std::cos(deg * kDeg), std::sin(deg * kDeg)}; }

double AngleOf(const Eigen::Vector2d& v) { return std::atan2(v.y(), v.x()) / kDeg; }

BodyGeometry BodyGeometry::ForAthlete(const AnthropometricTable& table, const Athlete& athlete) {
  BodyGeometry g;
  const double h = athlete.height;
  g.thigh = table.Find("thigh").length_per_height * h;
  g.shank = table.Find("shank").length_per_height * h;
  g.foot = table.Find("foot").length_per_height * h;
  g.hat = table.Find("trunk").length_per_height * h;
  g.head = table.Find("head_neck").length_per_height * h;
  g.arm = table.Find("arms").length_per_height * h;
  const EquipmentItem* skis = nullptr;
  for (const auto& item : athlete.equipment)
    if (item.segment == "skis") skis = &item;
  if (!skis)
    throw InputError("equipment", "items", "has no skis", "the synthetic athlete needs an item on segment 'skis'");
  g.ski_length = skis->length_per_height.value_or(1.46) * h;
  // Boot and binding: sizes of a 1.75 m athlete's boot, scaled with the height like the foot.
  const double scale = h / 1.75;
  g.ski_half_thickness = 0.018;
  g.toe_x = 0.43 * g.ski_length - 0.06 * scale;
  g.toe_y = 0.045 * scale;
  g.ankle_y = 0.12 * scale;
  g.foot_angle = std::asin((g.ankle_y - g.toe_y) / g.foot) / kDeg;
  const double ankle_back = g.foot * std::cos(g.foot_angle * kDeg);
  g.heel_from_toe = Eigen::Vector2d(-(ankle_back + 0.075 * scale), 0.035 * scale - g.toe_y);
  g.model = BuildVideoSegmentModel(table, athlete);
  return g;
}

BodyPose BuildPose(const BodyGeometry& g, const BodyAngles& a, const Eigen::Vector2d& tail) {
  if (!(a.knee > 0 && a.knee < 180)) throw std::domain_error("synthetic pose: knee angle outside (0, 180)");
  BodyPose pose;
  auto& p = pose.landmarks;
  // Ski landmarks on the ski's centre line, half its thickness above the running surface.
  const Eigen::Vector2d centre_line = Rotated(Eigen::Vector2d(0, g.ski_half_thickness), a.gamma);
  p[kSkiTail] = tail + centre_line;
  p[kSkiTip] = tail + g.ski_length * Direction(a.gamma) + centre_line;
  p[kToe] = tail + Rotated(Eigen::Vector2d(g.toe_x, g.toe_y), a.gamma);
  // The foot hinges about the toe: the heel lifts by rotating clockwise.
  p[kAnkle] = p[kToe] + g.foot * Direction(a.gamma + 180.0 - g.foot_angle - a.heel_lift);
  pose.heel = p[kToe] + Rotated(g.heel_from_toe, a.gamma - a.heel_lift);
  // Leg triangle: hip-ankle distance from the knee angle; the knee lies in front of that line.
  const double knee = a.knee * kDeg;
  const double d = std::sqrt(g.thigh * g.thigh + g.shank * g.shank - 2 * g.thigh * g.shank * std::cos(knee));
  const double at_ankle = std::acos(std::clamp((g.shank * g.shank + d * d - g.thigh * g.thigh) / (2 * g.shank * d), -1.0, 1.0));
  p[kHip] = p[kAnkle] + d * Direction(a.tau);
  p[kKnee] = p[kAnkle] + g.shank * Direction(a.tau - at_ankle / kDeg);
  p[kShoulder] = p[kHip] + g.hat * Direction(a.kappa);
  pose.head = p[kShoulder] + g.head * Direction(a.kappa + g.head_angle);
  pose.hand = p[kShoulder] + g.arm * Direction(a.kappa + g.arm_angle);
  return pose;
}

Eigen::Vector2d PoseCentreOfGravity(const BodyGeometry& geometry, const BodyPose& pose) {
  return CentreOfGravity(geometry.model, pose.landmarks);
}

BodyPose Translated(const BodyPose& pose, const Eigen::Vector2d& offset) {
  BodyPose moved = pose;
  for (auto& point : moved.landmarks) point += offset;
  moved.head += offset;
  moved.hand += offset;
  moved.heel += offset;
  return moved;
}

}  // namespace skjump
