#include "synth/render_athlete.h"

#include <cmath>

namespace skjump {
namespace {

Eigen::Vector2d UnitOr(const Eigen::Vector2d& v, const Eigen::Vector2d& fallback) {
  const double n = v.norm();
  return n > 1e-9 ? Eigen::Vector2d(v / n) : fallback;
}

// The limb axis through each landmark (kLandmarkNames order), across which a tape band lies.
Eigen::Vector2d LimbAxis(const BodyPose& pose, size_t landmark) {
  const auto& L = pose.landmarks;
  const Eigen::Vector2d axes[7] = {L[0] - L[1], L[2] - L[1], L[3] - L[2], L[3] - L[2], L[4] - pose.heel, L[5] - L[6], L[5] - L[6]};
  return UnitOr(axes[landmark], {1, 0});
}

// A rectangle centred on c: half-length a along `axis`, half-width b across it.
Polygon Band(const Eigen::Vector2d& c, const Eigen::Vector2d& axis, double a, double b) {
  const Eigen::Vector2d n(-axis.y(), axis.x());
  return Densify({c - a * axis - b * n, c + a * axis - b * n, c + a * axis + b * n, c - a * axis + b * n}, 0.01);
}

void AddMarkers(const BodyPose& pose, double r, MarkerStyle style, std::vector<AthleteShape>& shapes) {
  const auto& L = pose.landmarks;
  switch (style) {
    case MarkerStyle::kNone: return;
    case MarkerStyle::kDisc:
      for (const auto& p : L) shapes.push_back({CirclePolygon(p, kMarkerRingFactor * r, 64), kMarkerRing});
      for (const auto& p : L) shapes.push_back({CirclePolygon(p, r, 64), kMarkerDisc});
      return;
    case MarkerStyle::kWhite:
      for (const auto& p : L) shapes.push_back({CirclePolygon(p, r, 64), kMarkerDisc});
      return;
    case MarkerStyle::kRings:
      for (const auto& p : L)
        for (int k = 0; k < 4; ++k)
          shapes.push_back({CirclePolygon(p, kMarkerRingFactor * r * (1 - 0.2 * k), 64), k % 2 ? kMarkerDisc : kMarkerRing});
      return;
    case MarkerStyle::kTape:
      for (size_t i = 0; i < L.size(); ++i)
        shapes.push_back({Band(L[i], LimbAxis(pose, i), kTapeHalfWidth * r, kTapeHalfLength * r), cv::Vec3b(170, 245, 250)});
      return;
  }
}

}  // namespace

std::vector<AthleteShape> AthleteShapes(const BodyPose& pose, double marker_radius, const AthleteLook& look,
                                        MarkerStyle style) {
  const auto& L = pose.landmarks;
  const Eigen::Vector2d shoulder = L[0], hip = L[1], knee = L[2], ankle = L[3], toe = L[4], tip = L[5], tail = L[6];
  std::vector<AthleteShape> shapes;
  shapes.reserve(24);

  // Ski: a thin bar tail -> tip, about 3.5 cm thick.
  shapes.push_back({TaperedCapsule(tail, 0.018, tip, 0.015, 16), look.ski});
  shapes.push_back({TaperedCapsule(hip, 0.125, shoulder, 0.115), look.trunk});
  shapes.push_back({TaperedCapsule(shoulder, 0.055, pose.head, 0.05), look.neck});
  shapes.push_back({CirclePolygon(pose.head, 0.12, 40), look.helmet});
  shapes.push_back({TaperedCapsule(hip, 0.085, knee, 0.062), look.thigh});
  shapes.push_back({TaperedCapsule(knee, 0.058, ankle, 0.045), look.shank});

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
                    look.boot});

  shapes.push_back({TaperedCapsule(shoulder, 0.048, pose.hand, 0.038), look.arm});
  shapes.push_back({CirclePolygon(pose.hand, 0.045, 24), look.glove});

  if (marker_radius > 0) AddMarkers(pose, marker_radius, style, shapes);
  return shapes;
}

}  // namespace skjump
