// Unit tests of the parts: gap filling, derivatives, angles and unwrapping, level crossings,
// residual analysis, landmark mapping files.
#include <unistd.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <map>
#include <numbers>
#include <random>

#include <gtest/gtest.h>

#include "core/csv.h"
#include "core/error.h"
#include "kinematics/angles.h"
#include "kinematics/landmark_mapping.h"
#include "kinematics/butterworth.h"
#include "kinematics/derivatives.h"
#include "kinematics/events.h"
#include "kinematics/gap_filling.h"
#include "kinematics/residual_analysis.h"

namespace skjump {
namespace {

const double kNaN = std::nan("");

TEST(GapFilling, CubicGapsAreFilledExactlyAndLongGapsAreLeft) {
  auto f = [](double i) { return 0.01 * i * i * i - 0.3 * i * i + 2 * i - 5; };
  std::vector<double> x(40);
  for (size_t i = 0; i < x.size(); ++i) x[i] = f(static_cast<double>(i));
  x[0] = x[1] = kNaN;                               // leading: not a gap
  for (size_t i = 10; i < 13; ++i) x[i] = kNaN;     // 3 samples: filled
  for (size_t i = 20; i < 26; ++i) x[i] = kNaN;     // 6 samples: left
  x[39] = kNaN;                                      // trailing: not a gap
  const GapFilling g = FillShortGaps(x, 5);
  ASSERT_EQ(g.gaps.size(), 2u);
  EXPECT_TRUE(g.gaps[0].filled);
  EXPECT_EQ(g.gaps[0].begin, 10u);
  EXPECT_EQ(g.gaps[0].size(), 3u);
  EXPECT_FALSE(g.gaps[1].filled);
  EXPECT_EQ(g.gaps[1].size(), 6u);
  for (size_t i = 10; i < 13; ++i) EXPECT_NEAR(g.values[i], f(static_cast<double>(i)), 1e-10);
  for (size_t i = 20; i < 26; ++i) EXPECT_TRUE(std::isnan(g.values[i]));
  EXPECT_TRUE(std::isnan(g.values[0]));
  EXPECT_TRUE(std::isnan(g.values[39]));
  const auto runs = FiniteRuns(g.values);
  ASSERT_EQ(runs.size(), 2u);
  EXPECT_EQ(runs[0].begin, 2u);
  EXPECT_EQ(runs[0].end, 20u);
  EXPECT_EQ(runs[1].begin, 26u);
  EXPECT_EQ(runs[1].end, 39u);
  // max_gap 0 fills nothing; a single sample between gaps gives a linear/quadratic bridge.
  EXPECT_TRUE(std::isnan(FillShortGaps(x, 0).values[11]));
  const std::vector<double> y = {1, kNaN, 3, kNaN, 5};
  const GapFilling h = FillShortGaps(y, 1);
  EXPECT_NEAR(h.values[1], 2, 1e-12);
  EXPECT_NEAR(h.values[3], 4, 1e-12);
}

TEST(Derivatives, ExactOnQuadraticsIncludingTheEnds) {
  const double dt = 1.0 / 240;
  std::vector<double> x(30);
  for (size_t i = 0; i < x.size(); ++i) {
    const double t = i * dt;
    x[i] = 3 + 25 * t - 4.9 * t * t;
  }
  x[15] = kNaN;  // two runs
  const Derivative d = FirstDerivative(x, dt);
  const Derivative a = SecondDerivative(x, dt);
  for (size_t i = 0; i < x.size(); ++i) {
    if (i == 15) {
      EXPECT_TRUE(std::isnan(d.values[i]));
      continue;
    }
    EXPECT_NEAR(d.values[i], 25 - 9.8 * i * dt, 1e-9) << i;
    EXPECT_NEAR(a.values[i], -9.8, 1e-5) << i;
  }
  EXPECT_TRUE(d.one_sided[0] && d.one_sided[14] && d.one_sided[16] && d.one_sided[29]);
  EXPECT_FALSE(d.one_sided[1] || d.one_sided[13] || d.one_sided[17]);
  EXPECT_TRUE(std::isnan(FirstDerivative({1.0}, dt).values[0]));
  EXPECT_NEAR(FirstDerivative({1.0, 2.0}, 0.5).values[1], 2.0, 1e-15);
}

TEST(Derivatives, QuadraticEndsMatchScipySavgolInterp) {
  const CsvTable t = CsvTable::Read(std::string(SKJUMP_TEST_DATA_DIR) + "/kinematics/derivative_end_fit.csv");
  std::map<int, std::vector<size_t>> cases;
  for (size_t r = 0; r < t.rows(); ++r) cases[static_cast<int>(t.Number(r, t.Column("case")))].push_back(r);
  ASSERT_EQ(cases.size(), 4u);
  for (const auto& [id, rows] : cases) {
    std::vector<double> x;
    for (const size_t r : rows) x.push_back(t.Number(r, t.Column("x")));
    const int window = static_cast<int>(t.Number(rows[0], t.Column("window")));
    const double dt = t.Number(rows[0], t.Column("dt"));
    const Derivative d = FirstDerivativeQuadraticEnds(x, dt, window);
    const Derivative central = FirstDerivative(x, dt);
    int compared = 0;
    for (size_t i = 0; i < rows.size(); ++i) {
      if (t.Cell(rows[i], t.Column("dxdt")).empty()) {  // inside: central differences, unflagged
        EXPECT_EQ(d.values[i], central.values[i]) << "case " << id << " sample " << i;
        EXPECT_FALSE(d.one_sided[i]);
        continue;
      }
      const double expected = t.Number(rows[i], t.Column("dxdt"));
      EXPECT_NEAR(d.values[i], expected, 1e-9 * std::max(1.0, std::abs(expected))) << "case " << id << " sample " << i;
      EXPECT_TRUE(d.one_sided[i]);
      ++compared;
    }
    EXPECT_EQ(compared, 2 * (window / 2)) << "case " << id;
  }
}

TEST(Derivatives, QuadraticEndsAreExactOnParabolasAndAveragedOverNoisyEnds) {
  const double dt = 1.0 / 240;
  std::vector<double> x(40), noisy(40);
  std::mt19937 rng(7);
  std::normal_distribution<double> noise(0, 0.0005);
  for (size_t i = 0; i < x.size(); ++i) {
    const double t = i * dt;
    x[i] = 0.4 + 23.5 * t - 4.9 * t * t;
    noisy[i] = x[i] + noise(rng);
  }
  const Derivative d = FirstDerivativeQuadraticEnds(x, dt, 25);
  for (size_t i = 0; i < x.size(); ++i) EXPECT_NEAR(d.values[i], 23.5 - 9.8 * i * dt, 1e-9) << i;
  // Half a millimetre of noise: the three-point end difference is off by ~0.2 m/s, the fit
  // over 25 samples by a few cm/s.
  const double truth = 23.5;
  EXPECT_LT(std::abs(FirstDerivativeQuadraticEnds(noisy, dt, 25).values[0] - truth), 0.05);
  EXPECT_EQ(FirstDerivativeQuadraticEnds(noisy, dt, 3).values, FirstDerivative(noisy, dt).values);
  // Runs are fitted each on their own, NaN stays NaN.
  x[20] = kNaN;
  const Derivative split = FirstDerivativeQuadraticEnds(x, dt, 25);
  EXPECT_TRUE(std::isnan(split.values[20]));
  EXPECT_NEAR(split.values[19], 23.5 - 9.8 * 19 * dt, 1e-9);
  EXPECT_NEAR(split.values[21], 23.5 - 9.8 * 21 * dt, 1e-9);
}

TEST(Angles, DirectionsInteriorAnglesAndUnwrapping) {
  EXPECT_NEAR(DirectionDeg({1, 1}), 45, 1e-12);
  EXPECT_NEAR(DirectionDeg({-1, -1e-9}), -180, 1e-6);
  EXPECT_NEAR(InteriorAngleDeg({0, 1}, {0, 0}, {1, 0}), 90, 1e-12);
  EXPECT_NEAR(InteriorAngleDeg({-1, 1e-12}, {0, 0}, {1, 0}), 180, 1e-9);
  EXPECT_NEAR(InteriorAngleDeg({1, 1e-7}, {0, 0}, {1, 0}), 0, 1e-5);
  // A rotation through 180 degrees: atan2 jumps from +180 to -180; the unwrapped series is smooth.
  std::vector<double> a;
  for (int i = 0; i < 50; ++i) a.push_back(WrapDeg(170 + 0.5 * i));
  a.push_back(kNaN);
  for (int i = 0; i < 5; ++i) a.push_back(-60 + 360 + i);  // another run, given as +300
  UnwrapDeg(a);
  for (int i = 1; i < 50; ++i) EXPECT_NEAR(a[i] - a[i - 1], 0.5, 1e-12);
  EXPECT_NEAR(a[0], -190, 1e-12);  // median 182.25: the run is shifted into [-180, 180)
  EXPECT_TRUE(std::isnan(a[50]));
  EXPECT_NEAR(a[51], -60, 1e-12);
  std::vector<double> e = {-200, -190};  // epsilon-like: into [0, 360)
  UnwrapDeg(e, 0);
  EXPECT_NEAR(e[0], 160, 1e-12);
  EXPECT_NEAR(e[1], 170, 1e-12);
}

TEST(Events, CrossingsAreExactForCubicsAndGapsAreReported) {
  auto f = [](double i) { return -2.0 + 0.1 * i + 0.002 * i * i - 0.00003 * i * i * i; };
  std::vector<double> x(60);
  for (size_t i = 0; i < x.size(); ++i) x[i] = f(static_cast<double>(i));
  const LevelCrossing c = FirstUpwardCrossing(x, 0.0);
  ASSERT_TRUE(c.found);
  EXPECT_NEAR(f(c.index), 0.0, 1e-12);
  EXPECT_NEAR(SampleAt(x, 12.37), f(12.37), 1e-12);
  EXPECT_NEAR(SampleAt(x, 0.25), x[0] + 0.25 * (x[1] - x[0]), 1e-12);  // linear at the end
  EXPECT_NEAR(SampleAt(x, 59), x[59], 0);
  EXPECT_TRUE(std::isnan(SampleAt(x, 59.5)));
  for (size_t i = 10; i < 25; ++i) x[i] = kNaN;
  const LevelCrossing g = FirstUpwardCrossing(x, 0.0);
  EXPECT_FALSE(g.found);
  EXPECT_TRUE(g.in_gap);
  EXPECT_EQ(g.gap_last_before, 9u);
  EXPECT_EQ(g.gap_first_after, 25u);
  EXPECT_TRUE(std::isnan(SampleAt(x, 9.5)));
  EXPECT_FALSE(FirstUpwardCrossing(x, 100).found);
}

TEST(Events, WithinReachTheRunsEndsAreExtrapolated) {
  // The ankle first seen 0.3 samples after it crossed 0, moving 0.1 per sample.
  auto f = [](double i) { return 0.1 * (i - 19.7) + 0.001 * (i - 19.7) * (i - 19.7); };
  std::vector<double> x(40, kNaN);
  for (size_t i = 20; i < x.size(); ++i) x[i] = f(static_cast<double>(i));
  EXPECT_FALSE(FirstUpwardCrossing(x, 0.0).found);  // no reach: no crossing
  const LevelCrossing c = FirstUpwardCrossing(x, 0.0, 1.0);
  ASSERT_TRUE(c.found);
  EXPECT_NEAR(c.index, 19.7, 0.005);  // the line through the first two samples
  EXPECT_NEAR(c.extrapolated, 20 - c.index, 1e-12);
  EXPECT_FALSE(FirstUpwardCrossing(x, 0.0, 0.2).found);  // beyond a reach of 0.2
  EXPECT_TRUE(std::isnan(SampleAt(x, 19.7)));
  EXPECT_NEAR(SampleAt(x, 19.7, 1.0), f(19.7), 1e-12);  // the quadratic through the end samples
  EXPECT_NEAR(SampleAt(x, 39.6, 1.0), f(39.6), 1e-12);
  EXPECT_TRUE(std::isnan(SampleAt(x, 18.9, 1.0)));  // more than the reach before
  EXPECT_NEAR(SampleAt(x, 25.5, 1.0), SampleAt(x, 25.5), 0);  // inside: unchanged
  // A level the series starts far above is not a crossing.
  EXPECT_FALSE(FirstUpwardCrossing(x, -1.0, 1.0).found);
}

// A smooth movement plus white noise: the residual analysis finds the noise level and a cutoff
// between the signal's highest frequency and the noise.
TEST(ResidualAnalysis, FindsNoiseLevelAndAPlausibleCutoff) {
  const double fs = 240;
  std::mt19937 rng(7);
  std::normal_distribution<double> noise(0, 0.003);
  std::vector<double> x(600);
  for (size_t i = 0; i < x.size(); ++i) {
    const double t = i / fs;
    x[i] = 25 * t + 0.05 * std::sin(2 * std::numbers::pi * 2 * t) + 0.02 * std::sin(2 * std::numbers::pi * 4 * t) +
           noise(rng);
  }
  const ResidualAnalysis r = WinterResidualAnalysis({x}, fs);
  EXPECT_TRUE(r.reached);
  EXPECT_NEAR(r.noise_rms, 0.003, 0.0006);
  EXPECT_GT(r.cutoff_hz, 4.0);
  EXPECT_LT(r.cutoff_hz, 12.0);
  std::printf("residual analysis: noise %.4f m, cutoff %.2f Hz\n", r.noise_rms, r.cutoff_hz);
  EXPECT_THROW(WinterResidualAnalysis({std::vector<double>(5, 1.0)}, fs), std::invalid_argument);
}

}  // namespace
}  // namespace skjump


