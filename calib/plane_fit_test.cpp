#include "calib/plane_fit.h"

#include <cstdio>

#include <Eigen/LU>
#include <gtest/gtest.h>
#include <opencv2/core.hpp>

#include "calib/test_scene.h"
#include "core/error.h"

namespace skjump {
namespace {

Eigen::Vector2d Apply(const Eigen::Matrix3d& h, const Eigen::Vector2d& p) {
  const Eigen::Vector3d q = h * Eigen::Vector3d(p.x(), p.y(), 1.0);
  return q.head<2>() / q.z();
}

// An oblique view of the plane (perspective terms non-zero), so the test needs the full homography.
Eigen::Matrix3d TruthHomography() {
  Eigen::Matrix3d h;
  h << 52.0, 4.0, 320.0, -3.0, -50.0, 260.0, 0.004, 0.01, 1.0;
  return h;
}

PlaneFitOptions Options(DistortionModel model = DistortionModel::kNone) {
  PlaneFitOptions options;
  options.distortion = model;
  options.width = 640;
  options.height = 480;
  return options;
}

// Four points (the clicked frame corners) determine a homography exactly: accepted, and the
// whole plane maps like the truth.
TEST(PlaneFit, FourPointsWithoutDistortionAreAnExactHomography) {
  const Eigen::Matrix3d truth = TruthHomography();
  const std::vector<Eigen::Vector2d> plane = {{0, 0}, {2, 0}, {2, 2}, {0, 2}};
  std::vector<Eigen::Vector2d> pixels;
  for (const auto& p : plane) pixels.push_back(Apply(truth, p));
  const PlaneFit fit = FitPlaneMapping(plane, pixels, Options(), "test");
  for (const Eigen::Vector2d& w : {Eigen::Vector2d(1, 1), Eigen::Vector2d(-5, 0.5), Eigen::Vector2d(5, -1)})
    EXPECT_LT((Apply(fit.world_to_pixel, w) - Apply(truth, w)).norm(), 1e-6) << w.transpose();
  EXPECT_EQ(fit.sigma_px, 0);  // no degrees of freedom left
}

// Distortion needs points beyond the homography's eight parameters.
TEST(PlaneFit, FourPointsCannotFitDistortionToo) {
  const std::vector<Eigen::Vector2d> plane = {{0, 0}, {2, 0}, {2, 2}, {0, 2}};
  std::vector<Eigen::Vector2d> pixels;
  for (const auto& p : plane) pixels.push_back(Apply(TruthHomography(), p));
  try {
    FitPlaneMapping(plane, pixels, Options(DistortionModel::kK1), "test");
    FAIL() << "accepted";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("too few to fit distortion 'k1'"), std::string::npos) << e.what();
  }
}

TEST(PlaneFit, ThreePointsOrCollinearPointsAreRefused) {
  const Eigen::Matrix3d truth = TruthHomography();
  auto pixels_of = [&](const std::vector<Eigen::Vector2d>& plane) {
    std::vector<Eigen::Vector2d> pixels;
    for (const auto& p : plane) pixels.push_back(Apply(truth, p));
    return pixels;
  };
  const std::vector<Eigen::Vector2d> three = {{0, 0}, {2, 0}, {2, 2}};
  EXPECT_THROW(FitPlaneMapping(three, pixels_of(three), Options(), "test"), InputError);
  const std::vector<Eigen::Vector2d> collinear = {{0, 0}, {1, 0.5}, {2, 1}, {3, 1.5}, {4, 2}};
  EXPECT_THROW(FitPlaneMapping(collinear, pixels_of(collinear), Options(), "test"), InputError);
  // Three of four on one line: no unique homography.
  const std::vector<Eigen::Vector2d> three_on_a_line = {{0, 0}, {1, 0}, {2, 0}, {0, 2}};
  EXPECT_THROW(FitPlaneMapping(three_on_a_line, pixels_of(three_on_a_line), Options(), "test"), InputError);
}

// --distortion auto on control points of the study's camera (10 m from the plane, 640x480): the
// 16 tag corners of the 2 m frame standing 3 m before the edge, optionally with 7 points across
// the field (posts at s = 6 and 3 m, the edge, the landing slope), pixels with 0.05 px noise
// (twice the refined tag corners' error in a noisy rendered image, 0.028 px, tag_detection_test).
struct AutoScene {
  std::vector<Eigen::Vector2d> plane, pixels;
};

AutoScene AutoPoints(double k1, double k2, bool field_points, unsigned seed) {
  CameraModel camera = testing::StudyCamera(k1);
  camera.k2 = k2;
  testing::FrameScene scene = testing::SceneWith(camera);
  scene.origin = {-3.0, 0.2};
  AutoScene points;
  for (int position = 0; position < 4; ++position)
    for (int corner = 0; corner < 4; ++corner) points.plane.push_back(testing::FrameSceneCorner(scene, position, corner));
  if (field_points)
    for (const Eigen::Vector2d& w : {Eigen::Vector2d(-5.9, 1.09), Eigen::Vector2d(-5.9, 2.59), Eigen::Vector2d(-2.95, 0.55),
                                     Eigen::Vector2d(-2.95, 2.05), Eigen::Vector2d(0, 0), Eigen::Vector2d(4, -1.5), Eigen::Vector2d(4.5, 1.0)})
      points.plane.push_back(w);
  cv::RNG rng(seed);
  for (const auto& w : points.plane)
    points.pixels.push_back(camera.Project({w.x(), w.y(), 0}) + Eigen::Vector2d(rng.gaussian(0.05), rng.gaussian(0.05)));
  return points;
}

DistortionChoice ChooseFor(const AutoScene& points) { return ChooseDistortion(points.plane, points.pixels, Options(), "test"); }

TEST(ChooseDistortion, RealDistortionIsChosen) {
  // "Enough points": k1 -0.08 shows in the frame's 16 tag corners alone; k1 -0.03 bends them by
  // about the corner noise, so it needs points across the field: tags + the 7 field points are
  // enough. The tags-only rate of -0.03 is printed, not required.
  struct Case {
    double k1;
    bool field, required;
  };
  for (const Case& c : {Case{-0.08, false, true}, Case{-0.08, true, true}, Case{-0.03, true, true}, Case{-0.03, false, false}}) {
    int chosen = 0;
    double worst_p = 0;
    for (unsigned seed = 1; seed <= 10; ++seed) {
      const DistortionChoice d = ChooseFor(AutoPoints(c.k1, 0, c.field, seed));
      chosen += d.chosen != DistortionModel::kNone;
      worst_p = std::max(worst_p, d.p_k1);
      if (seed == 1)
        std::printf("k1 %.2f, %d points: |k1|/sigma %.1f, F %.1f, p %.2g, RMS %.3f -> %.3f px, k1 moves positions %.1f mm\n", c.k1,
                    d.points, d.significance(), d.f_k1, d.p_k1, d.rms_none_px, d.rms_k1_px, d.k1_field_difference_m * 1000);
    }
    std::printf("k1 %.2f with%s field points: k1 chosen in %d of 10 noise draws (largest p %.2g)\n", c.k1, c.field ? "" : "out", chosen,
                worst_p);
    if (c.required) {
      EXPECT_EQ(chosen, 10) << "k1 " << c.k1 << (c.field ? " with field points" : " tags only");
    }
  }
}

TEST(ChooseDistortion, DistortionFreePointsChooseNone) {
  for (bool field : {false, true}) {
    int false_positives = 0;
    double worst_change = 0, smallest_p = 1;
    for (unsigned seed = 1; seed <= 20; ++seed) {
      const DistortionChoice c = ChooseFor(AutoPoints(0, 0, field, 100 + seed));
      false_positives += c.chosen != DistortionModel::kNone;
      smallest_p = std::min(smallest_p, c.p_k1);
      if (c.chosen != DistortionModel::kNone) worst_change = std::max(worst_change, c.k1_field_difference_m);
    }
    std::printf("k1 0, %s: %d false positives in 20 noise draws (smallest p %.3g; alpha %g)\n",
                field ? "tags + field points" : "tag corners", false_positives, smallest_p, kDistortionAlpha);
    // alpha 0.001: 20 draws give a false positive with probability 2 %; one is tolerated.
    EXPECT_LE(false_positives, 1);
    EXPECT_LE(worst_change, 0.001);
  }
}

TEST(ChooseDistortion, LargeK2IsAddedToK1) {
  // Points over the whole image (a 9 x 7 grid of the field) see the r^4 term.
  CameraModel camera = testing::StudyCamera(-0.05);
  camera.k2 = 0.08;
  std::vector<Eigen::Vector2d> plane, pixels;
  cv::RNG rng(7);
  for (double x = -6.5; x <= 4.5; x += 1.375)
    for (double y = -3; y <= 5; y += 1.33) {
      plane.push_back({x, y});
      pixels.push_back(camera.Project({x, y, 0}) + Eigen::Vector2d(rng.gaussian(0.1), rng.gaussian(0.1)));
    }
  const DistortionChoice c = ChooseDistortion(plane, pixels, Options(), "test");
  std::printf("k1 -0.05, k2 0.08, %d points: p(k1) %.2g, p(k2) %.2g (F %.1f), RMS %.3f / %.3f / %.3f px, k2 moves positions %.1f mm -> %s\n",
              c.points, c.p_k1, c.p_k2, c.f_k2, c.rms_none_px, c.rms_k1_px, c.rms_k1k2_px, c.k1k2_field_difference_m * 1000,
              DistortionModelName(c.chosen));
  EXPECT_EQ(c.chosen, DistortionModel::kK1K2);
  // Without k2 the same points choose k1 alone.
  camera.k2 = 0;
  pixels.clear();
  for (const auto& w : plane) pixels.push_back(camera.Project({w.x(), w.y(), 0}) + Eigen::Vector2d(rng.gaussian(0.1), rng.gaussian(0.1)));
  const DistortionChoice k1_only = ChooseDistortion(plane, pixels, Options(), "test");
  std::printf("k1 -0.05, k2 0: p(k2) %.2g -> %s\n", k1_only.p_k2, DistortionModelName(k1_only.chosen));
  EXPECT_EQ(k1_only.chosen, DistortionModel::kK1);
}

TEST(ChooseDistortion, AutoIsNotAModelToFit) {
  const AutoScene points = AutoPoints(0, 0, false, 1);
  EXPECT_THROW(FitPlaneMapping(points.plane, points.pixels, Options(DistortionModel::kAuto), "test"), std::invalid_argument);
  EXPECT_EQ(ParseDistortionModel("auto"), DistortionModel::kAuto);
  EXPECT_THROW(ParseDistortionModel("bogus"), UsageError);
}

}  // namespace
}  // namespace skjump
