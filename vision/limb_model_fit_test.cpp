#include "vision/limb_model_fit.h"

#include <cmath>
#include <vector>

#include <gtest/gtest.h>

#include "core/landmarks.h"
#include "vision/background_model.h"
#include "vision/limb_model.h"
#include "vision/test_scene.h"

namespace skjump {
namespace {

// The limbs-only scene (no markers), its empty scene from frames spread over the clip, and
// the model cut from frame `seed`.
struct Scene {
  testing::SceneOptions options;
  std::vector<cv::Mat> frames;
  cv::Mat background;
  LimbModel model;
  bool built = false;
};

Scene MakeScene(testing::SceneOptions options, int count, int seed) {
  Scene scene{options, {}, {}, {}, false};
  for (int n = 0; n < count; ++n) scene.frames.push_back(testing::SceneFrame(options, n));
  std::vector<cv::Mat> samples;
  for (int f : BackgroundSampleFrames(0, count - 1)) samples.push_back(scene.frames[f]);
  scene.background = MedianBackgroundColour(samples);
  const auto pose = testing::ScenePose(options, seed);
  const auto built = BuildLimbModel(scene.frames[seed], scene.background, pose);
  scene.built = built.has_value();
  if (built) scene.model = *built;
  return scene;
}

testing::SceneOptions LimbsOnly() {
  testing::SceneOptions options;
  options.markers = false;
  return options;
}

TEST(LimbModel, SeedPoseGivesTheSeedsAndRedrawsTheSeedFrame) {
  const Scene scene = MakeScene(LimbsOnly(), 40, 10);
  ASSERT_TRUE(scene.built);
  const auto seeds = testing::ScenePose(scene.options, 10);
  const LimbLandmarks landmarks = scene.model.Landmarks(scene.model.seed_pose);
  for (int k = 0; k < 7; ++k) EXPECT_LT((landmarks[k] - seeds[k]).norm(), 1e-9) << k;
  // Laid over the empty scene, the model looks like the frame it was cut from.
  const cv::Rect region = scene.model.Extent(scene.model.seed_pose, 4, scene.frames[10].size());
  const cv::Mat drawn = RenderLimbs(scene.model, scene.model.seed_pose, scene.background, region);
  cv::Mat seen;
  scene.frames[10](region).convertTo(seen, CV_32FC3);
  cv::Mat diff;
  cv::absdiff(drawn, seen, diff);
  const cv::Scalar mean = cv::mean(diff);
  EXPECT_LT((mean[0] + mean[1] + mean[2]) / 3, 2.5);  // about the sensor noise
}

TEST(LimbModel, DerivativesMatchDifferencesOfTheDrawing) {
  const Scene scene = MakeScene(LimbsOnly(), 40, 10);
  ASSERT_TRUE(scene.built);
  LimbPose pose = scene.model.seed_pose;
  pose.hip += Eigen::Vector2d(0.3, -0.2);
  for (double& a : pose.angle) a += 0.02;
  const cv::Rect region = scene.model.Extent(pose, 4, scene.frames[10].size());
  // Smooth looks (as on the fit's levels), so that differences measure the derivative.
  const LimbModel smooth = BlurredLimbModel(scene.model, 1.0);
  std::vector<LimbPixelJacobian> jacobian;
  RenderLimbs(smooth, pose, scene.background, region, &jacobian);
  for (int j = 0; j < LimbPose::kParameters; ++j) {
    const double h = j < 2 ? 1e-2 : 2e-4;
    auto v = pose.Vector();
    v(j) += h;
    const cv::Mat plus = RenderLimbs(smooth, LimbPose::FromVector(v), scene.background, region);
    v(j) -= 2 * h;
    const cv::Mat minus = RenderLimbs(smooth, LimbPose::FromVector(v), scene.background, region);
    double error = 0, size = 0;
    for (int y = 0; y < region.height; ++y)
      for (int x = 0; x < region.width; ++x)
        for (int c = 0; c < 3; ++c) {
          const double numeric = (plus.at<cv::Vec3f>(y, x)[c] - minus.at<cv::Vec3f>(y, x)[c]) / (2 * h);
          const double analytic = jacobian[y * region.width + x](c, j);
          error += (numeric - analytic) * (numeric - analytic);
          size += numeric * numeric;
        }
    EXPECT_LT(std::sqrt(error / size), 0.05) << "parameter " << j;
  }
}

TEST(LimbModelFit, FindsThePoseFromAnOffStart) {
  const Scene scene = MakeScene(LimbsOnly(), 40, 10);
  ASSERT_TRUE(scene.built);
  const LimbFitter fitter(scene.model, scene.background);
  const int frame = 14;  // four frames on: 20 px of travel, the leg extended and the trunk turned
  LimbPose start = scene.model.seed_pose;
  start.hip += Eigen::Vector2d(20 + 1.5, -3.2 - 1.0);
  const LimbFit fit = fitter.Fit(scene.frames[frame], start, start);
  const auto truth = testing::ScenePose(scene.options, frame);
  for (int k = 0; k < 7; ++k) {
    EXPECT_LT((fit.landmarks[k] - truth[k]).norm(), 0.5) << k;
    EXPECT_GE(fit.quality[k], kFlaggedQuality) << k;
  }
}

TEST(LimbModelFit, TracksAClipAndFlagsTheFeetBehindTheBarrier) {
  // Seeded clear of the barrier; then the feet and the ski pass behind it, the knee stays in view.
  testing::SceneOptions options = LimbsOnly();
  options.rise = 0;
  options.barrier = true;
  const auto start = testing::ScenePose(options, 0);
  options.barrier_top = start[3].y() - 12;
  options.barrier_start_u = start[3].x() + 100;  // the ski tip (93 px ahead) in view at first
  options.barrier_end_u = start[3].x() + 400;    // beyond the clip
  const int count = 40;
  const Scene scene = MakeScene(options, count, 0);
  std::vector<std::string> names(kLandmarkNames.begin(), kLandmarkNames.end());
  std::vector<int> rows;
  for (int f = 0; f < count; ++f) rows.push_back(f);
  LandmarkSeries series = LandmarkSeries::Empty(names, rows, LandmarkUnit::kPixels);
  const FrameSource source = [&scene](int n) -> const cv::Mat& { return scene.frames.at(n); };
  ASSERT_TRUE(
      TrackWithLimbModel(source, 0, count - 1, 0, TrackDirection::kForward, {0, 1, 2, 3, 4, 5, 6}, start, series));
  int hidden = 0;
  for (int f = 1; f < count; ++f) {
    const auto truth = testing::ScenePose(options, f);
    // Shoulder, hip, knee: in view throughout, and where trusted, right. (The scene's head
    // keeps its offset from the shoulder while the trunk turns, which the rigid model does not
    // expect: the shoulder may be flagged late in the clip.)
    for (int k : {0, 1, 2}) {
      if (k > 0) {
        EXPECT_GE(series.quality[k][f], kFlaggedQuality) << k << " frame " << f;
      }
      if (series.quality[k][f] >= kFlaggedQuality) {
        EXPECT_LT((series.points[k][f] - truth[k]).norm(), 1.0) << k << " frame " << f;
      }
    }
    if (truth[3].x() > options.barrier_start_u + 1) {  // the ankle behind the barrier
      ++hidden;
      EXPECT_LT(series.quality[3][f], kFlaggedQuality) << "frame " << f;
      // Still placed where the chain from the seen knee puts it (what the take-off's ankle
      // crossing needs when the barrier ends at the edge).
      ASSERT_TRUE(series.points[3][f].allFinite()) << "frame " << f;
      EXPECT_LT((series.points[3][f] - truth[3]).norm(), 3.0) << "frame " << f;
    }
  }
  EXPECT_GT(hidden, 10);
}

TEST(LimbModelFit, AFitLeftOnTheEmptySceneIsMissingNotKept) {
  // The athlete vanishes after frame 19 (the frames show the empty scene): the model would sit
  // on the background where the athlete was last seen; those frames must have no coordinates.
  const int count = 30, gone = 20;
  Scene scene = MakeScene(LimbsOnly(), count, 0);
  for (int f = gone; f < count; ++f) scene.frames[f] = scene.background.clone();
  std::vector<std::string> names(kLandmarkNames.begin(), kLandmarkNames.end());
  std::vector<int> rows;
  for (int f = 0; f < count; ++f) rows.push_back(f);
  LandmarkSeries series = LandmarkSeries::Empty(names, rows, LandmarkUnit::kPixels);
  const FrameSource source = [&scene](int n) -> const cv::Mat& { return scene.frames.at(n); };
  ASSERT_TRUE(TrackWithLimbModel(source, 0, count - 1, 0, TrackDirection::kForward, {0, 1, 2, 3, 4, 5, 6},
                                 testing::ScenePose(scene.options, 0), series));
  for (int f = 1; f < gone; ++f) {
    EXPECT_GE(series.quality[1][f], kFlaggedQuality) << "hip, frame " << f;
    EXPECT_LT((series.points[1][f] - testing::ScenePose(scene.options, f)[1]).norm(), 1.0) << "hip, frame " << f;
  }
  for (int f = gone; f < count; ++f)
    for (int k = 0; k < 7; ++k) {
      EXPECT_FALSE(series.points[k][f].allFinite()) << k << " frame " << f;
      EXPECT_EQ(series.quality[k][f], 0) << k << " frame " << f;
    }
}

}  // namespace
}  // namespace skjump
