#include "synth/render_athlete.h"

#include <cmath>

namespace skjump {
namespace {

const cv::Vec3b kSki(0, 200, 250);
const cv::Vec3b kBoot(35, 35, 40);
const cv::Vec3b kShank(45, 55, 185);
const cv::Vec3b kThigh(35, 110, 225);
const cv::Vec3b kTrunk(50, 60, 205);
const cv::Vec3b kArm(60, 70, 160);
const cv::Vec3b kNeck(90, 130, 200);
const cv::Vec3b kHelmet(140, 50, 25);

Eigen::Vector2d UnitOr(const Eigen::Vector2d& v, const Eigen::Vector2d& fallback) {
  const double n = v.norm();
  return n > 1e-9 ? Eigen::Vector2d(v / n) : fallback;
}

}  // namespace

std::vector<AthleteShape> AthleteShapes(const BodyPose& pose, double marker_radius) {
  const auto& L = pose.landmarks;
  const Eigen::Vector2d shoulder = L[0], hip = L[1], knee = L[2], ankle = L[3], toe = L[4], tip = L[5], tail = L[6];
  std::vector<AthleteShape> shapes;
  shapes.reserve(24);

  // Ski: a thin bar tail -> tip, about 3.5 cm thick.
  shapes.push_back({TaperedCapsule(tail, 0.018, tip, 0.015, 16), kSki});
  shapes.push_back({TaperedCapsule(hip, 0.125, shoulder, 0.115), kTrunk});
  shapes.push_back({TaperedCapsule(shoulder, 0.055, pose.head, 0.05), kNeck});
  shapes.push_back({CirclePolygon(pose.head, 0.12, 40), kHelmet});
  shapes.push_back({TaperedCapsule(hip, 0.085, knee, 0.062), kThigh});
  shapes.push_back({TaperedCapsule(knee, 0.058, ankle, 0.045), kShank});

  // Boot: sole heel -> toe, rising to a cuff around the lower shank.
  const Eigen::Vector2d forward = UnitOr(toe - pose.heel, {1, 0});
  Eigen::Vector2d up(-forward.y(), forward.x());
  if (up.dot(knee - ankle) < 0) up = -up;
  const Eigen::Vector2d shank_up = UnitOr(knee - ankle, up);
  const Eigen::Vector2d shank_fwd(shank_up.y(), -shank_up.x());
  const Eigen::Vector2d front = shank_fwd.dot(forward) >= 0 ? shank_fwd : Eigen::Vector2d(-shank_fwd);
  const Eigen::Vector2d cuff = ankle + 0.13 * shank_up;
  shapes.push_back({ConvexHull({pose.heel, toe, toe + 0.06 * up, cuff + 0.06 * front, cuff - 0.065 * front,
                                pose.heel + 0.05 * up}),
                    kBoot});

  shapes.push_back({TaperedCapsule(shoulder, 0.048, pose.hand, 0.038), kArm});
  shapes.push_back({CirclePolygon(pose.hand, 0.045, 24), kArm});

  // All rings before all discs: where two markers come close, a ring never cuts into a disc.
  if (marker_radius > 0) {
    for (const auto& p : L) shapes.push_back({CirclePolygon(p, kMarkerRingFactor * marker_radius, 64), kMarkerRing});
    for (const auto& p : L) shapes.push_back({CirclePolygon(p, marker_radius, 64), kMarkerDisc});
  }
  return shapes;
}

}  // namespace skjump
