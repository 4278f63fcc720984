#include "calib/field_fit.h"

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <random>

#include <Eigen/Geometry>
#include <gtest/gtest.h>

#include "calib/test_scene.h"
#include "core/error.h"

namespace skjump {
namespace {

// The study's camera (640x480, 10 m from the plane, looking along -Z at X = -1, Y = 1): it sees
// X from about -7 to +5 m, the analysed run of the athlete.
CameraModel Truth(double k1, double k2 = 0) {
  CameraModel camera = testing::StudyCamera(k1);
  camera.k2 = k2;
  return camera;
}

// A pose of the 2 m frame: tag 0's centre at `origin` (world X, Y), `dz` in front of the plane,
// tilted by `tilt_deg` about its vertical axis and `roll_deg` about its horizontal one.
struct PoseSpec {
  Eigen::Vector2d origin;
  double dz = 0, tilt_deg = 0, roll_deg = 0, rotation_deg = 0;
};

Eigen::Isometry3d FrameToWorld(const PoseSpec& spec) {
  Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();
  pose.translate(Eigen::Vector3d(spec.origin.x(), spec.origin.y(), spec.dz));
  pose.rotate(Eigen::AngleAxisd(spec.rotation_deg * M_PI / 180, Eigen::Vector3d::UnitZ()));
  pose.rotate(Eigen::AngleAxisd(spec.tilt_deg * M_PI / 180, Eigen::Vector3d::UnitY()));
  pose.rotate(Eigen::AngleAxisd(spec.roll_deg * M_PI / 180, Eigen::Vector3d::UnitX()));
  return pose;
}

// The 16 tag corners of the frame (frame system), pixels through the truth with noise.
FramePose MakePose(const CameraModel& truth, const PoseSpec& spec, bool placed, double noise_px, std::mt19937& rng) {
  std::normal_distribution<double> noise(0, noise_px);
  FramePose pose;
  pose.placed = placed;
  const Eigen::Isometry3d to_world = FrameToWorld(spec);
  for (int tag = 0; tag < 4; ++tag)
    for (int corner = 0; corner < 4; ++corner) {
      const Eigen::Vector2d centre = Eigen::Vector2d(tag == 1 || tag == 2 ? 2 : 0, tag >= 2 ? 2 : 0);
      const Eigen::Vector2d offset(corner == 1 || corner == 2 ? 0.25 : -0.25, corner >= 2 ? 0.25 : -0.25);
      ControlPoint point;
      point.label = "tag" + std::to_string(tag) + "_" + std::to_string(corner);
      point.position = centre + offset;
      point.system = PointSystem::kFrame;
      const Eigen::Vector3d world = to_world * Eigen::Vector3d(point.position.x(), point.position.y(), 0);
      point.pixel = truth.Project(world) + Eigen::Vector2d(noise(rng), noise(rng));
      if (placed) point.position = world.head<2>(), point.system = PointSystem::kWorld;
      pose.corners.push_back(point);
    }
  return pose;
}

// The placed pose stands in the plane at the take-off edge (test_scene.h's frame: X -1..+1 m); the others are carried
// up the in-run (rising to the left) and down the landing past the edge, roughly in the plane:
// a little nearer or farther, turned a few degrees, or (`tilted`) tilted by 15-30 degrees.
std::vector<PoseSpec> FieldPoses(bool tilted) {
  const double t = tilted ? 1 : 0;
  return {{{-1.0, 0.0}},
          {{-6.5, 1.9}, 0.15, 25 * t + 2, -3, 4},
          {{-5.0, 1.2}, -0.1, -20 * t - 1, 15 * t, -2},
          {{1.0, -1.0}, 0.2, 30 * t + 1, -20 * t + 2, 3},
          {{3.0, -2.2}, -0.15, -25 * t - 2, 25 * t, -5}};
}

FieldFitInput PosesInput(const CameraModel& truth, const std::vector<PoseSpec>& specs, double noise_px, unsigned seed) {
  std::mt19937 rng(seed);
  FieldFitInput input;
  input.width = truth.width;
  input.height = truth.height;
  for (size_t i = 0; i < specs.size(); ++i) input.poses.push_back(MakePose(truth, specs[i], i == 0, noise_px, rng));
  return input;
}

// Straight lines of the scene (in-run edges, the landing's edge, posts, the horizon), pixels
// along them through the truth with noise; only those inside the image.
std::vector<PixelPolyline> SceneLines(const CameraModel& truth, double noise_px, std::mt19937& rng) {
  std::normal_distribution<double> noise(0, noise_px);
  const std::vector<std::pair<Eigen::Vector3d, Eigen::Vector3d>> segments = {
      {{-7.5, 3.0, 0}, {0, 0, 0}},        {{-7.5, 2.2, -1}, {0, -0.6, -1}},  {{0, -0.3, 0}, {5.5, -3.0, 0}},
      {{-7.5, 5.0, -30}, {5.5, 5.0, -30}}, {{-6.6, -3.5, 0}, {-6.6, 5.5, 0}}, {{4.6, -3.5, 0}, {4.6, 5.5, 0}},
      {{-7.5, -3.2, 0}, {5.5, -3.2, 0}}};
  std::vector<PixelPolyline> lines;
  for (size_t s = 0; s < segments.size(); ++s) {
    PixelPolyline line;
    line.label = "line " + std::to_string(s + 1);
    line.source = "test";
    for (int i = 0; i <= 40; ++i) {
      const Eigen::Vector3d w = segments[s].first + (segments[s].second - segments[s].first) * (i / 40.0);
      const Eigen::Vector2d p = truth.Project(w) + Eigen::Vector2d(noise(rng), noise(rng));
      if (p.x() > 2 && p.y() > 2 && p.x() < truth.width - 3 && p.y() < truth.height - 3) line.pixels.push_back(p);
    }
    if (line.pixels.size() >= 10) lines.push_back(line);
  }
  return lines;
}

struct FieldError {
  double rms_mm = 0, max_mm = 0;
};

// World error over a grid of the athlete's plane (Z = offset), X within +-5 m, Y -2..2.5 m (the
// athlete's path from the in-run over the edge to the landing, and the body above it).
FieldError MeasureField(const FieldFit& fit, const CameraModel& truth, double offset) {
  FieldError e;
  double sum = 0;
  int n = 0;
  for (double x = -5; x <= 5.001; x += 0.5)
    for (double y = -2; y <= 2.501; y += 0.5) {
      const Eigen::Vector2d pixel = truth.Project({x, y, offset});
      const double d = (fit.calibration.ToWorld(pixel) - Eigen::Vector2d(x, y)).norm() * 1000;
      sum += d * d;
      e.max_mm = std::max(e.max_mm, d);
      ++n;
    }
  e.rms_mm = std::sqrt(sum / n);
  return e;
}

double Quantile(std::vector<double> values, double q) {
  std::sort(values.begin(), values.end());
  return values[std::min(values.size() - 1, static_cast<size_t>(q * (values.size() - 1) + 0.5))];
}

void PrintStats(const char* what, const std::vector<double>& values) {
  std::printf("%-52s median %7.2f  95th %7.2f  worst %7.2f\n", what, Quantile(values, 0.5), Quantile(values, 0.95),
              *std::max_element(values.begin(), values.end()));
}

// The field error's statistics over the draws of one lens.
void PrintFieldStats(const char* inputs, double k1, double k2, const std::vector<double>& rms, const std::vector<double>& worst) {
  char label[96];
  std::snprintf(label, sizeof label, "%s, k1 %+.2f k2 %+.2f: RMS (mm)", inputs, k1, k2);
  PrintStats(label, rms);
  std::snprintf(label, sizeof label, "%s, k1 %+.2f k2 %+.2f: max (mm)", inputs, k1, k2);
  PrintStats(label, worst);
}

const std::vector<std::pair<double, double>> kLenses = {{-0.1, 0}, {-0.05, 0}, {-0.03, 0}, {0, 0}, {0.03, 0}, {-0.08, 0.05}};
constexpr int kDraws = 5;
constexpr double kCornerNoisePx = 0.05;  // twice the refined tag corners' error in a noisy image (tag_detection_test)

TEST(FieldFit, PosesAlongTheFieldCalibrateTheWholeField) {
  for (const auto& [k1, k2] : kLenses) {
    std::vector<double> rms, worst;
    for (int draw = 0; draw < kDraws; ++draw) {
      const CameraModel truth = Truth(k1, k2);
      const FieldFit fit = FitField(PosesInput(truth, FieldPoses(false), kCornerNoisePx, 100 + draw), FieldFitOptions(), "test");
      const FieldError e = MeasureField(fit, truth, 0);
      rms.push_back(e.rms_mm);
      worst.push_back(e.max_mm);
      EXPECT_LE(e.rms_mm, 10) << "k1 " << k1 << " k2 " << k2 << " draw " << draw;
      EXPECT_LE(e.max_mm, 25) << "k1 " << k1 << " k2 " << k2 << " draw " << draw;
    }
    PrintFieldStats("5 poses", k1, k2, rms, worst);
  }
}


// One image of the frame at the edge plus the scene's straight lines (in-run edges, the landing,
// posts, the horizon; 0.2 px noise along them): the lines determine the distortion.
TEST(FieldFit, OnePosePlusLinesCalibrateTheWholeField) {
  for (const auto& [k1, k2] : kLenses) {
    std::vector<double> rms, worst;
    for (int draw = 0; draw < kDraws; ++draw) {
      const CameraModel truth = Truth(k1, k2);
      FieldFitInput input = PosesInput(truth, {FieldPoses(false).front()}, kCornerNoisePx, 200 + draw);
      std::mt19937 rng(300 + draw);
      input.lines = SceneLines(truth, 0.2, rng);
      const FieldFit fit = FitField(input, FieldFitOptions(), "test");
      const FieldError e = MeasureField(fit, truth, 0);
      rms.push_back(e.rms_mm);
      worst.push_back(e.max_mm);
      EXPECT_LE(e.rms_mm, 10) << "k1 " << k1 << " k2 " << k2 << " draw " << draw;
      EXPECT_LE(e.max_mm, 25) << "k1 " << k1 << " k2 " << k2 << " draw " << draw;
      // The report's sources: k1 comes from the lines.
      const ParameterEstimate& k1_estimate = fit.parameters[3];
      ASSERT_EQ(k1_estimate.name, "k1");
      if (k1_estimate.determined) {
        ASSERT_FALSE(k1_estimate.share.empty());
        EXPECT_EQ(k1_estimate.share.front().first, "lines");
        EXPECT_GT(k1_estimate.share.front().second, 0.5);
      }
      if (k1 != 0) {
        EXPECT_TRUE(k1_estimate.determined) << "k1 " << k1 << " draw " << draw;
      }
    }
    PrintFieldStats("1 pose + lines", k1, k2, rms, worst);
  }
}

// The prediction is honest: from a single image, WorldSigmaAt at -5, 0 and +5 m agrees with the
// RMS of the measured error over many noise draws within a factor of 2 when the model is right
// (k1 = 0, or k1 found). Where k1 is not found the 1-sigma cannot see it; the bound
// (hypot(2 sigma, UndeterminedErrorAt)) then covers the measured error in most draws (measured:
// 100 % at k1 = -0.03, 90 % at -0.1, which lies just beyond the minimum detectable k1).
TEST(FieldFit, OnePosePredictedErrorMatchesTheMeasuredError) {
  for (const double k1 : {0.0, -0.03, -0.1}) {
    const CameraModel truth = Truth(k1);
    const double xs[3] = {-5, 0, 5};
    double sum2[3] = {0, 0, 0};
    std::vector<double> predicted[3];
    int fitted = 0, unfitted = 0, covered = 0;
    const int draws = 200;
    for (int draw = 0; draw < draws; ++draw) {
      const FieldFit fit = FitField(PosesInput(truth, {FieldPoses(false).front()}, kCornerNoisePx, 1000 + draw), FieldFitOptions(), "test");
      const bool found = fit.distortion != DistortionModel::kNone;
      (found ? fitted : unfitted) += 1;
      for (int i = 0; i < 3; ++i) {
        const Eigen::Vector2d pixel = truth.Project({xs[i], 0.5, 0});
        const double error = (fit.calibration.ToWorld(pixel) - Eigen::Vector2d(xs[i], 0.5)).norm();
        if (found || k1 == 0) {
          sum2[i] += error * error;
          predicted[i].push_back(fit.WorldSigmaAt(pixel));
        } else {
          covered += error <= std::hypot(2 * fit.WorldSigmaAt(pixel), fit.UndeterminedErrorAt(pixel));
        }
      }
    }
    std::printf("1 pose, k1 %+.2f: k1 found in %d of %d draws\n", k1, fitted, draws);
    if (unfitted > 0 && k1 != 0) {
      std::printf("  k1 not found: the bound covers the error in %.0f %% of the draws' points\n", 100.0 * covered / (3 * unfitted));
      EXPECT_GE(covered, 0.8 * 3 * unfitted) << "k1 " << k1;
    }
    if (predicted[0].size() < 20) continue;
    for (int i = 0; i < 3; ++i) {
      // The RMS error a draw's 1-sigma predicts is the root mean square of the sigmas (a draw
      // with a chance k1 predicts, and makes, a larger error than the median draw).
      double sigma2 = 0;
      for (double sigma : predicted[i]) sigma2 += sigma * sigma;
      const double measured = std::sqrt(sum2[i] / predicted[i].size()) * 1000;
      const double expected = std::sqrt(sigma2 / predicted[i].size()) * 1000, median = Quantile(predicted[i], 0.5) * 1000;
      std::printf("  X %+.0f m: measured RMS %.2f mm, predicted RMS %.2f mm (ratio %.2f; 1-sigma median %.2f mm)\n", xs[i],
                  measured, expected, expected / measured, median);
      EXPECT_GT(expected, measured / 2) << "k1 " << k1 << " X " << xs[i];
      EXPECT_LT(expected, measured * 2) << "k1 " << k1 << " X " << xs[i];
    }
  }
}

// The study's own check: with tilted poses the focal length (and so the camera distance) is
// measured, and the athlete 0.5 m in front of the frame's plane is mapped by the camera; the
// camera here stands 12 m away (f 630 px), not the assumed 10 m.
TEST(FieldFit, TiltedPosesMeasureTheCameraAndMapThePlaneOffset) {
  CameraModel truth = CameraModel::LookingAlongMinusZ(630, 630, 640, 480, {-1.0, 1.0, 12.0});
  std::vector<double> worst_pct, distance_error;
  for (const double k1 : {-0.05, 0.0}) {
    truth.k1 = k1;
    for (int draw = 0; draw < kDraws; ++draw) {
      FieldFitOptions options;
      options.plane_offset = 0.5;
      const FieldFit fit = FitField(PosesInput(truth, FieldPoses(true), kCornerNoisePx, 400 + draw), options, "test");
      EXPECT_TRUE(fit.focal_determined);
      ASSERT_TRUE(fit.calibration.camera().has_value());
      double worst = 0;
      for (double x = -5; x <= 5.001; x += 0.5)
        for (double y = -2; y <= 2.501; y += 0.5) {
          const double distance = Eigen::Vector2d(x, y).norm();
          if (distance < 1) continue;
          const Eigen::Vector2d pixel = truth.Project({x, y, 0.5});
          worst = std::max(worst, (fit.calibration.ToWorld(pixel) - Eigen::Vector2d(x, y)).norm() / distance * 100);
        }
      worst_pct.push_back(worst);
      distance_error.push_back(std::abs(fit.parameters[5].value - 12.0));
      EXPECT_LT(worst, 0.3) << "k1 " << k1 << " draw " << draw;
    }
  }
  PrintStats("tilted poses, 0.5 m off the plane: worst error (% of distance)", worst_pct);
  PrintStats("tilted poses: camera distance error (m, truth 12 m)", distance_error);
}

bool HasWarning(const FieldFit& fit, const std::string& text) {
  for (const auto& w : fit.warnings)
    if (w.find(text) != std::string::npos) return true;
  return false;
}

// Degenerate inputs: the documented fallback and a warning.
TEST(FieldFit, OnePoseOnlyFallsBackToTheSingleImageCalibration) {
  const CameraModel truth = Truth(-0.03);
  const FieldFit fit = FitField(PosesInput(truth, {FieldPoses(false).front()}, kCornerNoisePx, 7), FieldFitOptions(), "test");
  EXPECT_TRUE(HasWarning(fit, "one pose of the frame only")) << ::testing::PrintToString(fit.warnings);
  EXPECT_TRUE(HasWarning(fit, "focal length is not determined"));
  EXPECT_FALSE(fit.focal_determined);
  EXPECT_FALSE(fit.calibration.camera().has_value());  // no camera distance: the plane mapping only
  EXPECT_NEAR(fit.parameters[0].value, 525, 5);        // f for the assumed 10 m
  // Near the frame the mapping is right.
  const Eigen::Vector2d pixel = truth.Project({0, 1, 0});
  EXPECT_LT((fit.calibration.ToWorld(pixel) - Eigen::Vector2d(0, 1)).norm(), 0.005);
}

TEST(FieldFit, PosesAtOnePlaceAreWarned) {
  const CameraModel truth = Truth(-0.05);
  std::vector<PoseSpec> specs = {{{-1.0, 0.0}}, {{-1.1, 0.05}, 0.1, 3, 2, 1}, {{-0.9, -0.05}, -0.1, -2, 1, -2}, {{-1.0, 0.1}, 0.05, 1, -3, 0}};
  const FieldFit fit = FitField(PosesInput(truth, specs, kCornerNoisePx, 8), FieldFitOptions(), "test");
  EXPECT_TRUE(HasWarning(fit, "poses all stand at one place")) << ::testing::PrintToString(fit.warnings);
}

TEST(FieldFit, LinesThroughTheCentreAreWarnedAndDoNotDetermineK1) {
  const CameraModel truth = Truth(0);
  FieldFitInput input = PosesInput(truth, {FieldPoses(false).front()}, kCornerNoisePx, 9);
  std::mt19937 rng(10);
  std::normal_distribution<double> noise(0, 0.2);
  const Eigen::Vector2d centre(319.5, 239.5);
  for (int l = 0; l < 3; ++l) {
    PixelPolyline line;
    line.label = "radial " + std::to_string(l);
    line.source = "test";
    const Eigen::Vector2d direction(std::cos(l * 1.0), std::sin(l * 1.0));
    for (int i = -20; i <= 20; ++i) line.pixels.push_back(centre + direction * (i * 10.0) + Eigen::Vector2d(noise(rng), noise(rng)));
    input.lines.push_back(line);
  }
  const FieldFit fit = FitField(input, FieldFitOptions(), "test");
  EXPECT_TRUE(HasWarning(fit, "line 'radial 0' (test) does not show the distortion")) << ::testing::PrintToString(fit.warnings);
  if (fit.parameters[3].determined)
    for (const auto& [source, share] : fit.parameters[3].share)
      if (source == "lines") {
        EXPECT_LT(share, 0.1);
      }
}

TEST(FieldFit, InputsThatCannotPlaceTheWorldAreRefused) {
  const CameraModel truth = Truth(0);
  FieldFitInput input = PosesInput(truth, FieldPoses(false), kCornerNoisePx, 11);
  FieldFitInput unplaced = input;
  unplaced.poses.erase(unplaced.poses.begin());
  EXPECT_THROW(FitField(unplaced, FieldFitOptions(), "test"), InputError);
  FieldFitInput short_line = input;
  short_line.lines.push_back({"stub", "lines.csv:3", {{10, 10}, {20, 20}}});
  try {
    FitField(short_line, FieldFitOptions(), "test");
    FAIL() << "accepted";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("stub"), std::string::npos) << e.what();
  }
}

// A clip with the frame stopped at 10 places: the speed of the fit.
TEST(FieldFit, TenPosesFitQuickly) {
  const CameraModel truth = Truth(-0.05);
  std::vector<PoseSpec> specs = FieldPoses(true);
  for (int i = 0; i < 5; ++i) specs.push_back({{-6.0 + 2.2 * i, 1.5 - 0.8 * i}, 0.1 * (i % 3 - 1), 10.0 * (i % 2 ? 1 : -1), 5.0 * i - 10, static_cast<double>(i)});
  const FieldFitInput input = PosesInput(truth, specs, kCornerNoisePx, 12);
  const auto start = std::chrono::steady_clock::now();
  const int runs = 3;
  FieldFit fit;
  for (int i = 0; i < runs; ++i) fit = FitField(input, FieldFitOptions(), "test");
  const double ms = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count() / runs;
  std::printf("FitField, 10 poses (160 corners): %.1f ms\n", ms);
  const FieldError e = MeasureField(fit, truth, 0);
  EXPECT_LE(e.max_mm, 25);
  EXPECT_LT(ms, 5000);
}

}  // namespace
}  // namespace skjump

