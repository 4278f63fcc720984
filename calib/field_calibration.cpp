#include "calib/field_calibration.h"

#include <algorithm>
#include <chrono>
#include <cmath>

#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include "core/error.h"
#include "core/string_printf.h"

namespace fs = std::filesystem;

namespace skjump {
namespace {

double Seconds(std::chrono::steady_clock::time_point since) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - since).count();
}

std::string FramesText(const StillPose& p) {
  return p.first_frame == p.last_frame ? "still image" : StringPrintf("frames %d-%d", p.first_frame, p.last_frame);
}

// A still image as one pose (its tags averaged over itself: AverageTags' checks and order).
StillPoseScan ScanImage(const fs::path& path, const StillPoseOptions& options) {
  const cv::Mat grey = cv::imread(path.string(), cv::IMREAD_GRAYSCALE);
  if (grey.empty()) throw InputError(path.string(), "", "cannot be read as an image or a video", "give a PNG/JPEG image or a clip");
  StillPoseScan scan;
  scan.frames = 1;
  scan.width = grey.cols, scan.height = grey.rows;
  scan.first_frame = scan.best_frame = grey;
  const TagDetector detector(options.detector);
  StillPose pose;
  pose.picture = grey;
  pose.tags = AverageTags({detector.Detect(grey)}, {0});
  for (const auto& tag : pose.tags.tags) pose.centre_px += tag.centre / static_cast<double>(pose.tags.tags.size());
  if (!pose.tags.tags.empty()) scan.poses.push_back(pose);
  return scan;
}

// The placed pose given by --pose (index), else -1: calibrate.h's CalibrateField then places the
// pose nearest --origin (or the world points place the first).
int ChoosePlaced(const std::vector<StillPose>& poses, const FieldCalibrateOptions& options) {
  if (options.pose) {
    if (*options.pose < 1 || *options.pose > static_cast<int>(poses.size()))
      throw UsageError(StringPrintf("--pose %d: the clip has %zu still pose(s) of the frame (1..%zu)", *options.pose,
                                    poses.size(), poses.size()));
    return *options.pose - 1;
  }
  if (options.base.frame_position && poses.size() > 1) {
    std::string list;
    for (size_t i = 0; i < poses.size(); ++i)
      list += StringPrintf("%s%zu: %s, tags at (%.0f, %.0f) px", i ? "; " : "", i + 1, FramesText(poses[i]).c_str(),
                           poses[i].centre_px.x(), poses[i].centre_px.y());
    throw UsageError("--frame-position gives where one pose of the frame stood: say which with --pose N (" + list + ")");
  }
  return -1;
}

// The joint fit of calibrate.h's CalibrateField (corners recomputed with the fitted distortion,
// the report's parameter table and error field) on the still poses; sets the placed pose.
void JointFit(FieldCalibration& result, const FieldCalibrateInputs& inputs, const FieldCalibrateOptions& options, int width,
              int height, const std::string& source) {
  std::vector<TagPose> poses;
  for (const StillPose& pose : result.poses) {
    const bool still_image = pose.first_frame == pose.last_frame;
    poses.push_back({pose.tags.tags, still_image ? -1 : pose.first_frame, still_image ? -1 : pose.last_frame});
  }
  std::vector<ControlPoint> world_points;
  for (const auto& p : inputs.points)
    if (p.system == PointSystem::kWorld) world_points.push_back(p);
  const CalibrationResult joint = CalibrateField(poses, result.placed, world_points, inputs.lines, width, height, options.base, source);
  result.fit = *joint.field;
  result.placed = joint.report.extra.at("world_frame").value("placed_pose", 0) - 1;
  result.warnings.insert(result.warnings.end(), joint.report.warnings.begin(), joint.report.warnings.end());
  if (auto field = ErrorField::FromJson(joint.report.extra.value("error_field", Json()))) result.error_field = *field;
}

std::string FallbackWarning(const StillPoseScan& scan, const fs::path& clip) {
  const std::string fix = "carry the frame to three or more places along the in-run and past the edge and hold it still about "
                          "0.5 s at each (README, calibration clip)";
  if (scan.poses.empty())
    return StringPrintf("the frame never stands still in %s (%d frames): calibrated from its best single frame %d only; ",
                        clip.filename().string().c_str(), scan.frames, scan.fallback_frame) + fix;
  return StringPrintf("the frame stands still at one place only in %s (%s): calibrated from that pose alone, lens distortion "
                      "and the field beyond the frame are poorly determined; ",
                      clip.filename().string().c_str(), FramesText(scan.poses.front()).c_str()) + fix;
}

