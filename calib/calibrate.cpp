#include "calib/calibrate.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include <Eigen/LU>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>
#include <opencv2/videoio.hpp>

#include "calib/camera_estimation.h"
#include "calib/tag_averaging.h"
#include "core/error.h"

namespace fs = std::filesystem;

namespace skjump {
namespace {

constexpr double kDefaultCameraDistance = 10.0;  // m, SPEC section 1: "about 10 m away"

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

std::string IdList(const std::vector<int>& ids) {
  if (ids.empty()) return "none";
  std::string text;
  for (int id : ids) text += (text.empty() ? "" : ", ") + std::to_string(id);
  return text;
}

}  // namespace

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

CalibrationResult CalibrateFromControlPoints(const std::vector<ControlPoint>& input_points, int width, int height,
                                             const CalibrateOptions& options, const std::string& source,
                                             const std::optional<CameraModel>& intrinsics, const std::string& intrinsics_source) {
  if (width <= 0 || height <= 0) throw UsageError("the image size is unknown: give --image-size WxH with a points file");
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
  fit_options.centre = options.centre;
  fit_options.perspective = options.perspective;
  fit_options.robust_px = options.robust_px;
  fit_options.width = width;
  fit_options.height = height;

  // Place the frame system in the world: world = R(rotation) * frame + T.
  const Eigen::Matrix2d rot = Rotation(rotation);
  Json placement = Json::object();
  if (!frame_points.empty()) {
    Eigen::Vector2d translation;
    if (!world_points.empty()) {
      // World points fix T: fit the larger set alone, map the other set's pixels through it.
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
      translation = sum / static_cast<double>(others.size());
      placement["placed_by"] = "world points";
    } else {
      if (!options.origin_px)
        throw UsageError("the world origin is unknown: give --origin U,V (the take-off edge's pixel), calibration.origin_px in "
                         "trial.json, or control points in world coordinates");
      const PlaneFit local = Fit(frame_points, fit_options, source);
      translation = -rot * FitToPlane(local, *options.origin_px);
      placement["placed_by"] = "origin";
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
  if (options.origin_px) {
    const Eigen::Vector2d o = FitToPlane(fit, *options.origin_px);
    placement["origin_px"] = {options.origin_px->x(), options.origin_px->y()};
    placement["origin_world_m"] = {o.x(), o.y()};  // (0, 0) unless world points placed the frame
    if (placement["placed_by"] == "world points" && o.norm() > 0.05)
      report.warnings.push_back("the origin pixel maps to (" + Fixed(o.x()) + ", " + Fixed(o.y()) +
                                ") m in the world fixed by the world-coordinate points, not to (0, 0): check --origin or the points");
  }
  placement["rotation_deg"] = rotation;
  placement["tag_size_m"] = options.tag_size.value_or(0.5);
  placement["frame_size_m"] = frame_size;

  // The camera path.
  std::optional<CameraModel> camera;
  if (intrinsics) {
    std::vector<Eigen::Vector2d> plane, pixels;
    for (const auto& p : points) plane.push_back(p.position), pixels.push_back(p.pixel);
    camera = SolvePlanePose(*intrinsics, plane, pixels, source);
    // Z points towards the camera (SPEC); the offset plane is on the camera's side.
    const double signed_offset = camera->Centre().z() >= 0 ? plane_offset : -plane_offset;
    if (camera->Centre().z() < 0)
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
  if (fit_options.distortion == DistortionModel::kNone && points.size() >= 6) {
    // Not fitting distortion must not hide it: fit k1 as a check and report how far the two
    // mappings part over the image (the error the unfitted calibration makes if the lens has
    // the distortion the points show), with the k1 estimate's significance.
    PlaneFitOptions check_options = fit_options;
    check_options.distortion = DistortionModel::kK1;
    check_options.centre = CentreMode::kFixed;
    const PlaneFit check = Fit(points, check_options, source);
    // k1 (parameter 8) is at its place in the fitted list (6 mapping terms before it when affine).
    const auto k1_at = std::find(check.fitted.begin(), check.fitted.end(), 8) - check.fitted.begin();
    const double k1_sigma = k1_at < check.covariance.rows() ? std::sqrt(std::max(0.0, check.covariance(k1_at, k1_at))) : NAN;
    double difference = 0;
    for (int i = 0; i <= 20; ++i)
      for (const Eigen::Vector2d& pixel :
           {Eigen::Vector2d(i * (width - 1) / 20.0, 0), Eigen::Vector2d(i * (width - 1) / 20.0, height - 1),
            Eigen::Vector2d(0, i * (height - 1) / 20.0), Eigen::Vector2d(width - 1, i * (height - 1) / 20.0)})
        difference = std::max(difference, (FitToPlane(check, pixel) - FitToPlane(fit, pixel)).norm());
    const double significance = k1_sigma > 0 ? std::abs(check.distortion.k1) / k1_sigma : NAN;
    report.extra["distortion_check"] = {{"k1", check.distortion.k1}, {"k1_sigma", k1_sigma}, {"significance", significance},
                                        {"border_difference_mm", difference * 1000}};
    if (significance > 3)
      report.warnings.push_back("the control points show lens distortion (k1 " + Fixed(check.distortion.k1, 4) + " +- " +
                                Fixed(k1_sigma, 4) + "): without it fitted, positions at the image border are off by up to " +
                                Fixed(difference * 1000, 0) + " mm; use --distortion k1");
  }
  if (!fit.converged) report.warnings.push_back("the refinement did not converge; the result may be inaccurate");
  report.extra["world_frame"] = placement;
  report.extra["source"] = source;

  CalibrationResult result;
  result.calibration = calibration;
  result.report = report;
  result.points = points;
  result.origin_px = options.origin_px;
  return result;
}

CalibrationResult CalibrateFromTags(const std::vector<TagDetection>& input_tags, const std::vector<ControlPoint>& extra_points,
                                    int width, int height, const CalibrateOptions& options, const std::string& source,
                                    const std::optional<CameraModel>& intrinsics, const std::string& intrinsics_source) {
  const double tag_size = options.tag_size.value_or(0.5), frame_size = options.frame_size.value_or(2.0);
  const double rotation = options.rotation_deg.value_or(0);
  std::vector<TagDetection> tags = input_tags;
  auto points_of = [&](const std::vector<TagDetection>& list) {
    std::vector<ControlPoint> points = FrameTagControlPoints(list, tag_size, frame_size, rotation);
    points.insert(points.end(), extra_points.begin(), extra_points.end());
    return points;
  };
  CalibrationResult result = CalibrateFromControlPoints(points_of(tags), width, height, options, source, intrinsics, intrinsics_source);
  const bool distortion = options.distortion.value_or(DistortionModel::kNone) != DistortionModel::kNone;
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
    result = CalibrateFromControlPoints(points_of(tags), width, height, options, source, intrinsics, intrinsics_source);
    if (change < 1e-4) break;
  }
  result.tags = tags;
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

CalibrationResult CalibrateFromTrial(const Trial& trial, const CalibrateOptions& overrides) {
  const CalibrationSource& c = trial.calibration;
  CalibrateOptions options = overrides;
  if (!options.origin_px && c.origin_px) options.origin_px = c.origin_px;
  if (!options.rotation_deg) options.rotation_deg = c.rotation_deg;
  if (!options.tag_size) options.tag_size = c.tag_size;
  if (!options.frame_size) options.frame_size = c.frame_size;
  if (!options.plane_offset) options.plane_offset = c.plane_offset;
  if (!options.intrinsics && c.intrinsics) options.intrinsics = c.intrinsics;
  const Json calibration_json = trial.raw.is_object() ? trial.raw.value("calibration", Json::object()) : Json::object();
  if (!options.distortion && calibration_json.contains("distortion") && calibration_json.at("distortion").is_string()) {
    try {
      options.distortion = ParseDistortionModel(calibration_json.at("distortion").get<std::string>());
    } catch (const UsageError&) {
      throw InputError(trial.path.string(), "field 'calibration.distortion'", "must be none, k1 or k1k2");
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
