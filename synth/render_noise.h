#pragma once
// Seeded sensor noise for the renderer.
#include <cstdint>

#include <opencv2/core.hpp>

namespace skjump {

// A well-mixed 64-bit hash (SplitMix64's finaliser), used to derive independent noise streams.
uint64_t SplitMix64(uint64_t x);

// Adds Gaussian noise of standard deviation `sigma` to every channel of a continuous CV_32F
// image. The distribution is Gaussian to 1/65536 in probability (tails cut at 4.3 sigma); the
// same `stream` gives the same noise.
void AddGaussianNoise(cv::Mat& image, double sigma, uint64_t stream);

}  // namespace skjump
