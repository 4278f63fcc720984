#include "calib/plane_fit.h"

#include <Eigen/LU>
#include <gtest/gtest.h>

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

}  // namespace
}  // namespace skjump
