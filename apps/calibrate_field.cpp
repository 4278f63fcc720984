#include "apps/calibrate_field.h"

#include <iostream>

#include <opencv2/imgcodecs.hpp>

#include "calib/auto_lines.h"
#include "calib/error_map.h"
#include "calib/field_calibration.h"
#include "calib/pixel_lines.h"
#include "core/error.h"
#include "core/output_files.h"
#include "core/string_printf.h"
#include "vision/clip_frames.h"

namespace skjump::apps {
namespace {

std::string Png(const cv::Mat& image) {
  std::vector<uchar> buffer;
  if (!cv::imencode(".png", image, buffer)) throw std::runtime_error("PNG encoding failed");
  return std::string(buffer.begin(), buffer.end());
}

Eigen::Vector2i InputSize(const std::filesystem::path& input, const std::optional<CameraClip>& camera_clip) {
  if (camera_clip) return {camera_clip->reader->info().width, camera_clip->reader->info().height};
  if (!std::filesystem::is_regular_file(input)) throw InputError(input.string(), "", "does not exist", "give the calibration image or clip");
  if (!IsCalibrationClip(input)) {
    const cv::Mat image = cv::imread(input.string(), cv::IMREAD_GRAYSCALE);
    if (!image.empty()) return {image.cols, image.rows};
  }
  const auto size = VideoFrameSize(input);
  if (!size) throw InputError(input.string(), "", "cannot be read as an image or a video", "give a PNG/JPEG image or a clip");
  return *size;
}

}  // namespace

bool UsesFieldCalibration(const std::string& input, const std::string& lines) {
  return !input.empty() && (!lines.empty() || IsCalibrationClipInput(input));
}

void RunFieldCalibration(const FieldCalibrateCli& cli, const CalibrateOptions& options) {
  const std::optional<CameraClip> camera_clip = OpenCameraClip(cli.input);
  const Eigen::Vector2i size = InputSize(cli.input, camera_clip);
  FieldCalibrateInputs inputs;
  inputs.input = cli.input;
  if (camera_clip) inputs.frames = camera_clip->frames;
  if (!cli.lines.empty() && cli.lines != "auto") inputs.lines = ReadPixelLines(cli.lines, size.x(), size.y());
  if (!cli.points.empty()) inputs.points = ReadControlPoints(cli.points);
  for (const auto& p : inputs.points)
    if (p.system == PointSystem::kFrame)
      throw InputError(cli.points, "point '" + p.label + "'", "is in the frame system",
                       "with a clip or --lines give world points (system world: the take-off frame); the frame's tags are found");
  FieldCalibrateOptions field;
  field.base = options;
  field.pose = cli.pose;
  field.still.detector = options.detector;
  auto progress = [](const std::string& message) { std::cerr << "calibrate: " << message << "\n"; };
  if (cli.lines == "auto") {
    // The empty scene: the clip's first frame or the image, the frame's tags masked out.
    const cv::Mat scene = camera_clip                   ? camera_clip->reader->Frame(0).clone()
                          : IsCalibrationClip(cli.input) ? FirstVideoFrameGrey(cli.input)
                                                         : cv::imread(cli.input.string(), cv::IMREAD_GRAYSCALE);
    inputs.lines = FindStraightEdges(scene, {}, TagRegions(scene, options.detector));
    std::cerr << "calibrate: --lines auto found " << inputs.lines.size() << " long straight edge(s)\n";
    for (const auto& line : inputs.lines)
      std::cerr << StringPrintf("  %s: %zu points from (%.0f, %.0f) to (%.0f, %.0f) px\n", line.label.c_str(), line.pixels.size(),
                                line.pixels.front().x(), line.pixels.front().y(), line.pixels.back().x(), line.pixels.back().y());
  }
  const FieldCalibration result = CalibrateField(inputs, field, progress);
  const Json json = result.ToJson();
  std::string map_png;
  if (!cli.error_map.empty())
    map_png = Png(DrawErrorMap(result.picture, result.error_field, {AthleteBand(result.calibration)}, result.athlete));
  if (!map_png.empty()) WriteFileAtomically(cli.error_map, map_png, cli.force);
  try {
    WriteFileAtomically(cli.out, DumpJson(json), cli.force);
  } catch (...) {
    std::error_code ec;
    if (!map_png.empty()) std::filesystem::remove(cli.error_map, ec);
    throw;
  }
  if (cli.json) {
    Json printed = json;
    printed["out"] = cli.out.string();
    std::cout << DumpJson(printed);
    return;
  }
  std::cout << result.ToText() << "wrote " << cli.out.string() << "\n";
  if (!cli.error_map.empty()) std::cout << "wrote " << cli.error_map.string() << "\n";
}

void WriteErrorMapOfResult(const CalibrationResult& result, const std::filesystem::path& out, bool force) {
  const auto field = ErrorField::FromJson(result.report.extra.value("error_field", Json()));
  const ErrorField f = field ? *field : ErrorField{result.calibration.width(), result.calibration.height(), 0, 0, {}, ""};
  const auto athlete = AthleteErrors(f, result.calibration, {});
  WriteFileAtomically(out, Png(DrawErrorMap(result.image, f, {AthleteBand(result.calibration)}, athlete)), force);
}

std::string AthleteErrorLine(const CalibrationResult& result) {
  const auto field = ErrorField::FromJson(result.report.extra.value("error_field", Json()));
  if (!field) return "";
  return AthleteErrorText(AthleteErrors(*field, result.calibration, {})) + " (Y 1 m)";
}

}  // namespace skjump::apps
