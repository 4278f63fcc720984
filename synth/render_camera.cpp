#include "synth/render_camera.h"

#include <cmath>
#include <string>

#include <Eigen/Geometry>

#include "core/error.h"

namespace skjump {

CameraModel DefaultSyntheticCamera(int width, int height, double k1) {
  if (width < 16 || height < 16) throw UsageError("synthetic camera: the image must be at least 16x16 px");
  // Same horizontal angle of view for every size: the plane Z = 0 spans the view's width.
  const double f = width * kSyntheticCameraDistance / (kSyntheticViewRight - kSyntheticViewLeft);
  const Eigen::Vector3d centre(0.5 * (kSyntheticViewLeft + kSyntheticViewRight), kSyntheticViewCentreY,
                               kSyntheticCameraDistance);
  CameraModel camera = CameraModel::LookingAlongMinusZ(f, f, width, height, centre);
  camera.k1 = k1;
  // Strong barrel distortion folds over: r (1 + k1 r^2) peaks at r = 1 / sqrt(-3 k1). The image
  // corners must image points inside the fold, or the picture would not be a camera's.
  const double corner = std::hypot(camera.cx + 0.5, camera.cy + 0.5) / f;  // distorted radius
  if (k1 < 0 && 2.0 / 3.0 / std::sqrt(-3 * k1) <= 1.02 * corner)
    throw UsageError("--k1 " + std::to_string(k1) + " folds the image corners over (barrel distortion too strong for " +
                     std::to_string(width) + "x" + std::to_string(height) + "); use k1 >= " +
                     std::to_string(-std::pow(2.0 / 3.0 / (1.02 * corner), 2) / 3));
  return camera;
}

CameraModel SceneCamera(int width, int height, double k1, double distance, double zoom, double roll_deg) {
  CameraModel camera = DefaultSyntheticCamera(width, height, k1);
  if (distance == kSyntheticCameraDistance && zoom == 1 && roll_deg == 0) return camera;
  const double f = zoom * width * distance / (kSyntheticViewRight - kSyntheticViewLeft);
  const Eigen::Vector3d centre(0.5 * (kSyntheticViewLeft + kSyntheticViewRight), kSyntheticViewCentreY, distance);
  CameraModel scene = CameraModel::LookingAlongMinusZ(f, f, width, height, centre);
  scene.k1 = k1;
  // Image y points down: a counter-clockwise roll in the image turns the camera frame about z by -roll.
  const double r = -roll_deg * M_PI / 180;
  Eigen::Matrix3d roll;
  roll << std::cos(r), -std::sin(r), 0, std::sin(r), std::cos(r), 0, 0, 0, 1;
  scene.R = roll * scene.R;
  scene.t = -scene.R * centre;
  return scene;
}

Eigen::Vector2d ProjectAthletePoint(const CameraModel& camera, const Eigen::Vector2d& world, double plane_offset) {
  return camera.Project(Eigen::Vector3d(world.x(), world.y(), plane_offset));
}

}  // namespace skjump
