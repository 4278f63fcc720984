#include "calib/tag_detection.h"

#include <gtest/gtest.h>

#include "calib/test_scene.h"

namespace skjump {
namespace {

using testing::FrameScene;
using testing::FrameSceneCorner;
using testing::RenderFrameScene;

double CornerRms(const FrameScene& scene, const std::vector<TagDetection>& tags, bool centres = false) {
  double sum = 0;
  int n = 0;
  for (const auto& tag : tags) {
    const int position = tag.id;  // scene ids 0..3 at positions 0..3
    for (int c = 0; c < 4; ++c) {
      const Eigen::Vector2d w = FrameSceneCorner(scene, position, c);
      const Eigen::Vector2d truth = scene.camera.Project({w.x(), w.y(), 0});
      sum += (tag.corners[c] - truth).squaredNorm();
      ++n;
    }
  }
  return std::sqrt(sum / std::max(n, 1));
}

TEST(TagDetection, FindsTheFourFrameTagsWithSubPixelCorners) {
  FrameScene scene = testing::SceneWith(testing::StudyCamera());
  const cv::Mat image = RenderFrameScene(scene);
  TagDetector detector;
  const auto tags = detector.Detect(image);
  ASSERT_EQ(tags.size(), 4u);
  for (int i = 0; i < 4; ++i) {
    EXPECT_EQ(tags[i].id, i);
    EXPECT_TRUE(tags[i].refined);
    EXPECT_GT(tags[i].sharpness, 0.6);
  }
  const double rms = CornerRms(scene, tags);
  std::printf("refined corner rms %.4f px\n", rms);
  EXPECT_LT(rms, 0.05);
}

TEST(TagDetection, UnrefinedCornersUseSkjumpsPixelConvention) {
  FrameScene scene = testing::SceneWith(testing::StudyCamera());
  const cv::Mat image = RenderFrameScene(scene);
  TagDetectorOptions options;
  options.refine = false;
  TagDetector detector(options);
  const auto tags = detector.Detect(image);
  ASSERT_EQ(tags.size(), 4u);
  const double rms = CornerRms(scene, tags);
  std::printf("libapriltag corner rms %.4f px\n", rms);
  EXPECT_LT(rms, 0.5);
}

TEST(TagDetection, RefinementHoldsUnderNoiseTiltAndOffCentre) {
  FrameScene scene = testing::SceneWith(testing::StudyCamera());
  scene.origin = {-4.3, -0.6};
  scene.rotation_deg = 7;
  scene.noise_sigma = 3;
  scene.camera.R = Eigen::AngleAxisd(0.2, Eigen::Vector3d::UnitY()).toRotationMatrix() * scene.camera.R;
  scene.camera.t = -scene.camera.R * Eigen::Vector3d(-1.0, 1.0, 10.0);
  const cv::Mat image = RenderFrameScene(scene);
  TagDetector detector;
  const auto tags = detector.Detect(image);
  ASSERT_EQ(tags.size(), 4u);
  const double rms = CornerRms(scene, tags);
  std::printf("noisy tilted corner rms %.4f px\n", rms);
  EXPECT_LT(rms, 0.12);
}

TEST(TagDetection, BlurLowersTheSharpness) {
  FrameScene scene = testing::SceneWith(testing::StudyCamera());
  const auto sharp = TagDetector().Detect(RenderFrameScene(scene));
  scene.blur_sigma = 1.5;
  const auto blurred = TagDetector().Detect(RenderFrameScene(scene));
  ASSERT_EQ(sharp.size(), 4u);
  ASSERT_FALSE(blurred.empty());
  for (const auto& tag : blurred) {
    std::printf("tag %d sharpness %.3f sharp, %.3f blurred\n", tag.id, sharp[tag.id].sharpness, tag.sharpness);
    EXPECT_LT(tag.sharpness, 0.75 * sharp[tag.id].sharpness);
  }
}

TEST(TagDetection, AnOccludedTagIsNotReported) {
  FrameScene scene = testing::SceneWith(testing::StudyCamera());
  const Eigen::Vector2d w = FrameSceneCorner(scene, 2, -1);
  const Eigen::Vector2d p = scene.camera.Project({w.x(), w.y(), 0});
  scene.occluder = cv::Rect(static_cast<int>(p.x()) - 4, static_cast<int>(p.y()) - 20, 20, 40);
  const auto tags = TagDetector().Detect(RenderFrameScene(scene));
  for (const auto& tag : tags) EXPECT_NE(tag.id, 2);
}

}  // namespace
}  // namespace skjump
namespace skjump {
namespace {

TEST(TagDetection, CornersStaySubPixelUnderLensDistortion) {
  FrameScene scene = testing::SceneWith(testing::StudyCamera(-0.15));
  scene.origin = {-3.0, 0.2};
  const auto tags = TagDetector().Detect(RenderFrameScene(scene));
  ASSERT_EQ(tags.size(), 4u);
  const double rms = CornerRms(scene, tags);
  std::printf("distorted (k1 -0.15) corner rms %.4f px\n", rms);
  EXPECT_LT(rms, 0.03);
}

}  // namespace
}  // namespace skjump
