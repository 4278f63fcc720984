#pragma once
// The synthetic trial's camera: a pinhole (calib/camera_model.h) standing about 10 m from the
// athlete's plane with its optical axis perpendicular to it (looking along world -Z), framing
// the end of the in-run and the first metres of flight.
//
// Horizontally the view spans X = -7 m .. +5 m in the calibration plane Z = 0 (so at 640x480 the
// 2 m calibration frame is about 107 px wide); vertically it is centred on Y = 0.8 m, which at
// 4:3 covers Y = -3.7 .. +5.3 m: the in-run near the edge, the athlete and the landing slope well
// below the edge. Every image size gets the same horizontal angle of view (fx = fy scale with the
// width), so 1280x1024 sees the same width and a little more height.
#include <Eigen/Core>

#include "calib/camera_model.h"

namespace skjump {

inline constexpr double kSyntheticCameraDistance = 10.0;  // m, camera centre to the plane Z = 0
inline constexpr double kSyntheticViewLeft = -7.0;        // m, world X at the image's left border
inline constexpr double kSyntheticViewRight = 5.0;        // m, world X at the image's right border
inline constexpr double kSyntheticViewCentreY = 0.8;      // m, world Y on the optical axis

// The default camera for an image of width x height pixels; k1 is the radial distortion of
// normalised coordinates (OpenCV convention; the image corners are at r of about 0.75, so
// k1 = +-0.1 moves them by about 4 % of r). Throws UsageError when k1 is so negative (about
// below -0.25 at 4:3) that the distortion folds over inside the image.
CameraModel DefaultSyntheticCamera(int width, int height, double k1 = 0);

// Pixel of an athlete landmark: world (x, y) in metres in the athlete's plane, which lies
// plane_offset metres nearer the camera than the calibration plane (Z = plane_offset).
Eigen::Vector2d ProjectAthletePoint(const CameraModel& camera, const Eigen::Vector2d& world, double plane_offset);

}  // namespace skjump
