#include "vision/contrast_window.h"

#include <algorithm>
#include <cmath>

namespace skjump {

ContrastWindow AutoContrastWindow(const std::vector<cv::Mat>& samples, int bit_depth) {
  const int levels = 1 << std::clamp(bit_depth, 1, 16);
  std::vector<double> histogram(levels, 0.0);
  double total = 0;
  for (const cv::Mat& m : samples) {
    const cv::Mat flat = m.reshape(1, 1);
    for (int i = 0; i < flat.cols; ++i) {
      const int v = m.depth() == CV_16U ? flat.at<uint16_t>(0, i) : flat.at<uint8_t>(0, i);
      histogram[std::min(v, levels - 1)] += 1;
    }
    total += flat.cols;
  }
  ContrastWindow w{0, double(levels - 1)};
  if (total == 0) return w;
  const double low_count = 1e-4 * total, high_count = (1 - 1e-4) * total;
  double seen = 0;
  bool low_set = false;
  for (int v = 0; v < levels; ++v) {
    seen += histogram[v];
    if (!low_set && seen > low_count) w.lo = v, low_set = true;
    if (seen >= high_count) {
      w.hi = v;
      break;
    }
  }
  if (w.hi <= w.lo) w.hi = w.lo + 1;
  return w;
}

cv::Mat ApplyContrastWindow(const cv::Mat& native, const ContrastWindow& window) {
  cv::Mat out;
  const double scale = 255.0 / (window.hi - window.lo);
  native.convertTo(out, CV_8U, scale, -window.lo * scale);  // saturating, rounded
  return out;
}

cv::Mat AdjustDisplay(const cv::Mat& image, double contrast, double brightness) {
  if (contrast == 1 && brightness == 0) return image;
  cv::Mat out;
  image.convertTo(out, CV_8U, contrast, 128 * (1 - contrast) + brightness);
  return out;
}

}  // namespace skjump
