#pragma once
// What a calibration tells the user about its own accuracy (docs/calibration.md §6): residuals at the
// control points in px and mm, the out-of-plane scale error, how far the field of view reaches
// beyond the control points, and warnings. Stored in calib.json under "report".
#include <optional>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "calib/camera_model.h"
#include "calib/control_points.h"
#include "calib/field_fit.h"
#include "calib/plane_calibration.h"
#include "calib/plane_fit.h"
#include "core/json_file.h"

namespace skjump {

struct PointResidualReport {
  std::string label;
  std::string system;          // where its coordinates were given: "world" or "frame"
  Eigen::Vector2d pixel;       // observed (px)
  Eigen::Vector2d world;       // known position in the world frame (m)
  Eigen::Vector2d residual_px; // reprojected minus observed (px)
  Eigen::Vector2d residual_mm; // world of the observed pixel minus the known world position (mm)
};

// Out-of-plane scale error: a segment of `length` centred on the frame's centre, parallel to the
// plane but `offset` nearer the camera, measured through the plane mapping. Seen from a camera
// at perpendicular distance D the plane mapping magnifies it by D / (D - offset), so the error is
// length * offset / (D - offset) for a camera facing the plane (different horizontally and
// vertically when the camera is tilted). Computed with the camera model of `distance_source`.
struct ScaleErrorReport {
  double offset_m = 0.5, length_m = 2.0;
  double horizontal_mm = 0, horizontal_pct = 0, vertical_mm = 0, vertical_pct = 0;
  double camera_distance_m = 0;
  std::string distance_source;  // "intrinsics", "homography" (oblique view) or "assumed"
};

struct CoverageReport {
  Eigen::Vector4d control_world = Eigen::Vector4d::Zero();  // X min, X max, Y min, Y max (m)
  Eigen::Vector4d field_world = Eigen::Vector4d::Zero();    // the whole image mapped to the plane
  double beyond_left_m = 0, beyond_right_m = 0, beyond_below_m = 0, beyond_above_m = 0;
  double control_area_fraction = 0;  // share of the image inside the control points' hull
  double predicted_edge_error_mm = NAN;  // 1-sigma, worst point of the image border, from the fit's covariance
};

struct CalibrationReport {
  int control_points = 0;
  std::vector<int> tag_ids;          // frame tags used
  std::vector<int> other_tag_ids;    // tags seen that are not frame tags (ids > 3)
  double rms_px = 0, max_px = 0, rms_mm = 0, max_mm = 0;
  std::vector<PointResidualReport> residuals;
  ScaleErrorReport scale_error;
  double plane_offset_m = 0;
  double plane_offset_scale_pct = 0;  // scale error at the athlete's plane when no camera model maps it
  bool camera_model = false;          // points off the plane mapped by a camera model
  std::string camera_source;          // "intrinsics", "views" or ""
  CoverageReport coverage;
  std::string distortion;             // model fitted: none, k1, k1k2
  std::string distortion_requested = "none";  // what was asked for: auto, none, k1, k1k2
  // auto's evidence (ChooseDistortion); also the check of a distortion-free calibration
  std::optional<DistortionChoice> distortion_test;
  double k1 = 0, k2 = 0;
  bool centre_fitted = false;
  bool perspective_fitted = true;  // false: affine mapping (perspective terms not significant)
  double perspective_p = NAN;      // F-test p-value of the perspective terms (NaN: not tested)
  double sigma_px = 0;
  int clip_frames_read = 0, clip_frames_used = 0;
  std::vector<std::string> clip_skipped;  // "frame N: reason"
  std::vector<std::string> warnings;
  // The joint field fit's parameter table (value, standard error, determined, sources) and poses;
  // empty for the single-image calibration.
  std::vector<ParameterEstimate> parameters;
  std::vector<PoseEstimate> poses;
  Json extra = Json::object();             // more details (origin, rotation, sources)

  Json ToJson() const;
  std::string ToText() const;
};

// Scale error of a camera for a segment centred at `centre` (world, Z = 0).
ScaleErrorReport ComputeScaleError(const CameraModel& camera, const Eigen::Vector2d& centre, double length, double offset,
                                   const std::string& distance_source);

// Residuals, RMS/max and coverage of a calibration at its control points (world positions).
// The image border sampled at steps + 1 points per edge (top, bottom, left, right), where a
// mapping's extrapolation error is largest.
std::vector<Eigen::Vector2d> ImageBorderPixels(int width, int height, int steps = 16);

void FillResiduals(const PlaneCalibration& calibration, const std::vector<ControlPoint>& world_points, CalibrationReport& report);
void FillCoverage(const PlaneCalibration& calibration, const PlaneFit& fit, const std::vector<ControlPoint>& world_points,
                  CalibrationReport& report);

}  // namespace skjump
