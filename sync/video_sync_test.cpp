#include "sync/video_sync.h"

#include <cmath>

#include <gtest/gtest.h>

#include "core/error.h"

namespace skjump {
namespace {

TEST(VideoSync, FrameTimesFollowTheTriggerAndLatency) {
  const VideoClock clock{-0.51, 0.007, 240};
  EXPECT_NEAR(clock.FrameTime(0), -0.503, 1e-12);
  EXPECT_NEAR(clock.FrameTime(120.72), -0.503 + 120.72 / 240, 1e-12);
  EXPECT_NEAR(clock.FrameAt(clock.FrameTime(33.3)), 33.3, 1e-9);
}

TEST(VideoSync, AnUntoldLatencyIsFlaggedAndEstimated) {
  const double trigger = -0.5101, latency = 0.007, fps = 240;
  // The video's take-off (ankle X = 0) is the 0 m photocell instant, t = 0.
  const double takeoff_frame = (0.0 - trigger - latency) * fps;
  const SyncCheck told = CheckTakeoffSync(trigger, takeoff_frame, fps, latency);
  EXPECT_NEAR(told.disagreement_ms, 0, 1e-9);
  EXPECT_FALSE(told.flagged);
  const SyncCheck untold = CheckTakeoffSync(trigger, takeoff_frame, fps, 0.0);
  EXPECT_NEAR(untold.disagreement_ms, -7.0, 1e-9);
  EXPECT_NEAR(untold.disagreement_frames, -7.0 * 0.24, 1e-9);
  EXPECT_TRUE(untold.flagged);
  EXPECT_NEAR(untold.latency_estimate, 0.007, 1e-12);
  // Under one frame (4.17 ms) is not flagged.
  EXPECT_FALSE(CheckTakeoffSync(trigger, takeoff_frame, fps, 0.004).flagged);
}

TEST(VideoSync, SeveralCrossingsAreAveraged) {
  const VideoClock clock{-0.5, 0.0, 240};
  const std::vector<VideoCrossing> crossings = {{"pc0", 0.0, (0.5 - 0.006) * 240}, {"pc6", -0.25, (0.25 - 0.008) * 240}};
  const SyncCheck check = CheckSync(clock, crossings);
  ASSERT_EQ(check.crossings.size(), 2u);
  EXPECT_NEAR(check.crossings[1].latency_estimate, 0.008, 1e-12);
  EXPECT_NEAR(check.latency_estimate, 0.007, 1e-12);
  EXPECT_NEAR(check.latency_estimate_spread, 0.001, 1e-12);
  EXPECT_NEAR(check.disagreement_ms, -6.0, 1e-9);
}

TEST(VideoSync, BadArguments) {
  EXPECT_THROW(CheckTakeoffSync(-0.5, 100, 0, 0), UsageError);
  EXPECT_THROW(CheckSync(VideoClock{-0.5, 0, 240}, {}), UsageError);
}

}  // namespace
}  // namespace skjump
