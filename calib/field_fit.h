#pragma once
// The joint calibration of the whole field (issue 16): one pinhole camera with radial
// distortion, fitted with Ceres to everything a jumping hill allows at once:
//  - still poses of the 2 m frame carried along the in-run and past the edge (each pose's tag
//    corners, a rigid 6-DoF pose of the frame per pose; one pose, `placed`, stands in the
//    athlete's plane and defines the world, or world points do);
//  - control points in world coordinates (photocell posts, the edge), on the athlete's plane;
//  - pixel polylines of lines straight in the world (in-run edges, the table's lip, rails,
//    the horizon): plumb-line residuals, the distance of the undistorted points from their
//    best line, which determine the distortion only.
// Parameters: focal length f (square pixels), principal point = distortion centre (cx, cy),
// k1, k2 (CameraModel's convention: normalised coordinates), the camera's pose, each free
// pose's 6 DoF and each line's 2. Tilted poses determine f (Zhang's method); when all poses are
// parallel to the image f (and the camera distance) is not determined and is fixed from
// `camera_distance`. `--distortion auto` adds k1, then k2, then the free centre only when an
// F-test of the residuals finds each significant (plane_fit.h, kDistortionAlpha), so noise is
// not fitted. Standard errors come from ceres::Covariance scaled by the residual variance; the
// share of each source in each parameter from the information each source adds (the drop in
// the parameter's variance when the source is left out).
#include <cmath>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include <Eigen/Core>

#include "calib/camera_model.h"
#include "calib/control_points.h"
#include "calib/plane_calibration.h"
#include "calib/plane_fit.h"
#include "core/json_file.h"

namespace skjump {

// One still pose of the frame: its tags' corners.
struct FramePose {
  // Positions in the frame system (m, control_points.h) with their observed pixels. For the
  // placed pose they may instead be in the world system already (system kWorld), e.g. placed
  // by the origin pixel or the frame position as for a single image.
  std::vector<ControlPoint> corners;
  int first_frame = -1, last_frame = -1;  // clip frames averaged, -1 for a still image
  // The pose that stands in the athlete's plane and defines the world (at most one). With
  // frame-system corners it is placed by FieldFitInput::origin_px (after the fit, with the
  // distortion known) or, without an origin, by the world points (its in-plane position fitted).
  bool placed = false;
  std::string label;  // "pose 2 (frames 40-55)"; empty: "pose N" by index (1-based)
};

// A line straight in the world, as pixels along it (at least 3, spread along it).
struct PixelPolyline {
  std::string label;   // "in-run left edge", "line 3"
  std::string source;  // where it came from: "lines.csv:4", "auto", "digitiser"
  std::vector<Eigen::Vector2d> pixels;
};

struct FieldFitInput {
  std::vector<FramePose> poses;
  std::vector<ControlPoint> world_points;  // system kWorld, in the calibration plane Z = 0 (the placed pose's)
  std::vector<PixelPolyline> lines;
  int width = 0, height = 0;  // image size (px)
  // Placement of a placed pose given in the frame system: the take-off edge's pixel (world
  // origin) and the frame's tilt (deg, counter-clockwise, 0 = bottom edge horizontal).
  std::optional<Eigen::Vector2d> origin_px;
  double rotation_deg = 0;
  // The jump goes to the image's left (a camera on the in-run's left side): world X is then the
  // frame's -x, world Z its -z (a half turn about the vertical), so X stays the jump direction.
  bool jump_left = false;
};

struct FieldFitOptions {
  DistortionModel distortion = DistortionModel::kAuto;  // none, k1, k1k2 force the model
  CentreMode centre = CentreMode::kAuto;  // kAuto: free only when the F-test finds it significant
  double plane_offset = 0;  // m, the athlete's plane nearer the camera than the placed pose's plane
  // Perpendicular camera distance (m) fixing f when the poses do not determine it; default 10 m
  // (the study's set-up).
  std::optional<double> camera_distance;
  double robust_px = 1.0;  // Huber scale of the pixel residuals
  void Check() const;      // throws UsageError for impossible values
};

struct ParameterEstimate {
  std::string name;  // "f_px", "cx_px", "cy_px", "k1", "k2", "camera_distance_m"
  double value = 0, sigma = NAN;  // sigma: 1-sigma standard error (NaN when fixed)
  bool determined = true;         // false: fixed (value assumed or 0), see note
  std::string note;               // why fixed / how determined ("F-test p = 3e-12", ...)
  // source ("tags pose 2", "lines", "points") -> its share (0..1) of the information on the
  // parameter; empty when fixed.
  std::vector<std::pair<std::string, double>> share;
};

// A pose's place relative to the athlete's plane.
struct PoseEstimate {
  std::string label;
  double dx = 0, dy = 0;    // m, world X, Y of the frame's centre
  double dz = 0;            // m, the frame's centre in front of the athlete's plane (+ towards the camera)
  double tilt_deg = 0;      // angle between the frame's plane and the athlete's plane
  double rotation_deg = 0;  // in-plane rotation of the frame's bottom edge (counter-clockwise)
  double rms_px = 0;        // reprojection RMS of its corners
  int corners = 0;
  int first_frame = -1, last_frame = -1;
};

// Residuals of one source after the fit.
struct SourceResidual {
  std::string source;  // "tags pose 1", "points", "line 'in-run left edge'"
  int count = 0;       // points (corners, control points, line pixels)
  double rms_px = 0;   // reprojection (corners, points) or distance from the straight line (lines)
  double max_px = 0;
};

struct FieldFit {
  // What the rest of the pipeline uses: the homography and pixel distortion equivalent to the
  // camera on the plane Z = 0 (exact for square pixels), with the camera model attached (so
  // plane_offset is mapped exactly) when f was determined or camera_distance given.
  PlaneCalibration calibration;
  CameraModel camera;  // the fitted camera (f fixed from the distance when not determined)
  DistortionModel distortion = DistortionModel::kNone;  // the model fitted
  bool focal_determined = false, centre_fitted = false;
  std::vector<ParameterEstimate> parameters;
  std::vector<PoseEstimate> poses;
  std::vector<Eigen::Matrix<double, 3, 4>> pose_to_world;  // each pose's frame system (x, y, 0) -> world (m)
  std::vector<SourceResidual> residuals;
  double rms_px = 0;     // all residuals
  double sigma_px = 0;   // residual standard deviation from the degrees of freedom
  int iterations = 0;
  std::vector<std::string> warnings;  // e.g. "k2 not determined: fixed at 0"
  Json evidence = Json::object();     // the model choice: F statistics, p-values, fits' RMS