namespace skjump {
namespace {

std::string WriteTemp(const std::string& name, const std::string& text) {
  const auto path = std::filesystem::temp_directory_path() / ("skjump_kin_" + std::to_string(::getpid()) + "_" + name);
  std::ofstream(path) << text;
  return path.string();
}

TEST(LandmarkMapping, ReadsOtherColumnNamesWithScaleAndRefusesUnknownNames) {
  const std::string map = WriteTemp("map.json", R"({"unit": "m", "scale": 0.001, "frame": "Frame",
      "landmarks": {"hip": "RGT", "knee": {"x": "RKNE_X", "y": "RKNE_Z"}}})");
  const std::string csv = WriteTemp("walk.csv", "Frame,RGT_x,RGT_y,RKNE_X,RKNE_Z,other\n3,1000,900,1100,500,7\n4,,,1110,501,7\n");
  const LandmarkSeries s = ReadMappedLandmarks(csv, LoadLandmarkMapping(map));
  ASSERT_EQ(s.names, (std::vector<std::string>{"hip", "knee"}));
  EXPECT_EQ(s.frames, (std::vector<int>{3, 4}));
  EXPECT_NEAR(s.points[1][0].y(), 0.5, 1e-12);
  EXPECT_NEAR(s.points[0][0].x(), 1.0, 1e-12);
  const std::string bad = WriteTemp("bad.json", R"({"landmarks": {"elbow": "REL"}})");
  try {
    LoadLandmarkMapping(bad);
    ADD_FAILURE() << "elbow accepted";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("elbow"), std::string::npos);
  }
  EXPECT_TRUE(std::isnan(s.points[0][1].x()));
  // Only one coordinate of a point: refused with the line.
  const std::string half = WriteTemp("half.csv", "Frame,RGT_x,RGT_y\n3,1000,900\n4,1010,\n");
  const std::string map2 = WriteTemp("m2.json", R"({"frame": "Frame", "landmarks": {"hip": "RGT"}})");
  EXPECT_THROW(ReadMappedLandmarks(half, LoadLandmarkMapping(map2)), InputError);
  for (const auto& f : {map, csv, bad, half, map2}) std::filesystem::remove(f);
}

}  // namespace
}  // namespace skjump
