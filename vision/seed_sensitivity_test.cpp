// The seed sensitivity: markers pull moved seeds back onto the same track; a track started from
// moved seeds on a scene without markers keeps part of the shift.
#include "vision/seed_sensitivity.h"

#include <cstdio>
#include <vector>

#include <gtest/gtest.h>

#include "core/landmarks.h"
#include "vision/test_scene.h"

namespace skjump {
namespace {

struct Clip {
  std::vector<cv::Mat> frames;
  FrameSource Source() const {
    return [this](int n) -> const cv::Mat& { return frames.at(n); };
  }
};

SeedSensitivity Measure(bool markers, double shift) {
  testing::SceneOptions scene;
  scene.markers = markers;
  Clip clip;
  const int count = 30, seed_frame = 12;
  for (int n = 0; n < count; ++n) clip.frames.push_back(testing::SceneFrame(scene, n));
  const std::vector<std::string> names(kLandmarkNames.begin(), kLandmarkNames.end());
  const auto pose = testing::ScenePose(scene, seed_frame);
  const std::vector<Eigen::Vector2d> seeds(pose.begin(), pose.end());
  const TrackerOptions options;
  const TrackResult base = TrackLandmarks(clip.Source(), count, seed_frame, names, seeds, options);
  SeedSensitivityOptions sensitivity;
  sensitivity.shift_px = shift;
  const SeedSensitivity result = MeasureSeedSensitivity(clip.Source(), count, seed_frame, names, seeds, options, base, sensitivity);
  for (const auto& p : result.points)
    std::printf("    markers %d, shift %.1f px: %-9s rms %.2f px, max %.2f px (%d samples)\n", markers, shift, p.name.c_str(),
                p.rms_px, p.max_px, p.samples);
  return result;
}

TEST(SeedSensitivity, MarkersPullMovedSeedsBackOntoTheTrack) {
  const SeedSensitivity s = Measure(true, 2.0);
  EXPECT_EQ(s.draws, 3);
  EXPECT_EQ(s.first_frame, 8);
  EXPECT_EQ(s.last_frame, 16);
  ASSERT_EQ(s.points.size(), 7u);
  for (const auto& p : s.points) {
    EXPECT_GT(p.samples, 0) << p.name;
    EXPECT_LT(p.rms_px, kSeedSensitivityWarnPx) << p.name;
  }
  // No shift, no movement: the measure is the tracker's own repeatability (deterministic).
  for (const auto& p : Measure(true, 0.0).points) EXPECT_LT(p.max_px, 1e-9) << p.name;
}

TEST(SeedSensitivity, WithoutMarkersTheShiftIsSeen) {
  const SeedSensitivity s = Measure(false, 2.0);
  double largest = 0;
  for (const auto& p : s.points) largest = std::max(largest, p.rms_px);
  // A uniform limb has nothing to pull a moved seed back: some landmark keeps most of the shift.
  EXPECT_GT(largest, kSeedSensitivityWarnPx);
  const Json json = SeedSensitivityJson(s);
  EXPECT_EQ(json["points"].size(), 7u);
  EXPECT_DOUBLE_EQ(json["shift_px"].get<double>(), 2.0);
}

}  // namespace
}  // namespace skjump