namespace skjump {
namespace {

// Degenerate inputs Ceres' covariance cannot invert (one tag per pose, no noise, the centre forced
// free and k1k2) are judged by the fit itself: no covariance, our warning, and nothing printed
// by Ceres on stderr.
TEST(FieldFit, RankDeficientInputsAreReportedNotPrinted) {
  const CameraModel truth = Truth(-0.03);
  FieldFitOptions options;
  options.centre = CentreMode::kFree;
  options.distortion = DistortionModel::kK1K2;
  FieldFitInput input = PosesInput(truth, FieldPoses(false), 0, 7);
  for (auto& pose : input.poses) pose.corners.resize(4);  // one tag per pose, no noise
  ::testing::internal::CaptureStderr();
  const FieldFit fit = FitField(input, options, "test");
  const std::string printed = ::testing::internal::GetCapturedStderr();
  EXPECT_EQ(printed.find("rank"), std::string::npos) << printed;
  EXPECT_TRUE(printed.empty()) << printed;
  EXPECT_FALSE(fit.has_covariance);
  EXPECT_TRUE(HasWarning(fit, "cannot determine every fitted parameter")) << ::testing::PrintToString(fit.warnings);
  EXPECT_TRUE(std::isnan(fit.WorldSigmaAt({320, 240})));
}

}  // namespace
}  // namespace skjump
