#pragma once
// Camera models for a calibration: from known intrinsics (OpenCV's calibrateCamera output) plus
// the plane's pose (PnP), estimated from several views of the frame (Zhang's method via
// cv::calibrateCamera), or approximated from the plane homography alone (for the report's
// scale-error estimate).
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "calib/camera_model.h"

namespace skjump {

// Reads intrinsics written by OpenCV's FileStorage (YAML, XML or JSON) with `camera_matrix`
// (3x3) and `distortion_coefficients` (k1, k2[, p1, p2[, k3]]); `image_width`/`image_height`
// when present must match `width` x `height`. The pose is left at identity.
CameraModel LoadOpenCvIntrinsics(const std::filesystem::path& path, int width, int height);

// Writes intrinsics in the same format (for --save-intrinsics and the tests).
std::string OpenCvIntrinsicsYaml(const CameraModel& camera);

// The pose of the plane Z = 0 (world X, Y in metres) seen by a camera of known intrinsics:
// PnP (IPPE for planar points, then iterative refinement) on the control points.
CameraModel SolvePlanePose(const CameraModel& intrinsics, const std::vector<Eigen::Vector2d>& plane,
                           const std::vector<Eigen::Vector2d>& pixels, const std::string& source);

struct ViewPoints {
  std::string source;                   // the image it came from
  std::vector<Eigen::Vector2d> plane;   // frame-system points (m)
  std::vector<Eigen::Vector2d> pixels;
};

// Intrinsics (fx, fy, cx, cy, k1, k2) from several views of the frame in different poses.
// Throws InputError when there are fewer than 3 usable views. `rms_px` receives the
// reprojection RMS of the fit.
CameraModel EstimateIntrinsicsFromViews(const std::vector<ViewPoints>& views, int width, int height, double* rms_px);

// The camera's pose from its intrinsics (`camera`'s fx, fy, cx, cy) and a homography from the
// plane Z = 0 to undistorted pixels: [r1 r2 t] ~ K^-1 H, R made orthonormal, the plane in front.
CameraModel PoseFromHomography(CameraModel camera, const Eigen::Matrix3d& world_to_pixel);

// A camera consistent with a plane homography (plane -> undistorted px), principal point at the
// image centre and square pixels. The focal length comes from the homography when the view is
// oblique enough (tilt >= min_tilt_deg) to determine it; otherwise std::nullopt.
std::optional<CameraModel> CameraFromHomography(const Eigen::Matrix3d& world_to_pixel, int width, int height,
                                                double min_tilt_deg = 10);

// The camera at perpendicular distance `distance` from the plane that reproduces the homography
// (the focal length is distance x pixels per metre): the fallback when the distance cannot be
// measured.
CameraModel CameraAtDistance(const Eigen::Matrix3d& world_to_pixel, int width, int height, double distance);

// Tilt of the optical axis from the plane's normal (deg).
double CameraTiltDeg(const CameraModel& camera);

}  // namespace skjump
