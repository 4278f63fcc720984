#pragma once
// A pinhole camera with radial distortion (OpenCV's convention), used to render synthetic trials
// and, when intrinsics are known, to map points off the calibration plane.
//
// World 3-D frame: X forward along the jump (image right in the right-side view), Y up, Z out of
// the athlete's plane towards the camera; the calibration frame stands in Z = 0 and the athlete's
// right-side landmarks lie in Z = plane_offset. Camera frame: x right, y down, z along the
// optical axis (OpenCV).
#include <Eigen/Core>

#include "core/json_file.h"

namespace skjump {

struct CameraModel {
  double fx = 0, fy = 0, cx = 0, cy = 0;  // px
  double k1 = 0, k2 = 0;                  // radial distortion of normalised coordinates
  // Further terms of OpenCV's model (calibrateCamera's k3 and tangential p1, p2), zero unless
  // intrinsics from a real calibration carry them.
  double k3 = 0, p1 = 0, p2 = 0;
  Eigen::Matrix3d R = Eigen::Matrix3d::Identity();  // world -> camera rotation
  Eigen::Vector3d t = Eigen::Vector3d::Zero();      // world -> camera translation
  int width = 0, height = 0;

  // Pixel of a world point (u right, v down, pixel centres at integer coordinates).
  Eigen::Vector2d Project(const Eigen::Vector3d& world) const;
  // Normalised undistorted coordinates of a pixel (inverts the distortion iteratively).
  Eigen::Vector2d Undistort(const Eigen::Vector2d& pixel) const;
  // The world point on the plane Z = z that images at `pixel`.
  Eigen::Vector3d BackProjectToPlane(const Eigen::Vector2d& pixel, double z) const;
  Eigen::Vector3d Centre() const { return -R.transpose() * t; }

  // A camera at `centre` whose optical axis points along -Z (perpendicular to the athlete's
  // plane), with the image's x axis along world X.
  static CameraModel LookingAlongMinusZ(double fx, double fy, int width, int height, const Eigen::Vector3d& centre);

  Json ToJson() const;
  static CameraModel FromJson(const Json& json, const std::string& file);
};

}  // namespace skjump
