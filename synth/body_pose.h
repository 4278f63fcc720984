#pragma once
// The synthetic athlete's pose: what the motion model produces and the renderer draws.
#include <array>
#include <functional>

#include <Eigen/Core>

namespace skjump {

// World coordinates in metres (origin at the take-off edge, X forward, Y up), in the athlete's
// right-side plane.
struct BodyPose {
  std::array<Eigen::Vector2d, 7> landmarks;  // order of kLandmarkNames (core/landmarks.h)
  Eigen::Vector2d head = Eigen::Vector2d::Zero();  // centre of the head (with helmet)
  Eigen::Vector2d hand = Eigen::Vector2d::Zero();  // wrist of the right arm
  Eigen::Vector2d heel = Eigen::Vector2d::Zero();  // back of the boot
};

// The pose at any time on the trial clock (s), so the renderer can integrate over the exposure.
using PoseFunction = std::function<BodyPose(double t)>;

}  // namespace skjump
