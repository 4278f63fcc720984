#include "vision/background_model.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstring>
#include <stdexcept>
#include <string>

#include <opencv2/imgproc.hpp>

#include "vision/patch_match.h"

namespace skjump {

namespace {

// Per-pixel median of single-channel CV_8UC1 images of one size (3 to 255 of them): of an even
// count, the upper of the two middle values.
cv::Mat PerPixelMedian(const std::vector<cv::Mat>& planes) {
  // The median (the (n/2)-th smallest value, 0-based) is the largest level m with fewer than
  // n/2 + 1 values below it, found bit by bit from the top for 16 pixels at once (a GCC/Clang
  // byte vector: one SSE register), instead of a partial sort per pixel.
  typedef uint8_t Bytes __attribute__((vector_size(16)));
  constexpr int kWidth = sizeof(Bytes);
  const size_t n = planes.size();
  const uint8_t k = static_cast<uint8_t>(n / 2);
  cv::Mat median(planes[0].size(), CV_8UC1);
  std::vector<const uint8_t*> rows(n);
  const int cols = median.cols;
  for (int y = 0; y < median.rows; ++y) {
    for (size_t i = 0; i < n; ++i) rows[i] = planes[i].ptr<uint8_t>(y);
    uint8_t* out = median.ptr<uint8_t>(y);
    // Whole vectors, then the row's last 16 pixels (overlapping, computed again: same result).
    for (int x0 = 0; x0 < cols; x0 += kWidth) {
      const int x = cols >= kWidth ? std::min(x0, cols - kWidth) : 0;
      if (cols < kWidth) {  // narrower than a vector: pixel by pixel
        for (int xx = 0; xx < cols; ++xx) {
          uint8_t level = 0;
          for (int bit = 128; bit >= 1; bit >>= 1) {
            const uint8_t candidate = static_cast<uint8_t>(level | bit);
            int below = 0;
            for (size_t i = 0; i < n; ++i) below += rows[i][xx] < candidate;
            if (below <= k) level = candidate;
          }
          out[xx] = level;
        }
        break;
      }
      Bytes level = {};
      for (int bit = 128; bit >= 1; bit >>= 1) {
        const Bytes candidate = level | static_cast<uint8_t>(bit);
        Bytes below = {};
        for (size_t i = 0; i < n; ++i) {
          Bytes values;
          std::memcpy(&values, rows[i] + x, kWidth);
          below -= reinterpret_cast<Bytes>(values < candidate);  // true is all ones (-1)
        }
        level = below <= k ? candidate : level;
      }
      std::memcpy(out + x, &level, kWidth);
    }
  }
  return median;
}

void CheckFrames(const std::vector<cv::Mat>& frames, const char* what) {
  if (frames.size() < 3) throw std::invalid_argument(std::string(what) + " needs at least 3 frames");
  if (frames.size() > 255) throw std::invalid_argument(std::string(what) + " takes at most 255 frames");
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
                                double radius, double gain) {
  const int half = std::max(1, static_cast<int>(std::ceil(radius)));
  const cv::Mat a = SamplePatch(image, point, half), b = SamplePatch(background, point, half);
  double sum = 0;
  int count = 0;
  for (int y = 0; y < a.rows; ++y)
    for (int x = 0; x < a.cols; ++x) {
      if ((x - half) * (x - half) + (y - half) * (y - half) > radius * radius) continue;
      sum += std::abs(a.at<float>(y, x) - gain * b.at<float>(y, x));
      ++count;
    }
  return count ? sum / count : 0;
}

double SceneGain(const cv::Mat& image, const cv::Mat& background) {
  if (image.size() != background.size() || background.type() != CV_8UC1)
    throw std::invalid_argument("SceneGain: the image and the grey background differ in size or type");
  // About 4000 samples, whatever the size.
  const int step = std::max(1, static_cast<int>(std::sqrt(double(image.total()) / 4000)));
  const bool colour = image.channels() == 3;
  std::vector<float> ratios;
  ratios.reserve(image.total() / (step * step) + 1);
  for (int y = step / 2; y < image.rows; y += step)
    for (int x = step / 2; x < image.cols; x += step) {
      const double empty = background.at<uint8_t>(y, x);
      if (empty < 24 || empty > 232) continue;
      const double seen = colour ? 0.114 * image.at<cv::Vec3b>(y, x)[0] + 0.587 * image.at<cv::Vec3b>(y, x)[1] +
                                       0.299 * image.at<cv::Vec3b>(y, x)[2]
                                 : image.at<uint8_t>(y, x);
      ratios.push_back(static_cast<float>(seen / empty));
    }
  if (ratios.empty()) return 1;
  std::nth_element(ratios.begin(), ratios.begin() + ratios.size() / 2, ratios.end());
  return ratios[ratios.size() / 2];
}

}  // namespace skjump
