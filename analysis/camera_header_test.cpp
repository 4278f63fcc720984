#include "analysis/camera_header.h"

#include <gtest/gtest.h>

namespace skjump {
namespace {

VideoInfo MrawInfo() {
  VideoInfo info;
  info.format = "mraw";
  info.header = "/x/video.cih";
  info.container_fps = 500;
  info.bit_depth = 12;
  info.start_frame = -10;
  info.from_header = {"fps", "bit_depth", "size", "frames", "start_frame"};
  return info;
}

TEST(CameraHeader, FpsAndTriggerLatencyComeFromTheHeaderWhenTrialJsonIsSilent) {
  Trial trial;
  const auto use = ApplyCameraHeader(trial, MrawInfo(), {});
  ASSERT_TRUE(use);
  EXPECT_DOUBLE_EQ(trial.fps, 500);
  EXPECT_DOUBLE_EQ(trial.trigger_latency, -10 / 500.0);  // frame 0 is 10 frames before the trigger
  EXPECT_EQ(use->taken, (std::vector<std::string>{"fps", "trigger_latency"}));
  EXPECT_TRUE(use->warnings.empty());
  const Json j = CameraHeaderJson(*use);
  EXPECT_EQ(j.at("trigger_frame"), 10);
  EXPECT_EQ(j.at("header"), "video.cih");
  EXPECT_NE(CameraHeaderLine(*use).find("500 fps (used), trigger at frame 10"), std::string::npos);
}

TEST(CameraHeader, TrialJsonWinsAndADisagreementIsAWarning) {
  Trial trial;
  trial.raw = {{"fps", 480}, {"trigger_latency", 0.0}};
  trial.fps = 480;
  const auto use = ApplyCameraHeader(trial, MrawInfo(), {{3, "dropped", "1 image(s) missing"}});
  EXPECT_DOUBLE_EQ(trial.fps, 480);
  EXPECT_DOUBLE_EQ(trial.trigger_latency, 0);
  EXPECT_TRUE(use->taken.empty());
  ASSERT_EQ(use->warnings.size(), 3u);
  EXPECT_NE(use->warnings[0].find("overrides the 500 fps"), std::string::npos);
  EXPECT_NE(use->warnings[2].find("missing"), std::string::npos);
}

TEST(CameraHeader, ContainersAreLeftAlone) {
  Trial trial;
  VideoInfo info;
  EXPECT_FALSE(ApplyCameraHeader(trial, info, {}));
  trial.video = "clip.mp4";
  EXPECT_DOUBLE_EQ(TrialVideoFpsOverride(trial), 240);  // as before: trial.json's default
  trial.video = "clip.mraw";
  EXPECT_DOUBLE_EQ(TrialVideoFpsOverride(trial), 0);    // the header's
}

}  // namespace
}  // namespace skjump
