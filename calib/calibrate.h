#pragma once
// Calibration of the athlete's plane (docs/calibration.md), as `skjump calibrate` and the analyze
// pipeline run it:
//   1. control points: the frame's AprilTag corners found in a still image or a clip (frames
//      averaged), and/or a points file (clicked corners, photocell posts, the edge);
//   2. the world frame: frame-system points are placed by the take-off edge's pixel (origin), or
//      by the frame's position relative to the edge (frame_position: the world X, Y of one
//      tag's centre), and the frame's tilt (rotation, 0 = bottom edge horizontal); world-system
//      points place it themselves;
//   3. a normalised-DLT homography refined with Ceres together with radial distortion, which
//      by default (auto) is fitted only when the control points show it (ChooseDistortion);
//   4. optionally the camera's pose from known (or estimated) intrinsics, so the athlete's
//      plane at plane_offset nearer the camera is mapped exactly;
//   5. the report (calibration_report.h).
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include <Eigen/Core>
#include <opencv2/core.hpp>

#include "calib/calibration_report.h"
#include "calib/control_points.h"
#include "calib/field_fit.h"
#include "calib/plane_calibration.h"
#include "calib/plane_fit.h"
#include "calib/tag_detection.h"
#include "core/json_file.h"
#include "core/trial.h"

