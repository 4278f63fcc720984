#include "vision/point_picker.h"

#include <cstdio>
#include <iostream>

#include <opencv2/imgcodecs.hpp>

#include "core/error.h"
#include "vision/click_points.h"
#include "vision/image_window.h"
#include "vision/video_reader.h"

namespace skjump {
namespace {

// A still image as it is, else frame `frame` of a video (VideoReader's InputError when the
// file is neither).
cv::Mat LoadPicture(const std::filesystem::path& path, int frame) {
  std::error_code ec;
  if (!std::filesystem::is_regular_file(path, ec))
    throw InputError(path.string(), "", "does not exist or is not a file", "give the calibration image");
  cv::Mat image = cv::imread(path.string(), cv::IMREAD_COLOR);
  if (!image.empty()) return image;
  VideoReader reader(path, 0, VideoReader::Pixels::kColor, size_t(256) << 20);
  if (frame < 0 || !reader.HasFrame(frame))
    throw InputError(path.string(), "frame " + std::to_string(frame), "the video has no such frame", "choose an earlier frame");
  return reader.Frame(frame).clone();
}

}  // namespace

Eigen::Vector2d PickPoint(const PickPointOptions& options) {
  RequireDisplay(kNoDisplayForPick);
  const cv::Mat image = LoadPicture(options.image, options.frame);
  ClickPointsRequest request;
  request.window_name = options.window_name;
  request.title = "pick the " + options.what;
  request.names = {options.what};
  request.frame = [&image](int) -> const cv::Mat& { return image; };
  request.scale = options.scale;
  request.click_moves_last = true;
  request.notes = {options.image.filename().string(), "zoom in (+) on it for a sub-pixel click"};
  const Eigen::Vector2d point = ClickPoints(request).points.at(0);
  char text[96];
  std::snprintf(text, sizeof text, "(%.3f, %.3f)", point.x(), point.y());
  std::cerr << "pick: picked " << options.what << " at " << text << " px" << std::endl;
  return point;
}

std::vector<PixelPolyline> PickLines(const PickPointOptions& options) {
  RequireDisplay(kNoDisplayForPickLines);
  const cv::Mat image = LoadPicture(options.image, options.frame);
  ClickPointsRequest request;
  request.window_name = options.window_name;
  request.title = "pick lines straight in the world";
  request.names = {"line"};
  request.polylines = true;
  request.frame = [&image](int) -> const cv::Mat& { return image; };
  request.scale = options.scale;
  request.notes = {options.image.filename().string(), "in-run edges, rails, posts, horizon;", "3+ points along each, ends and middle"};
  const ClickedPoints clicked = ClickPoints(request);
  std::vector<PixelPolyline> lines;
  for (size_t i = 0; i < clicked.points.size(); ++i) {
    const int line = clicked.line_of.at(i);
    while (static_cast<int>(lines.size()) <= line)
      lines.push_back({"line " + std::to_string(lines.size() + 1), "digitiser", {}});
    lines[line].pixels.push_back(clicked.points[i]);
  }
  while (!lines.empty() && lines.back().pixels.empty()) lines.pop_back();  // n pressed after the last line
  std::cerr << "pick: picked " << lines.size() << " line(s)" << std::endl;
  return lines;
}

}  // namespace skjump
