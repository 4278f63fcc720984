#include "sync/photocells.h"

#include <algorithm>
#include <cmath>
#include <random>

#include <gtest/gtest.h>

#include "core/error.h"

namespace skjump {
namespace {

constexpr double kRate = 2000;

std::vector<double> Times(int n) {
  std::vector<double> t(n);
  for (int k = 0; k < n; ++k) t[k] = k / kRate;
  return t;
}

// A channel idle at `idle` and at `cut` during [t_cut, t_release), with a linear analog
// transition 1.5 ms wide centred on each switch instant, sampled: the linear interpolation of
// the 50 % crossing then lands exactly on the switch instant.
std::vector<double> Pulse(const std::vector<double>& t, double t_cut, double t_release, double idle = 5.0,
                          double cut = 0.05) {
  std::vector<double> v(t.size());
  const double half = 0.75e-3;
  for (size_t k = 0; k < t.size(); ++k) {
    const double in = std::clamp((t[k] - t_cut + half) / (2 * half), 0.0, 1.0);
    const double out = std::clamp((t[k] - t_release + half) / (2 * half), 0.0, 1.0);
    v[k] = idle + (in - out) * (cut - idle);
  }
  return v;
}

TEST(Photocells, FindsSubSampleEdgesOfAnAnalogTransition) {
  const auto t = Times(2000);
  const double t_cut = 0.41237, t_release = 0.42311;
  const PhotocellChannel c = DetectPhotocell(t, Pulse(t, t_cut, t_release), {}, "pc10", 10, "test");
  ASSERT_EQ(c.passes.size(), 1u);
  EXPECT_NEAR(c.passes[0].cut, t_cut, 1e-9);
  EXPECT_NEAR(c.passes[0].release, t_release, 1e-9);
  EXPECT_NEAR(c.event, t_cut, 1e-9);
  EXPECT_NEAR(c.idle_level, 5.0, 1e-12);
  EXPECT_NEAR(c.cut_level, 0.05, 1e-12);
}

TEST(Photocells, AnIdealSampledStepIsWithinHalfASample) {
  const auto t = Times(2000);
  for (double t_cut : {0.30001, 0.30013, 0.30024, 0.30049}) {
    std::vector<double> v(t.size(), 5.0);
    for (size_t k = 0; k < t.size(); ++k)
      if (t[k] >= t_cut && t[k] < t_cut + 0.01) v[k] = 0.0;
    const PhotocellChannel c = DetectPhotocell(t, v, {}, "pc0", 0, "test");
    EXPECT_LE(std::abs(c.event - t_cut), 0.5 / kRate + 1e-12) << t_cut;
  }
}

TEST(Photocells, IgnoresNoiseBouncesAndSpikes) {
  const auto t = Times(4000);
  const double t_cut = 1.23456, t_release = 1.24521;
  std::vector<double> v = Pulse(t, t_cut, t_release);
  std::mt19937 rng(7);
  std::normal_distribution<double> noise(0, 0.05);
  for (double& x : v) x += noise(rng);
  const size_t first = static_cast<size_t>(std::ceil(t_cut * kRate));
  v[first + 1] = 5.0;                     // bounce back just after the cut
  v[first + 3] = 4.8;                     // and again
  const size_t last = static_cast<size_t>(std::ceil(t_release * kRate));
  v[last + 1] = 0.1;                      // bounce after the release
  v[500] = 0.0;                           // a one-sample spike long before
  v[3000] = 0.2, v[3001] = 0.1;           // a two-sample glitch later (shorter than 2 ms)
  const PhotocellChannel c = DetectPhotocell(t, v, {}, "pc6", 6, "test");
  ASSERT_EQ(c.passes.size(), 1u);
  EXPECT_LT(std::abs(c.passes[0].cut - t_cut), 1 / kRate);
  EXPECT_LT(std::abs(c.passes[0].release - t_release), 1 / kRate);
  EXPECT_NEAR(c.noise, 0.05, 0.01);
}

TEST(Photocells, EdgeChoiceAndPolarity) {
  const auto t = Times(2000);
  const double t_cut = 0.5001, t_release = 0.5203;
  const auto low_idle = Pulse(t, t_cut, t_release, 0.1, 4.9);  // a cell that rises while cut
  PhotocellOptions options;
  EXPECT_NEAR(DetectPhotocell(t, low_idle, options, "pc0", 0, "test").event, t_cut, 1e-9);
  options.edge = PhotocellEdge::kRelease;
  EXPECT_NEAR(DetectPhotocell(t, low_idle, options, "pc0", 0, "test").event, t_release, 1e-9);
  options.edge = PhotocellEdge::kFalling;
  EXPECT_NEAR(DetectPhotocell(t, low_idle, options, "pc0", 0, "test").event, t_release, 1e-9);
  options.edge = PhotocellEdge::kRising;
  EXPECT_NEAR(DetectPhotocell(t, low_idle, options, "pc0", 0, "test").event, t_cut, 1e-9);
  const auto high_idle = Pulse(t, t_cut, t_release);
  options.edge = PhotocellEdge::kFalling;
  EXPECT_NEAR(DetectPhotocell(t, high_idle, options, "pc0", 0, "test").event, t_cut, 1e-9);
  EXPECT_EQ(ParsePhotocellEdge("rising"), PhotocellEdge::kRising);
  EXPECT_THROW(ParsePhotocellEdge("up"), UsageError);
}

TEST(Photocells, SeparatePassesAreKept) {
  const auto t = Times(3000);
  auto v = Pulse(t, 0.3, 0.31);
  const auto second = Pulse(t, 0.9, 0.92);
  for (size_t k = 0; k < v.size(); ++k) v[k] = std::min(v[k], second[k]);
  const PhotocellChannel c = DetectPhotocell(t, v, {}, "pc12", 12, "test");
  ASSERT_EQ(c.passes.size(), 2u);
  EXPECT_NEAR(c.event, 0.3, 1e-9);
  EXPECT_NEAR(c.passes[1].cut, 0.9, 1e-9);
}

TEST(Photocells, AChannelThatNeverSwitchesIsAnError) {
  const auto t = Times(1000);
  std::vector<double> v(t.size(), 5.0);
  std::mt19937 rng(3);
  std::normal_distribution<double> noise(0, 0.02);
  for (double& x : v) x += noise(rng);
  try {
    DetectPhotocell(t, v, {}, "pc0", 0, "force.csv");
    FAIL() << "no error";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("never switches"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("pc0"), std::string::npos) << e.what();
  }
  v[400] = 0;  // one spike is not a switch either
  EXPECT_THROW(DetectPhotocell(t, v, {}, "pc0", 0, "force.csv"), InputError);
}

TEST(Photocells, ABeamStillCutAtTheEndHasNoRelease) {
  const auto t = Times(1000);
  const auto v = Pulse(t, 0.4, 10.0);
  EXPECT_NEAR(DetectPhotocell(t, v, {}, "pc0", 0, "test").event, 0.4, 1e-9);
  PhotocellOptions options;
  options.edge = PhotocellEdge::kRelease;
  EXPECT_THROW(DetectPhotocell(t, v, options, "pc0", 0, "test"), InputError);
}

}  // namespace
}  // namespace skjump