// Today's single-image calibration of the clip's best frame or its one still pose.
void Fallback(FieldCalibration& result, const StillPoseScan& scan, const FieldCalibrateInputs& inputs,
              const FieldCalibrateOptions& options, const std::string& source) {
  const std::vector<TagDetection> tags = scan.poses.empty() ? scan.fallback_tags : scan.poses.front().tags.tags;
  if (tags.size() < 2 && inputs.points.empty())
    throw InputError(source, "", StringPrintf("shows %zu usable tag(s) of the calibration frame in its best frame", tags.size()),
                     "film the frame with its four tags in view, held still a moment at each place");
  result.fallback = CalibrateFromTags(tags, inputs.points, scan.width, scan.height, options.base, source);
  result.calibration = result.fallback->calibration;
  result.warnings.push_back(FallbackWarning(scan, inputs.input));
  for (const auto& w : result.fallback->report.warnings) result.warnings.push_back(w);
  if (auto field = ErrorField::FromJson(result.fallback->report.extra.value("error_field", Json()))) result.error_field = *field;
}

}  // namespace

bool IsCalibrationClip(const fs::path& path) { return !cv::haveImageReader(path.string()); }

FieldCalibration CalibrateField(const FieldCalibrateInputs& inputs, const FieldCalibrateOptions& options,
                                const std::function<void(const std::string&)>& progress) {
  const std::string source = inputs.input.string();
  const bool clip = inputs.frames.next || IsCalibrationClip(inputs.input);
  if (progress) progress(clip ? "finding the frame's still poses in " + source : "detecting the frame's tags in " + source);
  const auto frames_done = [&](int done, int total) {
    if (progress) progress(StringPrintf("  %d/%d frames", done, total));
  };
  const StillPoseScan scan = !clip                    ? ScanImage(inputs.input, options.still)
                             : inputs.frames.next ? FindStillPoses(inputs.frames, source, options.still, frames_done)
                                                  : FindStillPoses(inputs.input, options.still, frames_done);
  FieldCalibration result;
  result.poses = scan.poses;
  result.frames = scan.frames;
  result.notes = scan.notes;
  result.lines = static_cast<int>(inputs.lines.size());
  result.lines_used = inputs.lines;
  result.decode_seconds = scan.decode_seconds;
  result.detect_seconds = scan.detect_seconds;
  const auto start = std::chrono::steady_clock::now();
  const bool joint = scan.poses.size() >= 2 || (!scan.poses.empty() && !inputs.lines.empty());
  if (!joint && clip) {
    Fallback(result, scan, inputs, options, source);
    result.picture = scan.best_frame;
  } else {
    if (scan.poses.empty())
      throw InputError(source, "", "shows no usable tags of the calibration frame (tag36h11 ids 0-3)",
                       "check that the picture shows the frame with its four tags");
    if (clip && scan.poses.size() < 2) result.warnings.push_back(FallbackWarning(scan, inputs.input) + "; the lines were used");
    result.placed = ChoosePlaced(scan.poses, options);
    if (progress) progress(StringPrintf("joint fit: %zu pose(s), %zu line(s), %zu point(s)", scan.poses.size(),
                                        inputs.lines.size(), inputs.points.size()));
    JointFit(result, inputs, options, scan.width, scan.height, source);
    result.calibration = result.fit->calibration;
    result.picture = scan.poses[result.placed >= 0 ? result.placed : 0].picture;
    if (result.picture.empty()) result.picture = scan.best_frame;
  }
  result.fit_seconds = Seconds(start);
  result.athlete = AthleteErrors(result.error_field, result.calibration, {});
  for (const auto& e : result.athlete)
    if (e.sigma_mm > kAthleteErrorWarnMm) {
      result.warnings.push_back(AthleteErrorText(result.athlete) + StringPrintf(": above %.0f mm", kAthleteErrorWarnMm));
      break;
    }
  return result;
}

Json FieldCalibration::ToJson() const {
  Json json = calibration.ToJson();
  Json report = fallback ? fallback->report.ToJson() : Json::object();
  report["method"] = fit ? "joint field fit" : "single image (fallback)";
  if (fit) report["field_fit"] = fit->ToJson();
  Json poses_json = Json::array();
  for (size_t i = 0; i < poses.size(); ++i) {
    Json ids = Json::array();
    for (const auto& t : poses[i].tags.tags) ids.push_back(t.id);
    poses_json.push_back({{"pose", i + 1}, {"first_frame", poses[i].first_frame}, {"last_frame", poses[i].last_frame},
                          {"frames_used", poses[i].tags.frames_used}, {"tags", ids}, {"placed", static_cast<int>(i) == placed},
                          {"centre_px", {poses[i].centre_px.x(), poses[i].centre_px.y()}}});
  }
  report["still_poses"] = poses_json;
  report["frames_read"] = frames;
  report["lines"] = lines;
  Json lines_json = Json::array();
  for (const auto& line : lines_used) {
    Json pixels = Json::array();
    for (const auto& p : line.pixels) pixels.push_back({p.x(), p.y()});
    lines_json.push_back({{"label", line.label}, {"source", line.source}, {"pixels", pixels}});
  }
  report["lines_used"] = lines_json;
  report["notes"] = notes;
  report["warnings"] = warnings;
  if (!error_field.empty()) report["error_field"] = error_field.ToJson();
  Json athlete_json = Json::array();
  for (const auto& e : athlete)
    athlete_json.push_back({{"x_m", e.x_m}, {"y_m", e.world.y()},
                            {"sigma_mm", std::isfinite(e.sigma_mm) ? Json(e.sigma_mm) : Json(nullptr)}});
  report["athlete_error"] = athlete_json;
  report["seconds"] = {{"decode", decode_seconds}, {"detect", detect_seconds}, {"fit", fit_seconds}};
  json["report"] = report;
  return json;
}

