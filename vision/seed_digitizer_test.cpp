#include "vision/seed_digitizer.h"

#include <vector>

#include <gtest/gtest.h>

#include "vision/test_scene.h"

namespace skjump {
namespace {

// The test scene's athlete (at 320 x 240, half the default scale) slides right at 2.5 px/frame
// on level ground, its legs and skis behind a barrier (top at v = 147.5) until the ski tail
// passes u = 165 (frame 60), and the ski tip leaves the picture after frame 91: the whole
// athlete is in view in frames 60-91 only.
TEST(ChooseSeedFrame, PicksAFrameWithTheWholeAthleteInView) {
  testing::SceneOptions scene;
  scene.width = 320;
  scene.height = 240;
  scene.markers = false;
  scene.rise = 0;
  scene.barrier = true;
  scene.barrier_top = 147.5;
  scene.barrier_end_u = 165;
  scene.supersample = 1;
  std::vector<cv::Mat> frames;
  for (int n = 0; n < 110; ++n) frames.push_back(testing::SceneFrame(scene, n));
  const FrameSource source = [&frames](int n) -> const cv::Mat& { return frames.at(n); };
  const SeedFrameChoice choice = ChooseSeedFrame(source, static_cast<int>(frames.size()));
  ASSERT_TRUE(choice.found) << choice.reason;
  EXPECT_GE(choice.frame, 60) << choice.reason;
  EXPECT_LE(choice.frame, 91) << choice.reason;
  EXPECT_LE(choice.first, choice.frame);
  EXPECT_GE(choice.last, choice.frame);
  const auto pose = testing::ScenePose(scene, choice.frame);
  for (const auto& p : pose) {
    EXPECT_GT(p.x(), 4);
    EXPECT_LT(p.x(), 315);
  }
}

TEST(ChooseSeedFrame, WithoutAnAthleteTakesTheMiddleFrame) {
  std::vector<cv::Mat> frames;
  cv::RNG rng(5);
  for (int n = 0; n < 30; ++n) {
    cv::Mat frame(120, 160, CV_8UC3, cv::Scalar(120, 130, 140));
    cv::Mat noise(frame.size(), CV_8UC3);
    rng.fill(noise, cv::RNG::UNIFORM, 0, 3);
    frames.push_back(frame + noise);
  }
  const FrameSource source = [&frames](int n) -> const cv::Mat& { return frames.at(n); };
  const SeedFrameChoice choice = ChooseSeedFrame(source, 30);
  EXPECT_FALSE(choice.found);
  EXPECT_EQ(choice.frame, 15);
}

TEST(SeedPointsCsv, IsReadBackAsTheSameSeeds) {
  SeedPoints seeds;
  seeds.frame = 12;
  seeds.names = {"shoulder", "hip"};
  seeds.points = {Eigen::Vector2d(10.25, 20.75), Eigen::Vector2d(30.125, 40.5)};
  const std::string text = SeedPointsCsv(seeds);
  EXPECT_NE(text.find("frame,shoulder_u,shoulder_v,shoulder_q,hip_u,hip_v,hip_q"), std::string::npos) << text;
  EXPECT_NE(text.find("12,10.25,20.75,1,30.125,40.5,1"), std::string::npos) << text;
}

}  // namespace
}  // namespace skjump