namespace skjump {

// The jump's direction in the image: world X points there (docs/frames_and_time.md §3: X forward along the
// jump). A camera on the in-run's left side sees the jump go to the image's left.
enum class JumpDirection { kAuto, kRight, kLeft };
// "auto" / "right" / "left"; UsageError naming `option` otherwise.
JumpDirection ParseJumpDirection(const std::string& value, const std::string& option);
std::string JumpDirectionName(JumpDirection direction);
// Where the world's +X points in the image of a calibration: kLeft when to the image's left.
JumpDirection ImageJumpDirection(const PlaneCalibration& calibration);

// Options; the optional ones override what a trial says (CalibrateFromTrial), else defaults.
struct CalibrateOptions {
  // The world frame's placement, exactly one of the two (or world-coordinate points):
  std::optional<Eigen::Vector2d> origin_px;       // pixel of the take-off edge (world origin)
  std::optional<Eigen::Vector2d> frame_position;  // m, world X, Y of tag frame_position_tag's centre
  int frame_position_tag = 0;                     // 0 bottom-left, 1 bottom-right, 2 top-right, 3 top-left
  // The trial.json the placement came from (errors then name its fields), empty: the options.
  std::string placement_file;
  std::optional<double> rotation_deg;        // frame tilt, counter-clockwise as seen; default 0
  // World X along the image's right or left. auto (the default): the take-off edge (the origin
  // pixel) lies in the jump direction from the frame, which stands on the in-run before it; with a
  // frame position instead (the edge's pixel unknown), right. World-coordinate points without
  // frame points orient the world themselves.
  std::optional<JumpDirection> jump_direction;
  std::optional<double> tag_size;            // m, black-border edge of a tag; default 0.5
  std::optional<double> frame_size;          // m, tag centre to tag centre; default 2.0
  std::optional<double> plane_offset;        // m, athlete's plane nearer the camera; default 0
  std::optional<std::filesystem::path> intrinsics;      // OpenCV calibrateCamera output
  std::vector<std::filesystem::path> intrinsics_views;  // images of the frame in several poses
  std::optional<DistortionModel> distortion;  // default auto (a trial may say "distortion")
  CentreMode centre = CentreMode::kAuto;
  PerspectiveMode perspective = PerspectiveMode::kAuto;
  // Perpendicular camera distance (m) assumed for the scale-error estimate when neither
  // intrinsics nor an oblique view measure it; default 10 m (the study's set-up, thesis 4.2.2).
  std::optional<double> camera_distance;
  double scale_error_offset = 0.5;  // m, "0.5 m in front of the plane" of the study
  double robust_px = 1.0;
  int max_clip_frames = 120;        // frames of a clip examined (evenly spaced)
  // Lines straight in the world (--lines): with them CalibrateFromTags runs the joint field fit.
  std::vector<PixelPolyline> lines;
  TagDetectorOptions detector;
};

// The inputs of one calibration.
struct CalibrationSources {
  std::optional<std::filesystem::path> image;   // still image or clip of the frame
  std::optional<std::filesystem::path> points;  // points file (control_points.h)
  std::optional<Eigen::Vector2i> image_size;    // needed without an image
  // The trial video's size and name, when known: an image of another size is refused.
  std::optional<Eigen::Vector2i> video_size;
  std::string video_name;
};

struct CalibrationResult {
  PlaneCalibration calibration;
  CalibrationReport report;
  std::vector<TagDetection> tags;       // frame tags used (averaged over the clip)
  std::vector<ControlPoint> points;     // every control point, positions in the world frame
  std::optional<Eigen::Vector2d> origin_px;  // given, or where the frame position puts the origin
  cv::Mat image;                        // the (first used) calibration frame, empty without image
  // The joint field fit (CalibrateField): WorldSigmaAt / UndeterminedErrorAt for the error map;
  // empty for the single-image calibration.
  std::optional<FieldFit> field;
  // The single-image plane fit (its parameters' covariance, for the uncertainty's draws of the
  // mapping, analysis/uncertainty.h); empty for the joint field fit and a loaded calib.json.
  std::optional<PlaneFit> plane_fit;
  // calib.json: PlaneCalibration::ToJson() plus "report".
  Json ToJson() const;
};

// The frames of a still image or a clip, as 8-bit grey images with their frame numbers
// (at most `max_frames`, evenly spaced). Throws InputError when the file is neither.
std::vector<std::pair<int, cv::Mat>> ReadCalibrationFrames(const std::filesystem::path& path, int max_frames);

// The core: control points (frame and/or world system) of an image of `width` x `height` ->
// calibration and report. `source` names the input in error messages. `intrinsics` (pose left
// at identity) enables the camera path; `intrinsics_source` says where they came from.
CalibrationResult CalibrateFromControlPoints(const std::vector<ControlPoint>& points, int width, int height,
                                             const CalibrateOptions& options, const std::string& source,
                                             const std::optional<CameraModel>& intrinsics = std::nullopt,
                                             const std::string& intrinsics_source = "");

// Tags (and extra points) -> calibration. With distortion fitted, lens distortion bends the tags'
// edges, so the corners (intersections of lines fitted to straight edges) are recomputed with
// the edge points straightened by the fitted distortion, and the fit repeated until the corners
// settle. Returns the tags with their final corners in `result.tags`. With options.lines the
// joint field fit runs instead (CalibrateField with the one pose).
CalibrationResult CalibrateFromTags(const std::vector<TagDetection>& tags, const std::vector<ControlPoint>& extra_points,
                                    int width, int height, const CalibrateOptions& options, const std::string& source,
                                    const std::optional<CameraModel>& intrinsics = std::nullopt,
                                    const std::string& intrinsics_source = "");

// One still pose of the frame in a calibration clip: its averaged tags and the frames averaged.
struct TagPose {
  std::vector<TagDetection> tags;
  int first_frame = -1, last_frame = -1;
};

// The whole field (field_fit.h): several still poses of the frame, straight lines and control
// points fitted jointly (one camera with distortion, each pose's offset from the plane). `placed`
// is the pose standing in the athlete's plane that --origin / --frame-position place (-1: the
// pose nearest the origin pixel, else the first); without either, world-coordinate points in
// `extra_points` place it. Tag corners are recomputed with the fitted distortion and the fit
// repeated, as CalibrateFromTags does. The report carries the parameter table and the poses.
CalibrationResult CalibrateField(const std::vector<TagPose>& poses, int placed, const std::vector<ControlPoint>& extra_points,
                                 const std::vector<PixelPolyline>& lines, int width, int height, const CalibrateOptions& options,
                                 const std::string& source);

// Files in, calibration out: detects the tags, reads the points file, loads intrinsics.
CalibrationResult Calibrate(const CalibrationSources& sources, const CalibrateOptions& options);

// Everything from the trial (calibration.image, .points, .origin_px or .frame_position [x, y] with
// .frame_position_tag, .rotation_deg, .tag_size, .frame_size, .plane_offset, .intrinsics, and
// .distortion "auto", "none", "k1" or "k1k2"), `options` overriding (an origin or frame position
// in `options` replaces the trial's placement).
// The calibration image must have the trial video's size.
CalibrationResult CalibrateFromTrial(const Trial& trial, const CalibrateOptions& options);

// Frame size of a video file (for the size check), std::nullopt if it cannot be opened.
std::optional<Eigen::Vector2i> VideoFrameSize(const std::filesystem::path& path);

}  // namespace skjump
