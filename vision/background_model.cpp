#include "vision/background_model.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <stdexcept>
#include <string>

#include <opencv2/imgproc.hpp>

#include "vision/patch_match.h"

namespace skjump {

namespace {

// Per-pixel median of single-channel CV_8UC1 images of one size.
cv::Mat PerPixelMedian(const std::vector<cv::Mat>& planes) {
  cv::Mat median(planes[0].size(), CV_8UC1);
  const size_t n = planes.size();
  std::vector<uint8_t> values(n);
  for (int y = 0; y < median.rows; ++y) {
    std::vector<const uint8_t*> rows(n);
    for (size_t i = 0; i < n; ++i) rows[i] = planes[i].ptr<uint8_t>(y);
    uint8_t* out = median.ptr<uint8_t>(y);
    for (int x = 0; x < median.cols; ++x) {
      for (size_t i = 0; i < n; ++i) values[i] = rows[i][x];
      std::nth_element(values.begin(), values.begin() + n / 2, values.end());
      out[x] = values[n / 2];
    }
  }
  return median;
}

void CheckFrames(const std::vector<cv::Mat>& frames, const char* what) {
  if (frames.size() < 3) throw std::invalid_argument(std::string(what) + " needs at least 3 frames");
  for (const cv::Mat& frame : frames)
    if (frame.size() != frames[0].size()) throw std::invalid_argument(std::string(what) + ": frames of different sizes");
}

}  // namespace

cv::Mat MedianBackground(const std::vector<cv::Mat>& frames) {
  CheckFrames(frames, "MedianBackground");
  std::vector<cv::Mat> grey(frames.size());
  for (size_t i = 0; i < frames.size(); ++i) {
    if (frames[i].channels() == 3)
      cv::cvtColor(frames[i], grey[i], cv::COLOR_BGR2GRAY);
    else
      grey[i] = frames[i];
  }
  return PerPixelMedian(grey);
}

cv::Mat MedianBackgroundColour(const std::vector<cv::Mat>& frames) {
  CheckFrames(frames, "MedianBackgroundColour");
  std::array<std::vector<cv::Mat>, 3> planes;
  for (const cv::Mat& frame : frames) {
    cv::Mat bgr = frame;
    if (frame.channels() == 1) cv::cvtColor(frame, bgr, cv::COLOR_GRAY2BGR);
    std::vector<cv::Mat> split;
    cv::split(bgr, split);
    for (int c = 0; c < 3; ++c) planes[c].push_back(split[c]);
  }
  std::vector<cv::Mat> medians;
  for (const auto& plane : planes) medians.push_back(PerPixelMedian(plane));
  cv::Mat out;
  cv::merge(medians, out);
  return out;
}

std::vector<int> BackgroundSampleFrames(int first, int last) {
  const int count = std::min(25, last - first + 1);
  std::vector<int> frames;
  for (int i = 0; i < count; ++i)
    frames.push_back(first + static_cast<int>(std::lround(double(i) * (last - first) / std::max(1, count - 1))));
  return frames;
}

double DifferenceFromBackground(const cv::Mat& image, const cv::Mat& background, const Eigen::Vector2d& point,
                                double radius) {
  const int half = std::max(1, static_cast<int>(std::ceil(radius)));
  const cv::Mat a = SamplePatch(image, point, half), b = SamplePatch(background, point, half);
  double sum = 0;
  int count = 0;
  for (int y = 0; y < a.rows; ++y)
    for (int x = 0; x < a.cols; ++x) {
      if (std::hypot(x - half, y - half) > radius) continue;
      sum += std::abs(a.at<float>(y, x) - b.at<float>(y, x));
      ++count;
    }
  return count ? sum / count : 0;
}

}  // namespace skjump
