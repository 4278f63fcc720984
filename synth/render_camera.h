#pragma once
// The synthetic trial's camera: a pinhole (calib/camera_model.h) standing about 10 m from the
// athlete's plane with its optical axis perpendicular to it (looking along world -Z), framing
// the end of the in-run and the first metres of flight.
//
// The study's view (thesis 4.2.2: from about 7 m before the edge to 5 m after it) for the whole
// athlete: horizontally X = -8.5 m .. +8 m in the calibration plane Z = 0, so the skis and the
// head are in the picture from the ankle 7 m before the edge until it is 6 m past it (the ski tip
// is about 1.7 m ahead of the ankle in the early flight, the head about 1.3 m). At the default
// 1280x720 that is 77.6 px per metre (the 2 m calibration frame about 155 px wide; 640x480 gives
// 38.8 px/m, too few for the tracker's bounds); vertically the view is centred on Y = 0.8 m,
// which at 16:9 covers Y = -3.8 .. +5.4 m: the in-run near the
// edge, the athlete and the landing slope below the edge. Every image size gets the same
// horizontal angle of view (fx = fy scale with the width). docs/camera_setup.md explains the
// choice for a real camera.
#include <Eigen/Core>

#include "calib/camera_model.h"

namespace skjump {

inline constexpr double kSyntheticCameraDistance = 10.0;  // m, camera centre to the plane Z = 0
inline constexpr double kSyntheticViewLeft = -8.5;        // m, world X at the image's left border
inline constexpr double kSyntheticViewRight = 8.0;        // m, world X at the image's right border
inline constexpr double kSyntheticViewCentreY = 0.8;      // m, world Y on the optical axis

// The default camera for an image of width x height pixels; k1 is the radial distortion of
// normalised coordinates (OpenCV convention; the image corners are at r of about 0.95 at 16:9,
// so k1 = +-0.1 moves them by about 9 % of r). Throws UsageError when k1 is so negative (about
// below -0.13 at 4:3, -0.16 at 16:9) that the distortion folds over inside the image.
CameraModel DefaultSyntheticCamera(int width, int height, double k1 = 0);
// The same camera at `distance` m from the plane Z = 0 with a focal length `zoom` times the one
// that frames the study's view from there, rolled by roll_deg about its optical axis
// (counter-clockwise in the image). distance 10, zoom 1, roll 0 is DefaultSyntheticCamera.
CameraModel SceneCamera(int width, int height, double k1, double distance, double zoom, double roll_deg);

// Pixel of an athlete landmark: world (x, y) in metres in the athlete's plane, which lies
// plane_offset metres nearer the camera than the calibration plane (Z = plane_offset).
Eigen::Vector2d ProjectAthletePoint(const CameraModel& camera, const Eigen::Vector2d& world, double plane_offset);

}  // namespace skjump
