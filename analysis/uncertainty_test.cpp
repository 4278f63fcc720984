#include "analysis/uncertainty.h"

#include <cmath>
#include <random>

#include <Eigen/Geometry>
#include <gtest/gtest.h>

#include "analysis/analyze_trial.h"
#include "calib/world_landmarks.h"
#include "core/error.h"

namespace skjump {
namespace {

// A small analysed trial made by hand: a 3 x 3 grid of control points with 1 px noise fitted
// (so the plane fit has a covariance), the seven landmarks of a rigid posture moving through the
// take-off at 20 m/s filmed at 200 fps with 0.3 px noise, the world placed at the origin pixel.
TrialAnalysis HandMadeAnalysis() {
  TrialAnalysis a;
  std::mt19937_64 rng(5);
  std::normal_distribution<double> noise(0.0, 0.3), corner_noise(0.0, 1.0);
  const Eigen::Matrix3d h = (Eigen::Matrix3d() << 100, 0, 400, 0, -100, 450, 0, 0, 1).finished();
  const auto project = [&h](const Eigen::Vector2d& w) {
    const Eigen::Vector3d q = h * Eigen::Vector3d(w.x(), w.y(), 1);
    return Eigen::Vector2d(q.head<2>() / q.z());
  };
  std::vector<Eigen::Vector2d> plane, pixels;
  for (double x : {-3.0, 0.0, 3.0})
    for (double y : {0.0, 1.0, 2.0}) {
      plane.emplace_back(x, y);
      pixels.push_back(project({x, y}) + Eigen::Vector2d(corner_noise(rng), corner_noise(rng)));
    }
  PlaneFitOptions fit_options;
  fit_options.width = 800, fit_options.height = 600;
  const PlaneFit fit = FitPlaneMapping(plane, pixels, fit_options, "grid");
  a.calibration.calibration = PlaneCalibration(fit.world_to_pixel, fit.distortion, 800, 600);
  a.calibration.plane_fit = fit;
  a.calibration.report.sigma_px = fit.sigma_px;
  a.calibration.report.scale_error.camera_distance_m = 10;
  a.calibration.origin_px = project({0, 0});
  a.calibration.report.extra["world_frame"] = {{"placed_by", "origin"}};

  a.trial.fps = 200;
  a.trial.athlete.height = 1.75;
  a.trial.athlete.body_mass = 60;
  a.trial.athlete.total_mass = 70;
  a.trial.athlete.equipment = {{"skis", "skis", 6.0, 1.46, 1.08, "ski_tail"}, {"boots", "foot", 2.0, {}, {}, ""},
                               {"suit", "trunk", 2.0, {}, {}, ""}};
  const std::vector<Eigen::Vector2d> posture = {{0.47, 0.88}, {0.0, 0.70}, {0.12, 0.29}, {0.0, 0.0},
                                                {0.2, -0.11}, {1.6, -0.37}, {-0.9, 0.06}};
  std::vector<std::string> names(kLandmarkNames.begin(), kLandmarkNames.end());
  std::vector<int> frames;
  for (int f = 0; f < 100; ++f) frames.push_back(f);
  a.pixels = LandmarkSeries::Empty(names, frames, LandmarkUnit::kPixels);
  a.pixels.quality.assign(names.size(), std::vector<double>(frames.size(), 1.0));
  for (int f = 0; f < 100; ++f) {
    const double t = (f - 50.3) / a.trial.fps;
    const double turn = -0.8 * t;  // the upper body opens at 0.8 rad/s
    for (size_t l = 0; l < names.size(); ++l) {
      Eigen::Vector2d p = posture[l];
      if (l <= 1) p = Eigen::Rotation2Dd(turn) * p;
      const Eigen::Vector2d w = p + Eigen::Vector2d(20 * t, 0.1 - 1.5 * t);
      a.pixels.points[l][f] = project(w) + Eigen::Vector2d(noise(rng), noise(rng));
    }
  }
  a.kinematics = ComputeKinematics(WorldLandmarks(a.pixels, a.calibration.calibration), a.trial.fps, a.trial.athlete,
                                   AnalysisKinematicsDefaults());
  return a;
}

UncertaintyOptions SmallOptions() {
  UncertaintyOptions options;
  options.draws = 60;
  options.share_draws = 30;
  options.seed = 11;
  return options;
}

TEST(Uncertainty, EveryTakeoffQuantityGetsAnIntervalAroundItsValue) {
  const TrialAnalysis a = HandMadeAnalysis();
  ASSERT_TRUE(a.kinematics.takeoff) << a.kinematics.takeoff_problem;
  const UncertaintyResult r = PropagateUncertainty(a, SmallOptions());
  for (const char* name : {"epsilon", "tau", "kappa", "knee", "hip", "Vx", "Vy", "CGx", "CGy"}) {
    const QuantityInterval* q = r.Find(std::string("takeoff_posture.") + name);
    ASSERT_NE(q, nullptr) << name;
    EXPECT_DOUBLE_EQ(q->value, a.kinematics.takeoff->values.at(name)) << name;  // the point value is the analysis's
    EXPECT_GT(q->se, 0) << name;
    EXPECT_LE(q->lo, q->value) << name;
    EXPECT_GE(q->hi, q->value) << name;
  }
  // Angles of a 0.3 px-noise trial at 100 px/m: a fraction of a degree to a few degrees.
  const QuantityInterval* epsilon = r.Find("takeoff_posture.epsilon");
  EXPECT_LT(epsilon->hi - epsilon->lo, 6.0);
  EXPECT_NE(r.Find("by_distance.1.tau"), nullptr);
}

TEST(Uncertainty, SameSeedGivesBitIdenticalIntervalsOnAnyNumberOfThreads) {
  const TrialAnalysis a = HandMadeAnalysis();
  UncertaintyOptions options = SmallOptions();
  const UncertaintyResult two = PropagateUncertainty(a, options);
  options.threads = 1;
  const UncertaintyResult one = PropagateUncertainty(a, options);
  ASSERT_EQ(one.quantities.size(), two.quantities.size());
  for (size_t i = 0; i < one.quantities.size(); ++i) {
    const QuantityInterval &x = one.quantities[i], &y = two.quantities[i];
    if (!std::isfinite(x.se)) continue;
    EXPECT_EQ(x.lo, y.lo) << x.name;
    EXPECT_EQ(x.hi, y.hi) << x.name;
    EXPECT_EQ(x.se, y.se) << x.name;
  }
  options.seed = 12;
  const UncertaintyResult other = PropagateUncertainty(a, options);
  EXPECT_NE(other.Find("takeoff_posture.hip")->se, one.Find("takeoff_posture.hip")->se);
}

TEST(Uncertainty, RemovingASourceShrinksTheIntervalsAndTheSharesAddUp) {
  const TrialAnalysis a = HandMadeAnalysis();
  UncertaintyOptions options = SmallOptions();
  const UncertaintyResult all = PropagateUncertainty(a, options);
  options.disabled = {UncertaintySource::kCalibration};
  const UncertaintyResult without = PropagateUncertainty(a, options);
  int shrunk = 0;
  for (const QuantityInterval& q : all.quantities) {
    if (q.name.rfind("takeoff_posture.", 0) != 0 || !std::isfinite(q.se) || q.se == 0) continue;
    const QuantityInterval* w = without.Find(q.name);
    ASSERT_NE(w, nullptr);
    // The same random numbers for the other sources: removing one cannot widen beyond Monte Carlo noise.
    EXPECT_LE(w->se, q.se * 1.15) << q.name;
    shrunk += w->se < 0.9 * q.se;
    double sum = 0;
    for (const auto& [source, share] : q.shares) {
      sum += share;
      EXPECT_GE(share, 0) << q.name;
    }
    EXPECT_NEAR(sum, 1.0, 1e-9) << q.name;
    EXPECT_EQ(w->shares.count("calibration"), 0u) << q.name;
  }
  EXPECT_GE(shrunk, 2);  // the CoG's position and velocity at least
  const QuantityInterval* cgy = all.Find("takeoff_posture.CGy");
  EXPECT_GT(cgy->shares.at("calibration"), 0.0);
  EXPECT_FALSE(LargestSourcesText(*cgy).empty());
}

TEST(Uncertainty, OptionsNameTheFieldThatIsWrong) {
  UncertaintyOptions options;
  options.draws = 0;
  try {
    options.Check();
    FAIL() << "draws 0 accepted";
  } catch (const UsageError& e) {
    EXPECT_NE(std::string(e.what()).find("draws"), std::string::npos);
  }
  options.draws = -5;
  EXPECT_THROW(options.Check(), UsageError);
  options.draws = 10;
  options.threads = 0;
  EXPECT_THROW(options.Check(), UsageError);
  options.threads = 2;
  EXPECT_NO_THROW(options.Check());
}

TEST(Uncertainty, PlausibleCutoffRangeHoldsTheChosenCutoff) {
  const TrialAnalysis a = HandMadeAnalysis();
  for (const CoordinateFilter& f : a.kinematics.filter) {
    ASSERT_TRUE(f.residual);
    const auto [low, high] = PlausibleCutoffRange(*f.residual, 0.1);
    EXPECT_LE(low, f.cutoff_hz) << f.coordinate;
    EXPECT_GE(high, f.cutoff_hz) << f.coordinate;
    EXPECT_LT(low, high) << f.coordinate;
  }
}

}  // namespace
}  // namespace skjump
