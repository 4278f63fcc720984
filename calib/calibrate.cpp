#include "calib/calibrate.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include <Eigen/LU>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>
#include <opencv2/videoio.hpp>

#include "calib/camera_estimation.h"
#include "calib/error_map.h"
#include "calib/tag_averaging.h"
#include "core/error.h"
#include "core/string_printf.h"

namespace fs = std::filesystem;

namespace skjump {
namespace {

constexpr double kDefaultCameraDistance = 10.0;  // m, the study's camera "about 10 m away" (thesis 4.2.2)

Eigen::Matrix2d Rotation(double deg) {
  const double r = deg * M_PI / 180;
  Eigen::Matrix2d m;
  m << std::cos(r), -std::sin(r), std::sin(r), std::cos(r);
  return m;
}

std::string Fixed(double value, int digits = 3) {
  char buffer[64];
  std::snprintf(buffer, sizeof buffer, "%.*f", digits, value);
  return buffer;
}

// Plane point of a pixel under a fit.
Eigen::Vector2d FitToPlane(const PlaneFit& fit, const Eigen::Vector2d& pixel) {
  const Eigen::Vector2d u = fit.distortion.Undistort(pixel);
  const Eigen::Vector3d q = fit.world_to_pixel.inverse() * Eigen::Vector3d(u.x(), u.y(), 1.0);
  return q.head<2>() / q.z();
}

PlaneFit Fit(const std::vector<ControlPoint>& points, const PlaneFitOptions& options, const std::string& source) {
  std::vector<Eigen::Vector2d> plane, pixels;
  for (const auto& p : points) {
    plane.push_back(p.position);
    pixels.push_back(p.pixel);
  }
  return FitPlaneMapping(plane, pixels, options, source);
}

// Relative change of the homography's projective denominator over the control points: 0 for a
// camera facing the plane. Below kMinPerspectiveVariation the perspective terms are what
// sub-pixel corner errors make of a facing camera (measured on the synthetic 640x480 trial:
// 0.1 %, which read as a camera 487 m away), too weak to measure the camera distance.
double PerspectiveVariation(const Eigen::Matrix3d& world_to_pixel, const std::vector<ControlPoint>& points) {
  double low = 1e300, high = -1e300;
  for (const auto& p : points) {
    const double w = world_to_pixel.row(2).dot(Eigen::Vector3d(p.position.x(), p.position.y(), 1.0));
    low = std::min(low, w), high = std::max(high, w);
  }
  const double mean = 0.5 * (low + high);
  return mean != 0 ? (high - low) / std::abs(mean) : 0;
}
constexpr double kMinPerspectiveVariation = 0.01;  // 1 %: a 100 px frame then differs by 1 px in size across it

bool InsideImage(const Eigen::Vector2d& p, int width, int height) {
  return p.x() >= -0.5 && p.x() <= width - 0.5 && p.y() >= -0.5 && p.y() <= height - 0.5;
}

// An error about the placement options, naming the option or (from a trial) its field.
[[noreturn]] void PlacementError(const CalibrateOptions& options, const std::string& option, const std::string& field,
                                 const std::string& problem, const std::string& fix) {
  if (!options.placement_file.empty()) throw InputError(options.placement_file, "field '" + field + "'", problem, fix);
  throw UsageError(option + " " + problem + ": " + fix);
}

// Exactly one placement, inside the image / finite / a frame tag.
void CheckPlacement(const CalibrateOptions& options, int width, int height) {
  if (options.origin_px && options.frame_position)
    PlacementError(options, "--origin and --frame-position", "calibration.origin_px and calibration.frame_position",
                   "are both given", "keep one: the take-off edge's pixel (origin) or the frame's position relative to the edge");
  if (options.origin_px && !(options.origin_px->allFinite() && InsideImage(*options.origin_px, width, height)))
    PlacementError(options, "--origin", "calibration.origin_px",
                   "(" + Fixed(options.origin_px->x(), 1) + ", " + Fixed(options.origin_px->y(), 1) + ") is outside the " +
                       std::to_string(width) + "x" + std::to_string(height) + " calibration image",
                   "give the take-off edge's pixel in that image (u right, v down), or, when the edge is out of view, "
                   "the frame's position relative to it (--frame-position X,Y, calibration.frame_position)");
  if (options.frame_position && !options.frame_position->allFinite())
    PlacementError(options, "--frame-position", "calibration.frame_position", "must be finite numbers",
                   "give X,Y in metres: the world position of the tag's centre (X forward from the edge, Y up)");
  if (options.frame_position_tag < 0 || options.frame_position_tag > 3)
    PlacementError(options, "--frame-position-tag", "calibration.frame_position_tag",
                   "is " + std::to_string(options.frame_position_tag) + ", not a frame tag",
                   "give 0 (bottom-left), 1 (bottom-right), 2 (top-right) or 3 (top-left)");
}

// The pixel of world (0, 0) under a fit; NaN when it lies beyond where the distortion model is
// invertible (far outside the image, where barrel distortion folds back inwards).
Eigen::Vector2d OriginPixel(const PlaneFit& fit) {
  const Eigen::Vector3d q = fit.world_to_pixel * Eigen::Vector3d(0, 0, 1);
  const Eigen::Vector2d undistorted = q.head<2>() / q.z();
  const Eigen::Vector2d pixel = fit.distortion.Distort(undistorted);
  if (!pixel.allFinite() || (fit.distortion.Undistort(pixel) - undistorted).norm() > 0.01) return {NAN, NAN};
  return pixel;
}

// Frame system -> world translation T (world = R frame + T) of frame-system points alone.
Eigen::Vector2d FrameTranslation(const std::vector<ControlPoint>& frame_points, const CalibrateOptions& options,
                                 const PlaneFitOptions& fit_options, const Eigen::Matrix2d& rot, const std::string& source,
                                 Json& placement) {
  if (options.frame_position) {
    placement["placed_by"] = "frame position";
    placement["frame_position_m"] = {options.frame_position->x(), options.frame_position->y()};
    placement["frame_position_tag"] = options.frame_position_tag;
    return *options.frame_position - rot * FrameTagCentre(options.frame_position_tag, options.frame_size.value_or(2.0));
  }
  if (!options.origin_px)
    throw UsageError("the world origin is unknown: give --origin U,V (the take-off edge's pixel) or --frame-position X,Y (the "
                     "world position of tag 0's centre relative to the edge), calibration.origin_px or calibration.frame_position "
                     "in trial.json, or control points in world coordinates");
  placement["placed_by"] = "origin";
  return -rot * FitToPlane(Fit(frame_points, fit_options, source), *options.origin_px);
}

// The jump direction: given, or auto from where the origin pixel lies relative to the frame
// (the frame stands on the in-run before the edge, so the edge is ahead of it along the jump).
JumpDirection ResolveJumpDirection(const std::vector<ControlPoint>& frame_points, const CalibrateOptions& options,
                                   const PlaneFitOptions& fit_options, const std::string& source, Json& placement) {
  const JumpDirection given = options.jump_direction.value_or(JumpDirection::kAuto);
  placement["jump_direction_source"] = given != JumpDirection::kAuto ? "given" : "auto: right (no origin pixel to tell)";
  if (given != JumpDirection::kAuto) return given;
  if (!options.origin_px || frame_points.size() < 4) return JumpDirection::kRight;
  Eigen::Vector2d centre = Eigen::Vector2d::Zero();
  for (const auto& p : frame_points) centre += p.position;
  centre /= static_cast<double>(frame_points.size());
  const Eigen::Vector2d origin = FitToPlane(Fit(frame_points, fit_options, source), *options.origin_px);
  // Frame system: x along the image's right (tag 0 to tag 1).
  const Eigen::Vector2d along = Rotation(options.rotation_deg.value_or(0)) * Eigen::Vector2d::UnitX();
  placement["jump_direction_source"] = "auto: the take-off edge's side of the frame";
  return (origin - centre).dot(along) < 0 ? JumpDirection::kLeft : JumpDirection::kRight;
}

std::string IdList(const std::vector<int>& ids) {
  if (ids.empty()) return "none";
  std::string text;
  for (int id : ids) text += (text.empty() ? "" : ", ") + std::to_string(id);
  return text;
}

}  // namespace

JumpDirection ParseJumpDirection(const std::string& value, const std::string& option) {
  if (value == "auto") return JumpDirection::kAuto;
  if (value == "right") return JumpDirection::kRight;
  if (value == "left") return JumpDirection::kLeft;
  throw UsageError(option + " must be auto, right or left (where the jump goes in the image), not '" + value + "'");
}

std::string JumpDirectionName(JumpDirection direction) {
  return direction == JumpDirection::kLeft ? "left" : direction == JumpDirection::kRight ? "right" : "auto";
}

JumpDirection ImageJumpDirection(const PlaneCalibration& calibration) {
  const Eigen::Vector2d centre = calibration.ToWorld({0.5 * (calibration.width() - 1), 0.5 * (calibration.height() - 1)});
  const double du = calibration.ToPixel(centre + Eigen::Vector2d(0.5, 0)).x() - calibration.ToPixel(centre - Eigen::Vector2d(0.5, 0)).x();
  return du < 0 ? JumpDirection::kLeft : JumpDirection::kRight;
}

Json CalibrationResult::ToJson() const {
  Json json = calibration.ToJson();
  json["report"] = report.ToJson();
  return json;
}

std::optional<Eigen::Vector2i> VideoFrameSize(const fs::path& path) {
  cv::VideoCapture capture(path.string());
  if (!capture.isOpened()) return std::nullopt;
  const int w = static_cast<int>(capture.get(cv::CAP_PROP_FRAME_WIDTH));
  const int h = static_cast<int>(capture.get(cv::CAP_PROP_FRAME_HEIGHT));
  if (w <= 0 || h <= 0) return std::nullopt;
  return Eigen::Vector2i(w, h);
}

std::vector<std::pair<int, cv::Mat>> ReadCalibrationFrames(const fs::path& path, int max_frames) {
  const std::string file = path.string();
  if (!fs::is_regular_file(path)) throw InputError(file, "", "does not exist", "give the calibration image or clip");
  std::vector<std::pair<int, cv::Mat>> frames;
  cv::Mat still;
  try {
    still = cv::imread(file, cv::IMREAD_GRAYSCALE);
  } catch (const cv::Exception&) {
  }
  if (!still.empty()) {
    frames.emplace_back(0, still);
    return frames;
  }
  cv::VideoCapture capture(file);
  if (!capture.isOpened())
    throw InputError(file, "", "cannot be read as an image or a video", "give a PNG/JPEG image or a video clip of the frame");
  const double count = capture.get(cv::CAP_PROP_FRAME_COUNT);
  const int stride = count > max_frames && max_frames > 0 ? static_cast<int>(std::ceil(count / max_frames)) : 1;
  cv::Mat frame;
  for (int index = 0; capture.read(frame); ++index) {
    if (index % stride != 0) continue;
    cv::Mat gray;
    if (frame.channels() == 3)
      cv::cvtColor(frame, gray, cv::COLOR_BGR2GRAY);
    else
      gray = frame.clone();
    frames.emplace_back(index, gray);
    if (max_frames > 0 && static_cast<int>(frames.size()) >= max_frames) break;
  }
  if (frames.empty()) throw InputError(file, "", "has no readable frames", "give a PNG/JPEG image or a video clip of the frame");
  return frames;
}

namespace {

// Without distortion fitted, ChooseDistortion is the check that none hides: its evidence goes into
// the report, and when the user forced "none" on points that show distortion, a warning says how
// far positions are off (the difference of the two mappings over the image).
void AddDistortionTest(const std::vector<ControlPoint>& points, const PlaneFitOptions& fit_options, const std::string& source,
                       DistortionModel requested, CalibrationReport& report) {
  std::vector<Eigen::Vector2d> plane, pixels;
  for (const auto& p : points) plane.push_back(p.position), pixels.push_back(p.pixel);
  const DistortionChoice test = ChooseDistortion(plane, pixels, fit_options, source);
  report.distortion_test = test;
  report.extra["distortion_check"] = {{"k1", test.k1}, {"k1_sigma", test.k1_sigma}, {"significance", test.significance()},
                                      {"p_value", test.p_k1}, {"border_difference_mm", test.k1_field_difference_m * 1000}};
  if (requested == DistortionModel::kNone && test.chosen != DistortionModel::kNone)
    report.warnings.push_back("the control points show lens distortion (k1 " + Fixed(test.k1, 4) + " +- " + Fixed(test.k1_sigma, 4) +
                              ", F-test p = " + StringPrintf("%.2g", test.p_k1) +
                              "): without it fitted, positions in the image are off by up to " +
                              Fixed(test.k1_field_difference_m * 1000, 0) + " mm; use --distortion auto (the default) or k1");
}

// The origin pixel: the one given (checked against world points that place the frame
// themselves), or where the frame position puts the origin (warned when outside the image).
std::optional<Eigen::Vector2d> CheckOrigin(const PlaneFit& fit, const CalibrateOptions& options, bool frame_placed, int width,
                                           int height, Json& placement, CalibrationReport& report) {
  std::optional<Eigen::Vector2d> origin_px = options.origin_px;
  if (!origin_px && options.frame_position && frame_placed) {
    origin_px = OriginPixel(fit);
    placement["origin_px_from_frame_position"] = {origin_px->x(), origin_px->y()};
    if (!(origin_px->allFinite() && InsideImage(*origin_px, width, height)))
      report.warnings.push_back("the frame position puts the world origin (the take-off edge) outside the image" +
                                (origin_px->allFinite() ? " at pixel (" + Fixed(origin_px->x(), 1) + ", " + Fixed(origin_px->y(), 1) + ")"
                                                        : std::string()) +
                                ": check X,Y of --frame-position (m, X forward from the edge, Y up) and --frame-position-tag");
    if (!origin_px->allFinite()) origin_px.reset();
  } else if (options.origin_px) {
    const Eigen::Vector2d o = FitToPlane(fit, *options.origin_px);
    placement["origin_px"] = {options.origin_px->x(), options.origin_px->y()};
    placement["origin_world_m"] = {o.x(), o.y()};  // (0, 0) unless world points placed the frame
    if (placement["placed_by"] == "world points" && o.norm() > 0.05)
      report.warnings.push_back("the origin pixel maps to (" + Fixed(o.x()) + ", " + Fixed(o.y()) +
                                ") m in the world fixed by the world-coordinate points, not to (0, 0): check --origin or the points");
  }
  return origin_px;
}

// World points fix the frame system's translation T: fit the larger set alone, map the other
// set's pixels through it.
Eigen::Vector2d TranslationFromWorldPoints(const std::vector<ControlPoint>& frame_points, const std::vector<ControlPoint>& world_points,
                                           const PlaneFitOptions& fit_options, const Eigen::Matrix2d& rot, const std::string& source) {
  const bool frame_first = frame_points.size() >= 4;
  if (!frame_first && world_points.size() < 4)
    throw InputError(source, "", "has " + std::to_string(frame_points.size()) + " frame and " + std::to_string(world_points.size()) +
                                     " world points; one of the two systems needs at least 4",
                     "give all four frame corners, or at least 4 points in world coordinates");
  const PlaneFit first = Fit(frame_first ? frame_points : world_points, fit_options, source);
  Eigen::Vector2d sum = Eigen::Vector2d::Zero();
  const auto& others = frame_first ? world_points : frame_points;
  for (const auto& p : others) {
    const Eigen::Vector2d mapped = FitToPlane(first, p.pixel);
    sum += frame_first ? Eigen::Vector2d(p.position - rot * mapped) : Eigen::Vector2d(mapped - rot * p.position);
  }
  return sum / static_cast<double>(others.size());
}

// The calibration with `options.distortion` a model (not auto); `requested` is what the user asked.
CalibrationResult CalibrateWithModel(const std::vector<ControlPoint>& input_points, int width, int height,
                                     const CalibrateOptions& options, const std::string& source,
                                     const std::optional<CameraModel>& intrinsics, const std::string& intrinsics_source,
                                     DistortionModel requested) {
  const double rotation = options.rotation_deg.value_or(0);
  const double frame_size = options.frame_size.value_or(2.0);
  const double plane_offset = options.plane_offset.value_or(0);
  CalibrationReport report;
  std::vector<ControlPoint> frame_points, world_points;
  for (const auto& p : input_points) {
    if (!(p.pixel.x() >= -0.5 && p.pixel.x() <= width - 0.5 && p.pixel.y() >= -0.5 && p.pixel.y() <= height - 0.5))
      throw InputError(source, "point '" + p.label + "'",
                       "pixel (" + Fixed(p.pixel.x(), 1) + ", " + Fixed(p.pixel.y(), 1) + ") is outside the " + std::to_string(width) +
                           "x" + std::to_string(height) + " image",
                       "check u,v (pixels, u right, v down) and the image size");
    (p.system == PointSystem::kFrame ? frame_points : world_points).push_back(p);
  }
  const size_t total = input_points.size();
  if (total < 4)
    throw InputError(source, "", "has " + std::to_string(total) + " control point" + (total == 1 ? "" : "s") +
                                     ", a plane calibration needs at least 4",
                     "give the four frame corners (or more points) with known coordinates");
  PlaneFitOptions fit_options;
  fit_options.distortion = options.distortion.value_or(DistortionModel::kNone);
  report.distortion_requested = DistortionModelName(requested);
  fit_options.centre = options.centre;
  fit_options.perspective = options.perspective;
  fit_options.robust_px = options.robust_px;
  fit_options.width = width;
  fit_options.height = height;

  // Place the frame system in the world: world = M R(rotation) * frame + T, M mirroring X when
  // the jump goes to the image's left (the frame system's x runs to the image's right).
  Json placement = Json::object();
  const JumpDirection direction = ResolveJumpDirection(frame_points, options, fit_options, source, placement);
  const Eigen::Matrix2d rot =
      Eigen::Vector2d(direction == JumpDirection::kLeft ? -1 : 1, 1).asDiagonal() * Rotation(rotation);
  if (!frame_points.empty()) {
    Eigen::Vector2d translation;
    if (!world_points.empty()) {
      translation = TranslationFromWorldPoints(frame_points, world_points, fit_options, rot, source);
      placement["placed_by"] = "world points";
      if (options.frame_position) {
        Json unused;
        const Eigen::Vector2d given = FrameTranslation(frame_points, options, fit_options, rot, source, unused);
        if ((given - translation).norm() > 0.05)
          report.warnings.push_back("the frame position puts the frame " + Fixed((given - translation).norm()) +
                                    " m from where the world-coordinate points place it: check --frame-position or the points");
      }
    } else {
      translation = FrameTranslation(frame_points, options, fit_options, rot, source, placement);
    }
    for (auto& p : frame_points) p.position = rot * p.position + translation;
    placement["frame_origin_world_m"] = {translation.x(), translation.y()};
  } else {
    placement["placed_by"] = "world points";
    if (rotation != 0)
      report.warnings.push_back("--rotation is ignored: the points are in world coordinates, which fix the orientation themselves");
  }
  std::vector<ControlPoint> points = frame_points;
  points.insert(points.end(), world_points.begin(), world_points.end());

  const PlaneFit fit = Fit(points, fit_options, source);
  PlaneCalibration calibration(fit.world_to_pixel, fit.distortion, width, height);
  const std::optional<Eigen::Vector2d> origin_px = CheckOrigin(fit, options, !frame_points.empty(), width, height, placement, report);
  placement["rotation_deg"] = rotation;
  placement["jump_direction"] = JumpDirectionName(ImageJumpDirection(calibration));
  placement["camera_side"] = placement["jump_direction"];  // docs/frames_and_time.md §3: files record the side filmed
  placement["tag_size_m"] = options.tag_size.value_or(0.5);
  placement["frame_size_m"] = frame_size;

  // The camera path.
  std::optional<CameraModel> camera;
  if (intrinsics) {
    std::vector<Eigen::Vector2d> plane, pixels;
    for (const auto& p : points) plane.push_back(p.position), pixels.push_back(p.pixel);
    camera = SolvePlanePose(*intrinsics, plane, pixels, source);
    // Z points towards the camera (docs/frames_and_time.md §2); the offset plane is on the camera's side.
    const double signed_offset = camera->Centre().z() >= 0 ? plane_offset : -plane_offset;
    if (camera->Centre().z() < 0 && direction != JumpDirection::kLeft)
      report.warnings.push_back("the camera is on the -Z side of the plane (world X does not point to the image's right?); "
                                "the athlete's plane is taken on the camera's side");
    calibration.SetCamera(*camera, signed_offset);
    report.camera_model = true;
    report.camera_source = intrinsics_source;
    double sum = 0, worst = 0;
    for (size_t i = 0; i < plane.size(); ++i) {
      const double e = (camera->Project({plane[i].x(), plane[i].y(), 0}) - pixels[i]).norm();
      sum += e * e;
      worst = std::max(worst, e);
    }
    placement["camera_reprojection_rms_px"] = std::sqrt(sum / plane.size());
    placement["camera_reprojection_max_px"] = worst;
    if (std::sqrt(sum / plane.size()) > 2 * std::max(0.1, fit.sigma_px) + 0.5)
      report.warnings.push_back("the camera model reprojects the control points with " + Fixed(std::sqrt(sum / plane.size())) +
                                " px RMS: the intrinsics may not belong to this camera");
  }

  // Report.
  FillResiduals(calibration, points, report);
  FillCoverage(calibration, fit, points, report);
  // A world placed by the origin pixel moves with the fit's error there: the error relative to it.
  const std::optional<Eigen::Vector2d> anchor =
      placement.value("placed_by", "") == "origin" ? options.origin_px : std::optional<Eigen::Vector2d>();
  report.extra["error_field"] =
      SampleErrorField(width, height, [&](const Eigen::Vector2d& p) { return PlaneFitWorldSigma(fit, p, anchor); }, "plane fit covariance")
          .ToJson();
  report.distortion = DistortionModelName(fit_options.distortion);
  report.k1 = fit.distortion.k1;
  report.k2 = fit.distortion.k2;
  report.centre_fitted = fit.centre_fitted;
  report.perspective_fitted = fit.perspective_fitted;
  report.perspective_p = fit.perspective_p;
  report.sigma_px = fit.sigma_px;
  report.plane_offset_m = plane_offset;
  Eigen::Vector2d centre = Eigen::Vector2d::Zero();
  if (!frame_points.empty()) {
    const Eigen::Vector2d t = placement.contains("frame_origin_world_m")
                                  ? Eigen::Vector2d(placement["frame_origin_world_m"][0].get<double>(), placement["frame_origin_world_m"][1].get<double>())
                                  : Eigen::Vector2d::Zero();
    centre = rot * Eigen::Vector2d(frame_size / 2, frame_size / 2) + t;
  } else {
    for (const auto& p : points) centre += p.position;
    centre /= static_cast<double>(points.size());
  }
  std::string distance_source;
  CameraModel scale_camera;
  if (camera) {
    scale_camera = *camera;
    distance_source = "intrinsics";
  } else if (auto estimated = PerspectiveVariation(fit.world_to_pixel, points) >= kMinPerspectiveVariation
                                   ? CameraFromHomography(fit.world_to_pixel, width, height)
                                   : std::nullopt) {
    scale_camera = *estimated;
    distance_source = "homography";
  } else {
    const double d = options.camera_distance.value_or(kDefaultCameraDistance);
    if (!(d > options.scale_error_offset)) throw UsageError("--camera-distance must exceed the 0.5 m of the scale-error estimate");
    scale_camera = CameraAtDistance(fit.world_to_pixel, width, height, d);
    distance_source = options.camera_distance ? "assumed (--camera-distance)" : "assumed (10 m, the study's set-up; give --intrinsics or --camera-distance)";
  }
  report.extra["perspective_variation"] = PerspectiveVariation(fit.world_to_pixel, points);
  report.scale_error = ComputeScaleError(scale_camera, centre, frame_size, options.scale_error_offset, distance_source);
  if (plane_offset != 0) {
    const double d = report.scale_error.camera_distance_m;
    report.plane_offset_scale_pct = camera ? 0 : plane_offset / (d - plane_offset) * 100;
    if (!camera)
      report.warnings.push_back("the athlete's plane is " + Fixed(plane_offset, 2) + " m nearer the camera than the frame: the plane "
                                "mapping measures it about " + Fixed(report.plane_offset_scale_pct, 2) +
                                " % too large (camera distance " + distance_source + "); give --intrinsics to map it exactly");
  }
  if (fit_options.distortion == DistortionModel::kNone && report.max_px > 1.0)
    report.warnings.push_back("control-point residuals reach " + Fixed(report.max_px, 2) +
                              " px: a misplaced point, or lens distortion (try --distortion k1)");
  if (fit_options.distortion == DistortionModel::kNone && points.size() >= 6)
    AddDistortionTest(points, fit_options, source, requested, report);
  if (!fit.converged) report.warnings.push_back("the refinement did not converge; the result may be inaccurate");
  report.extra["world_frame"] = placement;
  report.extra["source"] = source;

  CalibrationResult result;
  result.calibration = calibration;
  result.report = report;
  result.points = points;
  result.origin_px = origin_px;
  result.plane_fit = fit;
  return result;
}

// World control points (posts, the edge) with the frame's tags go into the joint field fit once
// they can place the world themselves (4 or more); fewer only extend the single-image fit.
constexpr size_t kMinWorldPointsForJointFit = 4;
size_t WorldPointCount(const std::vector<ControlPoint>& points) {
  return static_cast<size_t>(std::count_if(points.begin(), points.end(), [](const ControlPoint& p) { return p.system == PointSystem::kWorld; }));
}

}  // namespace

CalibrationResult CalibrateFromControlPoints(const std::vector<ControlPoint>& points, int width, int height,
                                             const CalibrateOptions& options, const std::string& source,
                                             const std::optional<CameraModel>& intrinsics, const std::string& intrinsics_source) {
  if (width <= 0 || height <= 0) throw UsageError("the image size is unknown: give --image-size WxH with a points file");
  CheckPlacement(options, width, height);
  const DistortionModel requested = options.distortion.value_or(DistortionModel::kAuto);
  CalibrateOptions concrete = options;
  concrete.distortion = requested == DistortionModel::kAuto ? DistortionModel::kNone : requested;
  CalibrationResult result = CalibrateWithModel(points, width, height, concrete, source, intrinsics, intrinsics_source, requested);
  // auto: the distortion-free calibration placed the points and tested them; refit with the
  // model the test chose, keeping its evidence.
  const auto& test = result.report.distortion_test;
  if (requested == DistortionModel::kAuto && test && test->chosen != DistortionModel::kNone) {
    const DistortionChoice evidence = *test;
    concrete.distortion = evidence.chosen;
    result = CalibrateWithModel(points, width, height, concrete, source, intrinsics, intrinsics_source, requested);
    result.report.distortion_test = evidence;
  }
  return result;
}

CalibrationResult CalibrateFromTags(const std::vector<TagDetection>& input_tags, const std::vector<ControlPoint>& extra_points,
                                    int width, int height, const CalibrateOptions& options, const std::string& source,
                                    const std::optional<CameraModel>& intrinsics, const std::string& intrinsics_source) {
  if (!options.lines.empty() || (!input_tags.empty() && !intrinsics && WorldPointCount(extra_points) >= kMinWorldPointsForJointFit)) {
    if (intrinsics) throw UsageError("--lines and --intrinsics cannot be combined: the lines fit the lens the intrinsics already give");
    TagPose pose;
    pose.tags = input_tags;
    return CalibrateField(input_tags.empty() ? std::vector<TagPose>() : std::vector<TagPose>{pose}, 0, extra_points, options.lines,
                          width, height, options, source);
  }
  const double tag_size = options.tag_size.value_or(0.5), frame_size = options.frame_size.value_or(2.0);
  const double rotation = options.rotation_deg.value_or(0);
  std::vector<TagDetection> tags = input_tags;
  auto points_of = [&](const std::vector<TagDetection>& list) {
    std::vector<ControlPoint> points = FrameTagControlPoints(list, tag_size, frame_size, rotation);
    points.insert(points.end(), extra_points.begin(), extra_points.end());
    return points;
  };
  CalibrationResult result = CalibrateFromControlPoints(points_of(tags), width, height, options, source, intrinsics, intrinsics_source);
  // The model chosen (auto) or asked for is kept through the corner iterations, and so is the
  // evidence of the choice.
  CalibrateOptions fitted = options;
  fitted.distortion = ParseDistortionModel(result.report.distortion);
  const std::string requested = result.report.distortion_requested;
  const auto evidence = result.report.distortion_test;
  const bool distortion = *fitted.distortion != DistortionModel::kNone;
  for (int iteration = 0; distortion && iteration < 5; ++iteration) {
    const PixelDistortion d = result.calibration.distortion();
    double change = 0;
    std::vector<TagDetection> next = input_tags;
    for (size_t i = 0; i < next.size(); ++i) {
      if (!next[i].refined) continue;
      RecomputeCorners(next[i], [&](const Eigen::Vector2d& p) { return d.Undistort(p); },
                       [&](const Eigen::Vector2d& p) { return d.Distort(p); });
      for (int c = 0; c < 4; ++c) change = std::max(change, (next[i].corners[c] - tags[i].corners[c]).norm());
    }
    tags = next;
    result = CalibrateFromControlPoints(points_of(tags), width, height, fitted, source, intrinsics, intrinsics_source);
    if (change < 1e-4) break;
  }
  result.report.distortion_requested = requested;
  result.report.distortion_test = evidence;
  result.tags = tags;
  return result;
}

namespace {

Eigen::Vector2d PixelCentre(const std::vector<TagDetection>& tags) {
  Eigen::Vector2d sum = Eigen::Vector2d::Zero();
  int n = 0;
  for (const auto& tag : tags)
    for (const auto& c : tag.corners) sum += c, ++n;
  return n > 0 ? Eigen::Vector2d(sum / n) : Eigen::Vector2d::Zero();
}

// How far a pose looks tilted: |log(width / height)| of its four tag centres (0 for a frame
// facing the camera with square pixels; 0.13 for 30 degrees about an axis in its plane); NaN
// without all four tags.
double TiltScore(const std::vector<TagDetection>& tags) {
  Eigen::Vector2d c[4];
  int found = 0;
  for (const auto& tag : tags)
    if (tag.id >= 0 && tag.id < 4) c[tag.id] = tag.centre, ++found;
  if (found < 4) return NAN;
  const double width = 0.5 * ((c[1] - c[0]).norm() + (c[2] - c[3]).norm()), height = 0.5 * ((c[3] - c[0]).norm() + (c[2] - c[1]).norm());
  return std::abs(std::log(width / height));
}
constexpr double kFacingTilt = 0.03;  // about 14 degrees

// The pose the origin / frame position place: given, else of the poses facing the camera (if
// any) the one nearest the origin pixel, else the first.
int PlacedPose(const std::vector<TagPose>& poses, int placed, const CalibrateOptions& options) {
  if (placed >= 0 && placed < static_cast<int>(poses.size())) return placed;
  if (!options.origin_px) return 0;
  const auto facing = [](const TagPose& p) { return TiltScore(p.tags) < kFacingTilt; };
  const bool any_facing = std::any_of(poses.begin(), poses.end(), facing);
  int best = -1;
  for (size_t i = 0; i < poses.size(); ++i) {
    if (any_facing && !facing(poses[i])) continue;
    if (best < 0 || (PixelCentre(poses[i].tags) - *options.origin_px).norm() < (PixelCentre(poses[best].tags) - *options.origin_px).norm())
      best = static_cast<int>(i);
  }
  return best;
}

// The jump direction of the joint fit: given, or as the single-image calibration judges it from
// the placed pose's frame points and the origin pixel.
JumpDirection JointJumpDirection(const std::vector<TagPose>& poses, int placed, const CalibrateOptions& options, int width, int height) {
  if (options.jump_direction && *options.jump_direction != JumpDirection::kAuto) return *options.jump_direction;
  if (placed < 0 || !options.origin_px) return JumpDirection::kRight;
  PlaneFitOptions fit_options;
  fit_options.width = width;
  fit_options.height = height;
  Json unused;
  const auto points = FrameTagControlPoints(poses[placed].tags, options.tag_size.value_or(0.5), options.frame_size.value_or(2.0),
                                            options.rotation_deg.value_or(0));
  return ResolveJumpDirection(points, options, fit_options, "the placed pose", unused);
}

FieldFitInput FieldInput(const std::vector<TagPose>& poses, int placed, const std::vector<ControlPoint>& extra_points,
                         const std::vector<PixelPolyline>& lines, int width, int height, const CalibrateOptions& options) {
  const double tag_size = options.tag_size.value_or(0.5), frame_size = options.frame_size.value_or(2.0);
  const double rotation = options.rotation_deg.value_or(0);
  FieldFitInput input;
  input.width = width;
  input.height = height;
  input.lines = lines;
  input.rotation_deg = rotation;
  input.origin_px = options.origin_px;
  input.jump_left = JointJumpDirection(poses, placed, options, width, height) == JumpDirection::kLeft;
  for (size_t i = 0; i < poses.size(); ++i) {
    FramePose pose;
    pose.corners = FrameTagControlPoints(poses[i].tags, tag_size, frame_size, rotation);
    pose.first_frame = poses[i].first_frame;
    pose.last_frame = poses[i].last_frame;
    pose.placed = static_cast<int>(i) == placed;
    pose.label = "pose " + std::to_string(i + 1) +
                 (pose.first_frame >= 0 ? " (frames " + std::to_string(pose.first_frame) + "-" + std::to_string(pose.last_frame) + ")" : "");
    input.poses.push_back(pose);
  }
  for (const auto& p : extra_points) {
    if (p.system == PointSystem::kWorld) input.world_points.push_back(p);
    else if (placed >= 0) input.poses[placed].corners.push_back(p);  // clicked frame corners belong to the placed pose
  }
  // A frame position places the frame system directly: world = M R frame + T (M mirrors X when
  // the jump goes to the image's left).
  if (options.frame_position && placed >= 0) {
    const Eigen::Matrix2d rot = Eigen::Vector2d(input.jump_left ? -1 : 1, 1).asDiagonal() * Rotation(rotation);
    const Eigen::Vector2d t = *options.frame_position - rot * FrameTagCentre(options.frame_position_tag, frame_size);
    for (auto& c : input.poses[placed].corners) c.position = rot * c.position + t, c.system = PointSystem::kWorld;
  }
  return input;
}

// --distortion none on data that show the lens: the warning, with what the auto fit finds.
std::vector<std::string> ForcedNoDistortionWarning(const FieldFitInput& input, FieldFitOptions options, const std::string& source) {
  options.distortion = DistortionModel::kAuto;
  const FieldFit automatic = FitField(input, options, source);
  if (automatic.distortion == DistortionModel::kNone || automatic.parameters.size() < 4) return {};
  const ParameterEstimate& k1 = automatic.parameters[3];
  return {"the calibration's data show lens distortion (k1 " + Fixed(k1.value, 4) + " +- " + Fixed(k1.sigma, 4) + ", " + k1.note +
          "): without it fitted, positions far from the frame are off; use --distortion auto (the default) or k1"};
}

// The report of a field fit, in the single-image report's terms plus the parameter table.
void FillFieldReport(const FieldFit& fit, const FieldFitInput& input, const CalibrateOptions& options, CalibrationReport& report) {
  std::vector<ControlPoint> world_points = input.world_points, covered;
  for (size_t i = 0; i < input.poses.size(); ++i)
    for (auto c : input.poses[i].corners) {
      const Eigen::Vector3d w = fit.pose_to_world[i] * Eigen::Vector4d(c.position.x(), c.position.y(), 0, 1);
      c.position = w.head<2>();
      c.system = PointSystem::kWorld;
      (input.poses[i].placed ? world_points : covered).push_back(c);
    }
  FillResiduals(fit.calibration, world_points, report);
  covered.insert(covered.end(), world_points.begin(), world_points.end());
  FillCoverage(fit.calibration, PlaneFit(), covered, report);
  double worst = 0;
  for (const Eigen::Vector2d& pixel : ImageBorderPixels(input.width, input.height)) {
    const double sigma = std::hypot(fit.WorldSigmaAt(pixel), fit.UndeterminedErrorAt(pixel));
    if (std::isfinite(sigma)) worst = std::max(worst, sigma);
  }
  report.coverage.predicted_edge_error_mm = fit.has_covariance ? worst * 1000 : NAN;
  report.distortion = DistortionModelName(fit.distortion);
  report.distortion_requested = DistortionModelName(options.distortion.value_or(DistortionModel::kAuto));
  report.k1 = fit.calibration.distortion().k1;
  report.k2 = fit.calibration.distortion().k2;
  report.centre_fitted = fit.centre_fitted;
  report.sigma_px = fit.sigma_px;
  report.plane_offset_m = options.plane_offset.value_or(0);
  report.camera_model = fit.calibration.camera().has_value();
  report.camera_source = report.camera_model ? "field fit" : "";
  Eigen::Vector2d centre = Eigen::Vector2d::Zero();
  for (size_t i = 0; i < fit.poses.size(); ++i)
    if (input.poses[i].placed) centre = {fit.poses[i].dx, fit.poses[i].dy};
  report.scale_error = ComputeScaleError(fit.camera, centre, options.frame_size.value_or(2.0), options.scale_error_offset,
                                         fit.focal_determined ? "field fit (tilted poses)" : options.camera_distance ? "assumed (--camera-distance)"
                                                                                                                     : "assumed (10 m, the study's set-up; give --camera-distance)");
  report.parameters = fit.parameters;
  report.poses = fit.poses;
  report.warnings.insert(report.warnings.end(), fit.warnings.begin(), fit.warnings.end());
  Json details = fit.ToJson();
  details.erase("parameters");
  details.erase("poses");
  report.extra["field_fit"] = details;
}

}  // namespace

CalibrationResult CalibrateField(const std::vector<TagPose>& input_poses, int placed_index, const std::vector<ControlPoint>& extra_points,
                                 const std::vector<PixelPolyline>& lines, int width, int height, const CalibrateOptions& options,
                                 const std::string& source) {
  if (width <= 0 || height <= 0) throw UsageError("the image size is unknown");
  CheckPlacement(options, width, height);
  FieldFitOptions fit_options;
  fit_options.distortion = options.distortion.value_or(DistortionModel::kAuto);
  fit_options.centre = options.centre;
  fit_options.plane_offset = options.plane_offset.value_or(0);
  fit_options.camera_distance = options.camera_distance;
  fit_options.robust_px = options.robust_px;
  const int placed = input_poses.empty() ? -1 : PlacedPose(input_poses, placed_index, options);
  std::vector<TagPose> poses = input_poses;
  FieldFitInput input = FieldInput(poses, placed, extra_points, lines, width, height, options);
  FieldFit fit = FitField(input, fit_options, source);
  const std::vector<ParameterEstimate> chosen = fit.parameters;  // the model choice's notes (F-tests)
  std::vector<std::string> forced_warnings;
  if (fit_options.distortion == DistortionModel::kNone) forced_warnings = ForcedNoDistortionWarning(input, fit_options, source);
  // Lens distortion bends the tags' edges: recompute the corners with the fitted distortion.
  fit_options.distortion = fit.distortion;
  for (int iteration = 0; fit.distortion != DistortionModel::kNone && iteration < 3; ++iteration) {
    const PixelDistortion d = fit.calibration.distortion();
    double change = 0;
    std::vector<TagPose> next = input_poses;
    for (size_t p = 0; p < next.size(); ++p)
      for (size_t i = 0; i < next[p].tags.size(); ++i) {
        if (!next[p].tags[i].refined) continue;
        RecomputeCorners(next[p].tags[i], [&](const Eigen::Vector2d& q) { return d.Undistort(q); },
                         [&](const Eigen::Vector2d& q) { return d.Distort(q); });
        for (int c = 0; c < 4; ++c) change = std::max(change, (next[p].tags[i].corners[c] - poses[p].tags[i].corners[c]).norm());
      }
    poses = next;
    input = FieldInput(poses, placed, extra_points, lines, width, height, options);
    const Json evidence = fit.evidence;
    fit = FitField(input, fit_options, source);
    fit.evidence = evidence;  // the model choice was made on the first fit
    for (auto& p : fit.parameters)
      for (const auto& c : chosen)
        if (p.name == c.name && p.determined == c.determined) p.note = c.note;
    if (change < 1e-4) break;
  }
  fit.warnings.insert(fit.warnings.end(), forced_warnings.begin(), forced_warnings.end());
  CalibrationResult result;
  result.calibration = fit.calibration;
  FillFieldReport(fit, input, options, result.report);
  result.field = fit;
  const bool by_points = !options.frame_position && input.world_points.size() >= kMinWorldPointsForJointFit;
  Json placement = {{"placed_by", options.frame_position ? "frame position" : by_points || !options.origin_px ? "world points" : "origin"},
                    {"placed_pose", placed + 1}, {"rotation_deg", options.rotation_deg.value_or(0)},
                    {"jump_direction", JumpDirectionName(ImageJumpDirection(fit.calibration))},
                    {"tag_size_m", options.tag_size.value_or(0.5)}, {"frame_size_m", options.frame_size.value_or(2.0)}};
  if (by_points && options.origin_px) {
    // The world points place the world; the origin pixel is only checked against them.
    const Eigen::Vector2d o = fit.calibration.ToWorld(*options.origin_px);
    placement["origin_world_m"] = {o.x(), o.y()};
    if (o.norm() > 0.05)
      result.report.warnings.push_back("the origin pixel maps to (" + Fixed(o.x()) + ", " + Fixed(o.y()) +
                                       ") m in the world fixed by the world-coordinate points, not to (0, 0): check --origin or the points");
  }
  result.report.extra["world_frame"] = placement;
  result.report.extra["source"] = source;
  result.report.extra["error_field"] =
      SampleErrorField(width, height, [&](const Eigen::Vector2d& p) { return fit.WorldSigmaAt(p); }, "joint field fit").ToJson();
  if (placed >= 0) result.tags = poses[placed].tags;
  for (const auto& r : result.report.residuals) {
    ControlPoint point;
    point.label = r.label;
    point.pixel = r.pixel;
    point.position = r.world;
    result.points.push_back(point);
  }
  result.origin_px = options.origin_px ? options.origin_px : std::optional<Eigen::Vector2d>(fit.calibration.ToPixel({0, 0}));
  return result;
}

CalibrationResult Calibrate(const CalibrationSources& sources, const CalibrateOptions& options) {
  if (!sources.image && !sources.points) throw UsageError("give a calibration image or clip, or --points with --image-size");
  const double tag_size = options.tag_size.value_or(0.5), frame_size = options.frame_size.value_or(2.0);
  if (!(tag_size > 0 && frame_size > tag_size)) throw UsageError("--tag-size and --frame-size must be positive, the frame larger than a tag");
  std::vector<ControlPoint> points;
  std::vector<TagDetection> tags;
  AveragedTags averaged;
  int width = 0, height = 0;
  cv::Mat first_image;
  std::string source;
  if (sources.image) {
    source = sources.image->string();
    const auto frames = ReadCalibrationFrames(*sources.image, options.max_clip_frames);
    width = frames.front().second.cols;
    height = frames.front().second.rows;
    if (sources.video_size && (sources.video_size->x() != width || sources.video_size->y() != height))
      throw InputError(source, "", "is " + std::to_string(width) + "x" + std::to_string(height) + " pixels but the trial video " +
                                       sources.video_name + " is " + std::to_string(sources.video_size->x()) + "x" +
                                       std::to_string(sources.video_size->y()),
                       "film the calibration frame with the same camera setting as the jump");
    TagDetector detector(options.detector);
    std::vector<std::vector<TagDetection>> per_frame;
    std::vector<int> numbers;
    for (const auto& [number, frame] : frames) {
      per_frame.push_back(detector.Detect(frame));
      numbers.push_back(number);
    }
    averaged = AverageTags(per_frame, numbers);
    tags = averaged.tags;
    for (const auto& [number, frame] : frames)
      if (!averaged.used_frames.empty() && number == averaged.used_frames.front()) first_image = frame;
    if (first_image.empty()) first_image = frames.front().second;
    if (tags.size() < 2 && !sources.points) {
      std::vector<int> found, others;
      for (const auto& list : per_frame)
        for (const auto& tag : list)
          if (std::find(found.begin(), found.end(), tag.id) == found.end()) found.push_back(tag.id);
      std::sort(found.begin(), found.end());
      std::string problem = "shows " + std::to_string(tags.size()) + " usable tag" + (tags.size() == 1 ? "" : "s") +
                            " of the calibration frame (tag36h11 ids 0-3); tags found: " + IdList(found);
      if (frames.size() > 1)
        problem += "; " + std::to_string(averaged.frames_used) + " of " + std::to_string(frames.size()) + " frames usable";
      throw InputError(source, "", problem,
                       "check that the image shows the frame with its four tags, or click the frame corners (and other points) "
                       "into a points file u,v,x,y and run 'skjump calibrate --points points.csv --image-size " +
                           std::to_string(width) + "x" + std::to_string(height) + "'");
    }
  }
  if (sources.points) {
    const auto file_points = ReadControlPoints(*sources.points);
    points.insert(points.end(), file_points.begin(), file_points.end());
    if (source.empty()) source = sources.points->string();
    if (!sources.image) {
      if (!sources.image_size) throw UsageError("a points file without an image needs --image-size WxH (the video's frame size)");
      width = sources.image_size->x();
      height = sources.image_size->y();
      if (sources.video_size && *sources.video_size != *sources.image_size)
        throw InputError(sources.points->string(), "", "is for " + std::to_string(width) + "x" + std::to_string(height) +
                                                           " images but the trial video " + sources.video_name + " is " +
                                                           std::to_string(sources.video_size->x()) + "x" + std::to_string(sources.video_size->y()),
                         "give the points in pixels of the trial video");
    }
  }
  std::optional<CameraModel> intrinsics;
  std::string intrinsics_source;
  Json views_json;
  if (options.intrinsics) {
    intrinsics = LoadOpenCvIntrinsics(*options.intrinsics, width, height);
    intrinsics_source = "intrinsics";
  } else if (!options.intrinsics_views.empty()) {
    std::vector<ViewPoints> views;
    TagDetector detector(options.detector);
    for (const auto& path : options.intrinsics_views) {
      const auto frames = ReadCalibrationFrames(path, 1);
      const cv::Mat& view = frames.front().second;
      if (view.cols != width || view.rows != height)
        throw InputError(path.string(), "", "is " + std::to_string(view.cols) + "x" + std::to_string(view.rows) + ", the calibration image " +
                                                std::to_string(width) + "x" + std::to_string(height),
                         "use views from the same camera setting");
      ViewPoints v;
      v.source = path.string();
      for (const auto& p : FrameTagControlPoints(detector.Detect(view), tag_size, frame_size, 0)) {
        v.plane.push_back(p.position);
        v.pixels.push_back(p.pixel);
      }
      views.push_back(v);
    }
    double rms = 0;
    intrinsics = EstimateIntrinsicsFromViews(views, width, height, &rms);
    intrinsics_source = "views";
    views_json = {{"views", options.intrinsics_views.size()}, {"rms_px", rms}, {"fx", intrinsics->fx}, {"fy", intrinsics->fy},
                  {"cx", intrinsics->cx}, {"cy", intrinsics->cy}, {"k1", intrinsics->k1}, {"k2", intrinsics->k2}};
  }
  CalibrationResult result = CalibrateFromTags(tags, points, width, height, options, source, intrinsics, intrinsics_source);
  tags = result.tags;
  result.image = first_image;
  CalibrationReport& report = result.report;
  for (const auto& tag : tags) report.tag_ids.push_back(tag.id);
  for (const auto& tag : averaged.others) report.other_tag_ids.push_back(tag.id);
  if (sources.image && averaged.frames_read > 1) {
    report.clip_frames_read = averaged.frames_read;
    report.clip_frames_used = averaged.frames_used;
    report.clip_skipped = averaged.skipped;
  }
  if (sources.image && tags.size() < 4 && tags.size() > 0)
    report.warnings.push_back("only tags " + IdList(report.tag_ids) + " of the frame's four were found");
  for (const auto& tag : tags)
    if (!tag.refined)
      report.warnings.push_back("tag " + std::to_string(tag.id) + ": sub-pixel edge fit failed, libapriltag's corners used");
  if (!views_json.is_null()) report.extra["intrinsics_from_views"] = views_json;
  if (options.intrinsics) report.extra["intrinsics_file"] = options.intrinsics->string();
  return result;
}

namespace {

// calibration.frame_position [x, y] (m) and .frame_position_tag (0..3) of a trial.json.
void ReadFramePosition(const Json& calibration, const std::string& file, CalibrateOptions& options) {
  if (calibration.contains("frame_position")) {
    const Json& p = calibration.at("frame_position");
    if (!p.is_array() || p.size() != 2 || !p[0].is_number() || !p[1].is_number())
      throw InputError(file, "field 'calibration.frame_position'", "must be [x, y] in metres",
                       "give the world position of the tag's centre (X forward from the take-off edge, Y up)");
    options.frame_position = Eigen::Vector2d(p[0].get<double>(), p[1].get<double>());
  }
  if (calibration.contains("frame_position_tag")) {
    const Json& t = calibration.at("frame_position_tag");
    if (!t.is_number_integer())
      throw InputError(file, "field 'calibration.frame_position_tag'", "must be a whole number 0..3",
                       "0 bottom-left, 1 bottom-right, 2 top-right, 3 top-left");
    options.frame_position_tag = t.get<int>();
  }
}

}  // namespace

CalibrationResult CalibrateFromTrial(const Trial& trial, const CalibrateOptions& overrides) {
  const CalibrationSource& c = trial.calibration;
  const std::string file = trial.path.string();
  CalibrateOptions options = overrides;
  const Json calibration_json = trial.raw.is_object() ? trial.raw.value("calibration", Json::object()) : Json::object();
  // The placement: the options' origin or frame position replaces the trial's.
  if (!options.origin_px && !options.frame_position) {
    options.origin_px = c.origin_px;
    ReadFramePosition(calibration_json, file, options);
    options.placement_file = file;
  }
  if (!options.rotation_deg) options.rotation_deg = c.rotation_deg;
  if (!options.jump_direction && calibration_json.contains("jump_direction")) {
    const Json& d = calibration_json.at("jump_direction");
    try {
      if (!d.is_string()) throw UsageError("not a string");
      options.jump_direction = ParseJumpDirection(d.get<std::string>(), "jump_direction");
    } catch (const UsageError&) {
      throw InputError(file, "field 'calibration.jump_direction'", "must be \"auto\", \"right\" or \"left\"",
                       "where the jump goes in the image; leave it out for auto (from the take-off edge's side of the frame)");
    }
  }
  if (!options.tag_size) options.tag_size = c.tag_size;
  if (!options.frame_size) options.frame_size = c.frame_size;
  if (!options.plane_offset) options.plane_offset = c.plane_offset;
  if (!options.intrinsics && c.intrinsics) options.intrinsics = c.intrinsics;
  if (!options.distortion && calibration_json.contains("distortion")) {
    const Json& d = calibration_json.at("distortion");
    try {
      if (!d.is_string()) throw UsageError("not a string");
      options.distortion = ParseDistortionModel(d.get<std::string>());
    } catch (const UsageError&) {
      throw InputError(file, "field 'calibration.distortion'", "must be \"auto\", \"none\", \"k1\" or \"k1k2\"",
                       "leave it out for auto (fitted when the control points show it)");
    }
  }
  CalibrationSources sources;
  sources.image = c.image;
  sources.points = c.points;
  if (!c.image && !c.points)
    throw InputError(trial.path.string(), "field 'calibration'", "names neither an image nor a points file",
                     "add calibration.image (the frame's still image or clip) or calibration.points");
  if (trial.video) {
    sources.video_size = VideoFrameSize(*trial.video);
    sources.video_name = trial.video->filename().string();
    if (!c.image) sources.image_size = sources.video_size;
  }
  return Calibrate(sources, options);
}

}  // namespace skjump
