#include "vision/limb_seeds.h"

#include <cmath>
#include <random>
#include <vector>

#include <gtest/gtest.h>

#include "core/landmarks.h"
#include "vision/background_model.h"
#include "vision/limb_model_fit.h"
#include "vision/test_scene.h"

namespace skjump {
namespace {

testing::SceneOptions LimbsOnly() {
  testing::SceneOptions options;
  options.markers = false;
  return options;
}

std::vector<cv::Mat> Frames(const testing::SceneOptions& options, int count) {
  std::vector<cv::Mat> frames;
  for (int n = 0; n < count; ++n) frames.push_back(testing::SceneFrame(options, n));
  return frames;
}

cv::Mat EmptyScene(const std::vector<cv::Mat>& frames) {
  std::vector<cv::Mat> samples;
  for (int f : BackgroundSampleFrames(0, int(frames.size()) - 1)) samples.push_back(frames[f]);
  return MedianBackgroundColour(samples);
}

// Each seed moved by up to `radius` px in a random direction (uniform over the disc).
LimbLandmarks Perturbed(const LimbLandmarks& truth, double radius, std::mt19937& rng) {
  std::uniform_real_distribution<double> unit(0, 1);
  LimbLandmarks out = truth;
  for (auto& p : out) {
    const double r = radius * std::sqrt(unit(rng)), phi = 2 * M_PI * unit(rng);
    p += r * Eigen::Vector2d(std::cos(phi), std::sin(phi));
  }
  return out;
}

// Distance of p from the line through a and b.
double OffLine(const Eigen::Vector2d& p, const Eigen::Vector2d& a, const Eigen::Vector2d& b) {
  const Eigen::Vector2d u = (b - a).normalized();
  return std::abs((p - a).x() * u.y() - (p - a).y() * u.x());
}

double AngleDeg(const Eigen::Vector2d& a, const Eigen::Vector2d& vertex, const Eigen::Vector2d& b) {
  const Eigen::Vector2d u = a - vertex, v = b - vertex;
  return std::atan2(std::abs(u.x() * v.y() - u.y() * v.x()), u.dot(v)) * 180 / M_PI;
}

TEST(LimbSeeds, SeedsThreePixelsOffMoveOntoTheLimbs) {
  const auto options = LimbsOnly();
  const auto frames = Frames(options, 40);
  const cv::Mat background = EmptyScene(frames);
  const int seed_frame = 10;
  const auto truth = testing::ScenePose(options, seed_frame);
  std::mt19937 rng(11);
  for (int draw = 0; draw < 10; ++draw) {
    const LimbLandmarks seeds = Perturbed(truth, 3, rng);
    const RefinedSeeds refined = RefineLimbSeeds(frames[seed_frame], background, seeds);
    // Hip and knee: where the limbs' centre lines cross.
    for (int k : {1, 2}) {
      EXPECT_TRUE(refined.measured[k]) << k << " draw " << draw;
      EXPECT_LT((refined.points[k] - truth[k]).norm(), 0.6) << k << " draw " << draw;
    }
    // Shoulder and ankle: on the trunk's and shank's centre lines (along them the seed stays).
    EXPECT_LT(OffLine(refined.points[0], truth[1], truth[0]), 0.5) << "draw " << draw;
    EXPECT_LT(OffLine(refined.points[3], truth[2], truth[3]), 0.5) << "draw " << draw;
    // The ski's ends.
    for (int k : {5, 6}) EXPECT_LT((refined.points[k] - truth[k]).norm(), 0.7) << k << " draw " << draw;
    // So the knee angle is that of the truth, not of the seeds.
    EXPECT_NEAR(AngleDeg(refined.points[1], refined.points[2], refined.points[3]),
                AngleDeg(truth[1], truth[2], truth[3]), 1.0)
        << "draw " << draw;
  }
}

TEST(LimbSeeds, SeedsOnTheTruthStay) {
  const auto options = LimbsOnly();
  const auto frames = Frames(options, 40);
  const auto truth = testing::ScenePose(options, 10);
  const RefinedSeeds refined = RefineLimbSeeds(frames[10], EmptyScene(frames), truth);
  for (int k : {0, 1, 2, 3, 5, 6}) EXPECT_LT((refined.points[k] - truth[k]).norm(), 0.5) << k;
  EXPECT_LT((refined.points[4] - truth[4]).norm(), 1e-9);  // the toe is kept
}

TEST(LimbSeeds, TrackingFromPerturbedSeedsGivesThePostureOfExactSeeds) {
  // The model is cut around the seeds: without the refinement their error stays in every frame.
  const auto options = LimbsOnly();
  const int count = 30;
  const auto frames = Frames(options, count);
  std::vector<std::string> names(kLandmarkNames.begin(), kLandmarkNames.end());
  std::vector<int> rows;
  for (int f = 0; f < count; ++f) rows.push_back(f);
  const FrameSource source = [&frames](int n) -> const cv::Mat& { return frames.at(n); };
  auto track = [&](const LimbLandmarks& seeds) {
    LandmarkSeries series = LandmarkSeries::Empty(names, rows, LandmarkUnit::kPixels);
    EXPECT_TRUE(TrackWithLimbModel(source, 0, count - 1, 0, TrackDirection::kForward, {0, 1, 2, 3, 4, 5, 6}, seeds,
                                   series));
    return series;
  };
  const LandmarkSeries exact = track(testing::ScenePose(options, 0));
  std::mt19937 rng(5);
  for (int draw = 0; draw < 3; ++draw) {
    const LandmarkSeries moved = track(Perturbed(testing::ScenePose(options, 0), 3, rng));
    for (int f : {10, 20, 29}) {
      for (int k : {0, 1, 2}) EXPECT_LT(OffLine(moved.points[k][f], exact.points[1][f], exact.points[0][f]) * (k == 0) +
                                            (moved.points[k][f] - exact.points[k][f]).norm() * (k != 0),
                                        1.0)
          << k << " frame " << f << " draw " << draw;
      // The knee angle and the trunk's direction, as the take-off angles use them.
      EXPECT_NEAR(AngleDeg(moved.points[1][f], moved.points[2][f], moved.points[3][f]),
                  AngleDeg(exact.points[1][f], exact.points[2][f], exact.points[3][f]), 1.5)
          << "frame " << f << " draw " << draw;
      EXPECT_NEAR(AngleDeg(moved.points[0][f], moved.points[1][f], moved.points[1][f] + Eigen::Vector2d(1, 0)),
                  AngleDeg(exact.points[0][f], exact.points[1][f], exact.points[1][f] + Eigen::Vector2d(1, 0)), 1.5)
          << "frame " << f << " draw " << draw;
    }
  }
}

}  // namespace
}  // namespace skjump
