#pragma once
// calib.png of a synthetic trial: the trial's camera viewing the 2 m x 2 m calibration frame that
// stands in the calibration plane Z = 0 over the in-run near the edge, with a tag36h11 AprilTag
// centred on each corner (docs/calibration.md §1: id 0 bottom-left, 1 bottom-right, 2 top-right,
// 3 top-left as seen by the camera), the frame's bars (their centre lines meet at the corners) and
// the scene with the take-off edge (world origin) visible.
//
// Pixel convention: corners_px and origin_px use skjump's (pixel centres at integer coordinates).
// libapriltag reports tag centres with pixel centres at +0.5, i.e. (0.5, 0.5) more than skjump's:
// subtract 0.5 from its u and v (measured in render_calibration_test.cpp: without the shift the
// centres are off by about (+0.45, +0.4) px, with it within 0.33 px).
#include <array>
#include <filesystem>
#include <limits>
#include <vector>

#include <Eigen/Core>
#include <opencv2/core.hpp>

#include "calib/camera_model.h"
#include "core/inrun_profile.h"
#include "synth/render_raster.h"
#include "synth/render_video.h"

namespace skjump {

struct CalibrationTargetOptions {
  double frame_size = 2.0;     // m, side of the square (tag centre to tag centre)
  double tag_size = 0.5;       // m, edge of a tag's black border (apriltag's "tag size")
  double bottom_left_x = -3.0; // m, world X of the frame's rear side (corner 0, bottom-left, in a right-side view)
  // m, world Y of corner 0; NaN = automatic: the lowest height at which the bottom tags' white
  // plates clear the in-run surface (and the barrier's image when drawn) by `clearance`.
  double bottom_left_y = std::numeric_limits<double>::quiet_NaN();
  double clearance = 0.10;     // m
  bool tags = true;            // false: a high-contrast disc on each corner instead (clicked corners)
};

// Where the frame stands and where it images.
struct CalibrationTargetLayout {
  std::array<Eigen::Vector2d, 4> corners_world;  // m, in Z = 0, in tag-id order (bl, br, tr, tl)
  std::array<Eigen::Vector2d, 4> corners_px;     // their pixels (CameraModel::Project)
  Eigen::Vector2d origin_px = Eigen::Vector2d::Zero();  // pixel of the take-off edge, world (0, 0, 0)
  double frame_size = 2.0, tag_size = 0.5;       // m
};

// The frame's placement for this camera and hill (no drawing).
CalibrationTargetLayout CalibrationTargetPlacement(const CameraModel& camera, const InrunProfile& hill,
                                                   const CalibrationTargetOptions& target,
                                                   const RenderOptions& render);

// The calibration image (CV_8UC3, BGR) with the render options' noise (seeded) and barrier;
// motion blur, markers and plane_offset do not apply. `layout` receives the placement if given.
cv::Mat RenderCalibrationFrame(const CameraModel& camera, const InrunProfile& hill,
                               const CalibrationTargetOptions& target, const RenderOptions& render,
                               CalibrationTargetLayout* layout = nullptr);

// The frame drawn without its legs (bars, plates, tags; a high-contrast disc per corner without
// tags) by `frame_camera`: the camera expressed in the frame's own axes (origin at tag 0's centre,
// x along the bottom edge, y up, z out of the frame), see CameraInFrameCoordinates.
void DrawCalibrationTarget(SampleCanvas& canvas, const CameraModel& frame_camera, const CalibrationTargetOptions& target);
// The frame's rotation when it stands in the calibration plane facing `camera`: identity on the
// right side; on the left, half a turn about the vertical (its x axis along world -X), so the
// tags read as printed (render_camera.h, CameraSide).
Eigen::Matrix3d FrameFacing(const CameraModel& camera);
// `camera` seeing frame points: world = frame_to_world * frame + frame_origin (m).
CameraModel CameraInFrameCoordinates(const CameraModel& camera, const Eigen::Matrix3d& frame_to_world,
                                     const Eigen::Vector3d& frame_origin);
// The pixels of the four outer corners of the frame's tag plates (its extent in the image).
std::vector<Eigen::Vector2d> CalibrationTargetOutline(const CameraModel& frame_camera, const CalibrationTargetOptions& target);

// Renders and writes `out` (e.g. DIR/calib.png, atomically via a temporary sibling).
CalibrationTargetLayout RenderCalibrationImage(const CameraModel& camera, const InrunProfile& hill,
                                               const CalibrationTargetOptions& target,
                                               const RenderOptions& render, const std::filesystem::path& out);

}  // namespace skjump