std::string FieldCalibration::ToText() const {
  std::string text;
  if (fallback) {
    text += fallback->report.ToText();
  } else if (fit) {
    text += StringPrintf("joint field fit: %zu still pose(s) of the frame in %d frame(s), %d line(s); RMS %.3f px\n", poses.size(),
                         frames, lines, fit->rms_px);
    for (size_t i = 0; i < poses.size(); ++i)
      text += StringPrintf("  pose %zu: %s, %zu tags%s\n", i + 1, FramesText(poses[i]).c_str(), poses[i].tags.tags.size(),
                           static_cast<int>(i) == placed ? " (placed: the athlete's plane)" : "");
    for (const auto& p : fit->parameters)
      text += StringPrintf("  %-18s %12.6g", p.name.c_str(), p.value) +
              (p.determined && std::isfinite(p.sigma) ? StringPrintf(" +- %.3g", p.sigma) : std::string(" (fixed)")) +
              (p.note.empty() ? "" : "  " + p.note) + "\n";
  }
  for (const auto& n : notes) text += "  note: " + n + "\n";
  text += "  " + AthleteErrorText(athlete) + " (Y 1 m)\n";
  for (const auto& w : warnings)
    if (!fallback || std::find(fallback->report.warnings.begin(), fallback->report.warnings.end(), w) == fallback->report.warnings.end())
      text += "  warning: " + w + "\n";
  return text;
}

CalibrationResult ToCalibrationResult(const FieldCalibration& field) {
  CalibrationResult result = field.fallback ? *field.fallback : CalibrationResult{};
  result.calibration = field.calibration;
  if (!field.fallback) {
    const Json json = field.ToJson().at("report");
    result.report.distortion = field.fit ? DistortionModelName(field.fit->distortion) : "none";
    result.report.rms_px = field.fit ? field.fit->rms_px : 0;
    for (const auto& key : {"method", "field_fit", "still_poses", "frames_read", "lines", "athlete_error"}) result.report.extra[key] = json.at(key);
  }
  result.report.warnings = field.warnings;
  if (!field.error_field.empty()) result.report.extra["error_field"] = field.error_field.ToJson();
  if (!field.picture.empty()) cv::cvtColor(field.picture, result.image, cv::COLOR_GRAY2BGR);
  return result;
}

CalibrationResult CalibrateClipOfTrial(const Trial& trial, const CalibrateOptions& overrides, const ClipFrames& frames) {
  const CalibrationSource& c = trial.calibration;
  const Json calibration = trial.raw.is_object() ? trial.raw.value("calibration", Json::object()) : Json::object();
  FieldCalibrateOptions options;
  options.base = overrides;
  CalibrateOptions& b = options.base;
  if (!b.origin_px && !b.frame_position) {
    b.origin_px = c.origin_px;
    if (calibration.contains("frame_position") && calibration.at("frame_position").is_array() && calibration.at("frame_position").size() == 2)
      b.frame_position = Eigen::Vector2d(calibration.at("frame_position")[0].get<double>(), calibration.at("frame_position")[1].get<double>());
    b.frame_position_tag = calibration.value("frame_position_tag", 0);
  }
  if (calibration.contains("clip_pose") && calibration.at("clip_pose").is_number_integer()) options.pose = calibration.at("clip_pose").get<int>();
  if (!b.rotation_deg) b.rotation_deg = c.rotation_deg;
  if (!b.tag_size) b.tag_size = c.tag_size;
  if (!b.frame_size) b.frame_size = c.frame_size;
  if (!b.plane_offset) b.plane_offset = c.plane_offset;
  if (!b.distortion && calibration.contains("distortion") && calibration.at("distortion").is_string())
    b.distortion = ParseDistortionModel(calibration.at("distortion").get<std::string>());
  options.still.detector = b.detector;
  FieldCalibrateInputs inputs;
  inputs.input = *c.image;
  inputs.frames = frames;
  if (c.points) inputs.points = ReadControlPoints(*c.points);
  return ToCalibrationResult(CalibrateField(inputs, options));
}

}  // namespace skjump