  // Predicted 1-sigma world position error (m, major semi-axis) on the athlete's plane of the
  // point seen at `pixel`, from the covariance of the fitted camera parameters (the model as
  // chosen: a term fixed because it is not determined does not count; see UndeterminedErrorAt).
  // NaN when there is no covariance (no degrees of freedom).
  double WorldSigmaAt(const Eigen::Vector2d& pixel) const;
  // The error a distortion the data could not determine may add (m): when k1 is not significant,
  // how far the world point moves if the lens had the smallest k1 the F-test finds in 95 % of
  // fits (k1_limit, either sign, the other parameters refitted). 0 when k1 was fitted. The map
  // should show sqrt(WorldSigmaAt^2 + UndeterminedErrorAt^2) as the bound beside the 1-sigma.
  double UndeterminedErrorAt(const Eigen::Vector2d& pixel) const;
  // World point (m, athlete's plane) of `pixel` with the camera parameters moved by `delta`
  // (layout of camera_parameters): one draw of the uncertainty's Monte Carlo.
  Eigen::Vector2d WorldAtPerturbed(const Eigen::Vector2d& pixel, const Eigen::Matrix<double, 11, 1>& delta) const;
  Json ToJson() const;

  // The propagation's inputs: camera parameters [f, cx, cy, k1, k2, rx, ry, rz, tx, ty, tz]
  // (rotation as angle-axis, world -> camera) and their 11 x 11 covariance (m^2 / px^2 / ...).
  Eigen::Matrix<double, 11, 1> camera_parameters = Eigen::Matrix<double, 11, 1>::Zero();
  Eigen::Matrix<double, 11, 11> camera_covariance = Eigen::Matrix<double, 11, 11>::Zero();
  bool has_covariance = false;
  double k1_limit = 0;                    // the undetermined k1's minimum detectable size (0: k1 fitted)
  std::vector<CameraModel> bound_cameras;  // the fits with k1 held at +- k1_limit
  double plane_offset = 0;  // m, signed: the athlete's plane Z (on the camera's side)
  double side = 1;          // +1 when the camera is on the +Z side of the plane
};

// calib.json's rows of the parameter table ({name, value, sigma, determined, note, sources}) and
// of the poses ({label, x_m, y_m, offset_m, tilt_deg, rotation_deg, rms_px, ...}).
Json ParameterTableJson(const std::vector<ParameterEstimate>& parameters);
Json PoseTableJson(const std::vector<PoseEstimate>& poses);

// The fit. Throws InputError(source, ...) when the inputs cannot place the world (no placed pose
// and fewer than 4 world points), a pose has fewer than 4 corners, or a line fewer than 3 pixels.
// Degenerate inputs (one pose, poses all at one place, collinear lines) fall back to the
// parameters they do determine, with a warning for each one fixed.
FieldFit FitField(const FieldFitInput& input, const FieldFitOptions& options, const std::string& source);

}  // namespace skjump
