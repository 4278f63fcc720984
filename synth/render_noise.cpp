#include "synth/render_noise.h"

#include <algorithm>
#include <cmath>
#include <vector>

namespace skjump {

uint64_t SplitMix64(uint64_t x) {
  x += 0x9e3779b97f4a7c15ULL;
  x = (x ^ (x >> 30)) * 0xbf58476d1ce4e5b9ULL;
  x = (x ^ (x >> 27)) * 0x94d049bb133111ebULL;
  return x ^ (x >> 31);
}

// 16 random bits index a table of standard-normal quantiles, four samples per 64-bit draw
// (cv::RNG's normal fill took 10 ms per 640x480 frame, this about 1 ms).
void AddGaussianNoise(cv::Mat& image, double sigma, uint64_t stream) {
  static const std::vector<float> quantiles = [] {
    std::vector<float> table(65536);
    for (size_t i = 0; i < table.size(); ++i) {
      // Inverse normal CDF at the bin centre by bisection on erfc.
      const double p = (i + 0.5) / table.size();
      double lo = -10, hi = 10;
      for (int k = 0; k < 80; ++k) {
        const double mid = 0.5 * (lo + hi);
        (0.5 * std::erfc(-mid / std::sqrt(2.0)) < p ? lo : hi) = mid;
      }
      table[i] = static_cast<float>(0.5 * (lo + hi));
    }
    return table;
  }();
  const float s = static_cast<float>(sigma);
  uint64_t state = stream;
  CV_Assert(image.isContinuous() && image.depth() == CV_32F);
  float* data = image.ptr<float>();
  const size_t n = image.total() * image.channels();
  for (size_t i = 0; i < n; i += 4) {
    state += 0x9e3779b97f4a7c15ULL;
    uint64_t bits = SplitMix64(state);
    for (size_t k = i; k < std::min(n, i + 4); ++k, bits >>= 16) data[k] += s * quantiles[bits & 0xffff];
  }
}

}  // namespace skjump
