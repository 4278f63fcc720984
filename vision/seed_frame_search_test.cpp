#include "vision/seed_frame_search.h"

#include <gtest/gtest.h>
#include <opencv2/imgproc.hpp>

#include "vision/test_scene.h"

namespace skjump {
namespace {

using testing::SceneFrame;
using testing::SceneOptions;
using testing::ScenePose;

// The scene's athlete enters from the left: clip frame i shows scene frame i - kEntry, so the
// first ~30 frames show only part of the skis, or nothing.
constexpr int kEntry = 40;
constexpr int kFrames = 150;

// Many marker-like discs scattered over a frame: at the same places in every frame (a static
// scene, e.g. bright clouds) or elsewhere in each (moving clutter).
void AddClutter(cv::Mat& frame, int count, int shift) {
  for (int i = 0; i < count; ++i) {
    const cv::Point c(30 + (i * 97 + shift * 37) % 580, 30 + (i * 53 + shift * 11) % 420);
    cv::circle(frame, c, 5, cv::Scalar(15, 15, 15), cv::FILLED, cv::LINE_AA);
    cv::circle(frame, c, 3, cv::Scalar(250, 250, 250), cv::FILLED, cv::LINE_AA);
  }
}

struct Clip {
  SceneOptions scene;
  std::vector<cv::Mat> frames;
  FrameSource Source() const {
    return [this](int n) -> const cv::Mat& { return frames.at(n); };
  }
};

Clip MakeClip(bool markers, int clutter_from, int clutter_to, bool moving = true) {
  Clip clip;
  clip.scene.markers = markers;
  for (int i = 0; i < kFrames; ++i) {
    cv::Mat frame = SceneFrame(clip.scene, i - kEntry);
    if (i >= clutter_from && i <= clutter_to) AddClutter(frame, 30, moving ? i : 0);
    clip.frames.push_back(frame);
  }
  return clip;
}

TEST(FindSeedFrame, FindsAFrameWithTheSevenMarkersNamedRight) {
  const Clip clip = MakeClip(true, -1, -1);
  int calls = 0;
  const SeedFrameSearch search = FindSeedFrame(clip.Source(), kFrames, {}, [&calls](int, int) { ++calls; });
  ASSERT_TRUE(search.seeds) << search.problem;
  const AutoSeeds& seeds = *search.seeds;
  // Frame 0 shows no athlete; the chosen frame shows all seven, each seed on its own marker.
  const auto truth = ScenePose(clip.scene, seeds.frame - kEntry);
  ASSERT_EQ(seeds.points.size(), 7u);
  for (size_t i = 0; i < 7; ++i) EXPECT_LT((seeds.points[i] - truth[i]).norm(), 0.5) << seeds.names[i];
  EXPECT_EQ(seeds.names.front(), "shoulder");
  EXPECT_EQ(seeds.names.back(), "ski_tail");
  // Cheap: a few dozen frames of 150 (and a dozen for the static scene), reported as progress.
  EXPECT_LE(search.frames_examined, 45);
  EXPECT_LE(calls, 57);
  EXPECT_GE(calls, search.frames_examined);
}

TEST(FindSeedFrame, SkipsClutteredFrames) {
  // Frames 40-110 (where the athlete is best seen) carry 30 extra discs, elsewhere in each; the
  // seeds come from a clean frame outside them.
  const Clip clip = MakeClip(true, 40, 110);
  const SeedFrameSearch search = FindSeedFrame(clip.Source(), kFrames);
  ASSERT_TRUE(search.seeds) << search.problem;
  EXPECT_TRUE(search.seeds->frame < 40 || search.seeds->frame > 110) << search.seeds->frame;
  const auto truth = ScenePose(clip.scene, search.seeds->frame - kEntry);
  for (size_t i = 0; i < 7; ++i) EXPECT_LT((search.seeds->points[i] - truth[i]).norm(), 0.5) << i;
}

TEST(FindSeedFrame, SetsTheStaticSceneAside) {
  // 30 discs at the same places in every frame: the scene's, not the athlete's.
  const Clip clip = MakeClip(true, 0, kFrames - 1, false);
  const SeedFrameSearch search = FindSeedFrame(clip.Source(), kFrames);
  ASSERT_TRUE(search.seeds) << search.problem;
  const auto truth = ScenePose(clip.scene, search.seeds->frame - kEntry);
  for (size_t i = 0; i < 7; ++i) EXPECT_LT((search.seeds->points[i] - truth[i]).norm(), 0.5) << i;
  // Without setting them aside every frame would have 37 blobs and be refused as cluttered, as
  // moving clutter is (EveryFrameClutteredIsRefused); only discs the athlete covers in part stay.
  EXPECT_LT(search.seeds->blobs, 12);
}

TEST(FindSeedFrame, RestrictedToOneFrame) {
  const Clip clip = MakeClip(true, -1, -1);
  const SeedFrameSearch search = FindSeedFrame(clip.Source(), kFrames, {}, {}, 70, 70);
  ASSERT_TRUE(search.seeds) << search.problem;
  EXPECT_EQ(search.seeds->frame, 70);
  // Frame 0 alone: no athlete, and the reason says so.
  const SeedFrameSearch empty = FindSeedFrame(clip.Source(), kFrames, {}, {}, 0, 0);
  EXPECT_FALSE(empty.seeds);
  EXPECT_EQ(empty.frames_examined, 1);
  EXPECT_NE(empty.problem.find("the frame examined does not show"), std::string::npos) << empty.problem;
  EXPECT_NE(empty.problem.find("fewer than seven"), std::string::npos) << empty.problem;
}

TEST(FindSeedFrame, NoMarkersNoSeeds) {
  const Clip clip = MakeClip(false, -1, -1);
  const SeedFrameSearch search = FindSeedFrame(clip.Source(), kFrames);
  EXPECT_FALSE(search.seeds);
  EXPECT_NE(search.problem.find("none of the"), std::string::npos) << search.problem;
  // Every other frame was looked at before giving up (a seed frame needs three in a row).
  EXPECT_GE(search.frames_examined, kFrames / 2);
}

TEST(FindSeedFrame, EveryFrameClutteredIsRefused) {
  const Clip clip = MakeClip(true, 0, kFrames - 1);
  const SeedFrameSearch search = FindSeedFrame(clip.Source(), kFrames);
  EXPECT_FALSE(search.seeds);
  EXPECT_NE(search.problem.find("clutter"), std::string::npos) << search.problem;
}

}  // namespace
}  // namespace skjump
