// The edge handling of the landmark filter, measured against scipy's default (the reason
// kinematics does not use the default; see zero_lag_filter.h).
#include "kinematics/zero_lag_filter.h"

#include <cmath>
#include <numbers>
#include <random>

#include <gtest/gtest.h>

#include "kinematics/butterworth.h"

namespace skjump {
namespace {

// RMS error against the noise-free signal over the `edge` samples at each end.
double EdgeRms(const std::vector<double>& y, const std::vector<double>& truth, size_t edge) {
  double sum = 0;
  for (size_t i = 0; i < edge; ++i) {
    sum += std::pow(y[i] - truth[i], 2);
    sum += std::pow(y[y.size() - 1 - i] - truth[y.size() - 1 - i], 2);
  }
  return std::sqrt(sum / (2 * edge));
}

TEST(ZeroLagFilter, ScipyModeIsScipysFiltFilt) {
  std::vector<double> x(50);
  for (size_t i = 0; i < x.size(); ++i) x[i] = std::sin(0.1 * i) + 0.01 * i * i;
  const auto a = ZeroLagLowPass(x, 2, 6, 240, EdgeHandling::kScipy);
  const auto b = FiltFilt(ButterworthLowPass(2, 6, 240), x);
  for (size_t i = 0; i < x.size(); ++i) EXPECT_EQ(a[i], b[i]);
  EXPECT_THROW(ZeroLagLowPass(std::vector<double>(9, 0.0), 2, 6, 240, EdgeHandling::kQuadratic), std::invalid_argument);
  EXPECT_NO_THROW(ZeroLagLowPass(std::vector<double>(10, 0.0), 2, 6, 240, EdgeHandling::kQuadratic));
}

TEST(ZeroLagFilter, LongExtensionsRemoveTheEdgeTransientOfMovingLandmarks) {
  const double fs = 240, fc = 6;
  const size_t n = 120;  // half a second: the take-off window
  std::mt19937 rng(3);
  std::normal_distribution<double> noise(0, 0.003);
  // Ramp (in-run), parabola (flight), and a flight path with a posture oscillation.
  std::vector<std::vector<double>> truths(3, std::vector<double>(n));
  for (size_t i = 0; i < n; ++i) {
    const double t = i / fs;
    truths[0][i] = 25 * t - 3;
    truths[1][i] = 25 * t - 3 - 4.9 * t * t;
    truths[2][i] = 25 * t - 3 - 4.9 * t * t + 0.2 * std::sin(2 * std::numbers::pi * 1.5 * t);
  }
  double rms[3][3] = {};
  const int trials = 40;
  for (int k = 0; k < trials; ++k)
    for (size_t s = 0; s < truths.size(); ++s) {
      std::vector<double> x = truths[s];
      for (double& v : x) v += noise(rng);
      for (int e = 0; e < 3; ++e)
        rms[s][e] += std::pow(EdgeRms(ZeroLagLowPass(x, 2, fc, fs, static_cast<EdgeHandling>(e)), truths[s], 20), 2);
    }
  for (size_t s = 0; s < 3; ++s) {
    for (int e = 0; e < 3; ++e) rms[s][e] = std::sqrt(rms[s][e] / trials);
    std::printf("signal %zu: edge RMS scipy %.2f mm, odd %.2f mm, quadratic %.2f mm\n", s, rms[s][0] * 1e3,
                rms[s][1] * 1e3, rms[s][2] * 1e3);
    EXPECT_GT(rms[s][0], 0.02);   // scipy's default: centimetres at the ends
    EXPECT_LT(rms[s][1], 0.004);  // long odd extension: millimetres
    EXPECT_LT(rms[s][2], 0.002);  // quadratic extrapolation: about the noise reduction
    EXPECT_LT(rms[s][2], rms[s][1]);
  }
  // Noise-free parabola: exact up to rounding with the quadratic extension.
  const auto y = ZeroLagLowPass(truths[1], 2, fc, fs, EdgeHandling::kQuadratic);
  for (size_t i = 0; i < n; ++i) EXPECT_NEAR(y[i], truths[1][i], 1e-6);
}

}  // namespace
}  // namespace skjump
