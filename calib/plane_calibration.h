#pragma once
// The image <-> athlete-plane mapping that every metre of skjump goes through (docs/calibration.md §3):
// a homography from the world plane to undistorted pixels, with optional radial distortion
// about a centre, and the world frame placed at the take-off edge. Optionally a full camera
// model (when intrinsics are known), which maps points in planes parallel to the calibration
// plane at an offset.
#include <filesystem>
#include <optional>

#include <Eigen/Core>

#include "calib/camera_model.h"
#include "core/json_file.h"

namespace skjump {

// Radial distortion in pixel space: p_distorted = c + (p - c)(1 + k1 r^2 + k2 r^4), with
// r = |p - c| / scale (scale = image width, so k1, k2 are of order 0.1 for real lenses).
struct PixelDistortion {
  double k1 = 0, k2 = 0;
  Eigen::Vector2d centre = Eigen::Vector2d::Zero();
  double scale = 1;

  Eigen::Vector2d Distort(const Eigen::Vector2d& undistorted) const;
  Eigen::Vector2d Undistort(const Eigen::Vector2d& distorted) const;
  bool IsIdentity() const { return k1 == 0 && k2 == 0; }
};

class PlaneCalibration {
 public:
  PlaneCalibration() = default;
  // `world_to_pixel` maps (X, Y, 1) in metres on the calibration plane to undistorted pixels.
  PlaneCalibration(const Eigen::Matrix3d& world_to_pixel, PixelDistortion distortion, int width, int height);

  // Pixel -> world (m) in the plane of the landmarks (calibration plane, or plane_offset in front
  // of it when a camera model is present).
  Eigen::Vector2d ToWorld(const Eigen::Vector2d& pixel) const;
  // World (m) -> pixel.
  Eigen::Vector2d ToPixel(const Eigen::Vector2d& world) const;

  int width() const { return width_; }
  int height() const { return height_; }
  const Eigen::Matrix3d& homography() const { return world_to_pixel_; }
  const PixelDistortion& distortion() const { return distortion_; }

  // Full camera path: the plane's pose is known, so points in the plane Z = offset are mapped
  // exactly (removes the out-of-plane scale error of a plain homography).
  void SetCamera(const CameraModel& camera, double plane_offset);
  const std::optional<CameraModel>& camera() const { return camera_; }
  double plane_offset() const { return plane_offset_; }

  // calib.json: the mapping plus whatever report the calibration attaches under "report".
  Json ToJson() const;
  static PlaneCalibration FromJson(const Json& json, const std::string& file);
  static PlaneCalibration Load(const std::filesystem::path& path);
  // Throws InputError when an image (video) of another size is used with this calibration.
  void CheckImageSize(int width, int height, const std::string& source) const;

 private:
  Eigen::Matrix3d world_to_pixel_ = Eigen::Matrix3d::Identity();
  Eigen::Matrix3d pixel_to_world_ = Eigen::Matrix3d::Identity();
  PixelDistortion distortion_;
  int width_ = 0, height_ = 0;
  std::optional<CameraModel> camera_;
  double plane_offset_ = 0;
};

}  // namespace skjump
