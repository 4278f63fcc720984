#pragma once
// The contrast window that brings a high-bit-depth clip (10-16 bit) to the 8 bits the tracker,
// the calibration and the displays work in (docs/camera_files.md): per clip, from the grey
// levels of a few frames spread over it, the window [lo, hi] between the 0.01st and 99.99th
// percentile is mapped linearly onto 0-255. A few saturated or dead pixels do not compress the
// range; a dim recording that uses a fifth of a 12-bit range still gets all 256 levels.
#include <vector>

#include <opencv2/core.hpp>

namespace skjump {

struct ContrastWindow {
  double lo = 0, hi = 255;  // native grey levels mapped to 0 and 255
};

// The window over `samples` (CV_16UC1/CV_16UC3, or 8-bit) of a clip with `bit_depth` bits.
ContrastWindow AutoContrastWindow(const std::vector<cv::Mat>& samples, int bit_depth);

// A native frame through the window to CV_8U (same channels).
cv::Mat ApplyContrastWindow(const cv::Mat& native, const ContrastWindow& window);

// Display adjustment of an 8-bit image (digitiser and overlay keys): contrast (gain about the
// mid grey 128, 1 = unchanged) and brightness (grey levels added).
cv::Mat AdjustDisplay(const cv::Mat& image, double contrast, double brightness);

}  // namespace skjump
