#include "vision/background_model.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include <opencv2/imgproc.hpp>

#include "vision/patch_match.h"

namespace skjump {

cv::Mat MedianBackground(const std::vector<cv::Mat>& frames) {
  if (frames.size() < 3) throw std::invalid_argument("MedianBackground needs at least 3 frames");
  std::vector<cv::Mat> grey(frames.size());
  for (size_t i = 0; i < frames.size(); ++i) {
    if (frames[i].channels() == 3)
      cv::cvtColor(frames[i], grey[i], cv::COLOR_BGR2GRAY);
    else
      grey[i] = frames[i];
    if (grey[i].size() != grey[0].size()) throw std::invalid_argument("MedianBackground: frames of different sizes");
  }
  cv::Mat median(grey[0].size(), CV_8UC1);
  const size_t n = grey.size();
  std::vector<uint8_t> values(n);
  for (int y = 0; y < median.rows; ++y) {
    std::vector<const uint8_t*> rows(n);
    for (size_t i = 0; i < n; ++i) rows[i] = grey[i].ptr<uint8_t>(y);
    uint8_t* out = median.ptr<uint8_t>(y);
    for (int x = 0; x < median.cols; ++x) {
      for (size_t i = 0; i < n; ++i) values[i] = rows[i][x];
      std::nth_element(values.begin(), values.begin() + n / 2, values.end());
      out[x] = values[n / 2];
    }
  }
  return median;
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
