#include "vision/landmark_tracker.h"

#include <cmath>
#include <cstdio>
#include <vector>

#include <gtest/gtest.h>

#include "core/landmarks.h"
#include "vision/test_scene.h"

namespace skjump {
namespace {

struct Clip {
  testing::SceneOptions options;
  std::vector<cv::Mat> frames;
  FrameSource Source() const {
    return [this](int n) -> const cv::Mat& { return frames.at(n); };
  }
};

Clip MakeClip(const testing::SceneOptions& options, int count) {
  Clip clip{options, {}};
  for (int n = 0; n < count; ++n) clip.frames.push_back(testing::SceneFrame(options, n));
  return clip;
}

std::vector<std::string> Names() { return {kLandmarkNames.begin(), kLandmarkNames.end()}; }

std::vector<Eigen::Vector2d> Seeds(const testing::SceneOptions& options, int frame) {
  const auto pose = testing::ScenePose(options, frame);
  return {pose.begin(), pose.end()};
}

struct Errors {
  double rms = 0, max = 0;
  int flagged_visible = 0, count = 0;
};

Errors Compare(const TrackResult& result, const Clip& clip, const std::vector<int>& landmarks) {
  Errors e;
  double sum = 0;
  for (size_t r = 0; r < result.series.rows(); ++r) {
    const auto truth = testing::ScenePose(clip.options, result.series.frames[r]);
    for (int i : landmarks) {
      const Eigen::Vector2d p = result.series.points[i][r];
      if (!p.allFinite() || result.series.quality[i][r] < kFlaggedQuality) {
        ++e.flagged_visible;
        continue;
      }
      const double d = (p - truth[i]).norm();
      sum += d * d;
      e.max = std::max(e.max, d);
      ++e.count;
    }
  }
  e.rms = e.count ? std::sqrt(sum / e.count) : 1e9;
  std::printf("    rms %.3f px, max %.3f px over %d points, %d flagged or missing\n", e.rms, e.max, e.count,
              e.flagged_visible);
  return e;
}

TEST(LandmarkTracker, MarkersForwardAndBackwardSubPixel) {
  testing::SceneOptions options;
  const Clip clip = MakeClip(options, 60);
  const int seed_frame = 25;
  const TrackResult result = TrackLandmarks(clip.Source(), 60, seed_frame, Names(), Seeds(options, seed_frame), TrackerOptions{});
  EXPECT_TRUE(result.marked);
  const Errors e = Compare(result, clip, {0, 1, 2, 3, 4, 5, 6});
  EXPECT_EQ(e.flagged_visible, 0);
  EXPECT_LT(e.rms, 0.2);
  EXPECT_LT(e.max, 0.6);
  EXPECT_EQ(result.series.rows(), 60u);
}

TEST(LandmarkTracker, LargeViewFasterMotion) {
  testing::SceneOptions options;
  options.width = 1280;
  options.height = 1024;
  options.supersample = 2;
  const Clip clip = MakeClip(options, 30);
  const TrackResult result = TrackLandmarks(clip.Source(), 30, 0, Names(), Seeds(options, 0), TrackerOptions{});
  const Errors e = Compare(result, clip, {0, 1, 2, 3, 4, 5, 6});
  EXPECT_EQ(e.flagged_visible, 0);
  EXPECT_LT(e.rms, 0.3);
}

TEST(LandmarkTracker, WithoutMarkersLimbsOnly) {
  testing::SceneOptions options;
  options.markers = false;
  const Clip clip = MakeClip(options, 50);
  const TrackResult result = TrackLandmarks(clip.Source(), 50, 0, Names(), Seeds(options, 0), TrackerOptions{});
  EXPECT_FALSE(result.marked);
  const Errors e = Compare(result, clip, {0, 1, 2, 5, 6});
  EXPECT_LT(e.rms, 2.0);
}

TEST(LandmarkTracker, SeedFifteenPixelsOffIsLowQuality) {
  testing::SceneOptions options;
  const Clip clip = MakeClip(options, 30);
  auto seeds = Seeds(options, 0);
  seeds[2] += Eigen::Vector2d(12, -9);  // knee, 15 px off
  const TrackResult result = TrackLandmarks(clip.Source(), 30, 0, Names(), seeds, TrackerOptions{});
  ASSERT_EQ(result.points.size(), 7u);
  EXPECT_FALSE(result.points[2].seed_problem.empty());
  for (size_t r = 0; r < result.series.rows(); ++r) EXPECT_LT(result.series.quality[2][r], kFlaggedQuality);
  // The others are unaffected.
  const Errors e = Compare(result, clip, {0, 4, 5, 6});
  EXPECT_EQ(e.flagged_visible, 0);
}

TEST(LandmarkTracker, SeedOffBodyWithoutMarkersIsLowQuality) {
  testing::SceneOptions options;
  options.markers = false;
  const Clip clip = MakeClip(options, 30);
  auto seeds = Seeds(options, 0);
  seeds[0] += Eigen::Vector2d(15, 0);  // shoulder, 15 px off the body into the background
  const TrackResult result = TrackLandmarks(clip.Source(), 30, 0, Names(), seeds, TrackerOptions{});
  EXPECT_FALSE(result.points[0].seed_problem.empty());
  int flagged = 0;
  for (size_t r = 0; r < result.series.rows(); ++r)
    if (!(result.series.quality[0][r] >= kFlaggedQuality)) ++flagged;
  EXPECT_EQ(flagged, 30);
}

TEST(LandmarkTracker, PointBehindBarrierIsFlaggedWhileHidden) {
  testing::SceneOptions options;
  options.barrier = true;
  const auto start = testing::ScenePose(options, 0);
  options.barrier_top = start[3].y() - 12;     // hides the ankle marker at first
  options.barrier_end_u = start[3].x() + 40;   // ... until it passes the barrier's end
  const Clip clip = MakeClip(options, 40);
  const int seed_frame = 30;  // seeded where everything is visible, tracked backward
  TrackerOptions tracker;
  tracker.direction = TrackDirection::kBackward;
  const TrackResult result = TrackLandmarks(clip.Source(), 40, seed_frame, Names(), Seeds(options, seed_frame), tracker);
  int hidden = 0, hidden_flagged = 0, visible = 0, visible_ok = 0;
  for (int f = 0; f <= seed_frame; ++f) {
    const Eigen::Vector2d truth = testing::ScenePose(options, f)[3];
    const bool is_hidden = truth.x() + 1.7 * 2.7 < options.barrier_end_u;  // fully behind it
    const bool is_visible = truth.x() - 1.7 * 2.7 > options.barrier_end_u + 1;
    const double q = result.series.quality[3][f];
    const bool flagged = !(q >= kFlaggedQuality) || !result.series.points[3][f].allFinite();
    if (is_hidden) {
      ++hidden;
      hidden_flagged += flagged;
    }
    if (is_visible) {
      ++visible;
      visible_ok += !flagged && (result.series.points[3][f] - truth).norm() < 0.5;
    }
  }
  EXPECT_GT(hidden, 5);
  EXPECT_EQ(hidden_flagged, hidden);
  EXPECT_EQ(visible_ok, visible);
}

// The feet and skis pass behind a barrier and come out at its end: each is found again (on
// its marker, within the accuracy of the visible points) once its whole marker is in view,
// and is flagged or missing while hidden.
struct Reappearance {
  int hidden = 0, hidden_wrong_trusted = 0, visible = 0, visible_missing = 0;
  double max_error = 0;
};

constexpr double kVisibleAccuracyPx = 0.6;  // what a visible re-found marker must reach

Reappearance CheckReappearance(const TrackResult& result, const testing::SceneOptions& options, int landmark,
                               double margin) {
  Reappearance r;
  for (size_t row = 0; row < result.series.rows(); ++row) {
    const int f = result.series.frames[row];
    const Eigen::Vector2d truth = testing::ScenePose(options, f)[landmark];
    // Hidden when the barrier (covering pixel centres from start_u + 0.375 to end_u + 0.375 at
    // 4x supersampling) overlaps the marker's disc by more than a quarter pixel. synth's truth
    // is stricter (within disc radius + 1 px): the thin sliver between is not reliably seen
    // (measured: one frame of the toe with the barrier 0.17 px over its disc), and counts
    // either way here; visible when the barrier is a pixel beyond that margin.
    const double reach = margin - 1.25;
    const double left = options.barrier_start_u + 0.375, right = options.barrier_end_u + 0.375;
    const bool in_band = truth.y() + reach > options.barrier_top;
    const bool hidden = in_band && truth.x() + reach > left && truth.x() - reach < right;
    const bool visible = truth.y() + margin + 1 < options.barrier_top || truth.x() + margin + 1 < options.barrier_start_u ||
                         truth.x() - margin - 1 > options.barrier_end_u;
    const Eigen::Vector2d p = result.series.points[landmark][row];
    const bool flagged = !p.allFinite() || !(result.series.quality[landmark][row] >= kFlaggedQuality);
    if (hidden) {
      ++r.hidden;
      // A marker still matched on the part of its disc in view may stay trusted while it is as
      // accurate as a visible one (the quality reflects the real error); a trusted wrong point is
      // the defect.
      const double error = flagged ? 0 : (p - truth).norm();
      r.hidden_wrong_trusted += !flagged && error > kVisibleAccuracyPx;
      if (!flagged) std::printf("    hidden but unflagged: landmark %d frame %d at %.2f,%.2f (q %.2f, error %.3f px)\n", landmark, f,
                                p.x(), p.y(), result.series.quality[landmark][row], error);
    }
    if (visible) {
      ++r.visible;
      if (flagged)
        ++r.visible_missing;
      else
        r.max_error = std::max(r.max_error, (p - truth).norm());
    }
  }
  return r;
}

// The feet-behind-a-barrier scene: ankle, toe and skis pass behind a barrier that leaves the
// knee visible; all seven points are visible on frame 0 (the ski tip is 93 px ahead).
testing::SceneOptions BarrierScene(bool markers) {
  testing::SceneOptions options;
  options.markers = markers;
  options.rise = 0;
  options.barrier = true;
  const auto start = testing::ScenePose(options, 0);
  options.barrier_top = start[3].y() - 12;
  options.barrier_start_u = start[3].x() + 100;
  options.barrier_end_u = start[3].x() + 180;
  return options;
}

TEST(LandmarkTracker, FeetAndSkisReacquiredAfterTheBarrier) {
  const testing::SceneOptions options = BarrierScene(true);
  const int frames = 60;
  const Clip clip = MakeClip(options, frames);
  TrackerOptions tracker;
  tracker.direction = TrackDirection::kForward;
  const TrackResult result = TrackLandmarks(clip.Source(), frames, 0, Names(), Seeds(options, 0), tracker);
  const double margin = 2.7 + 1;  // marker disc radius + 1 px
  for (int landmark : {3, 4, 5, 6}) {
    const Reappearance r = CheckReappearance(result, options, landmark, margin);
    std::printf("    %s: hidden %d (trusted and wrong %d), visible %d (missing %d), max error %.3f px\n",
                kLandmarkNames[landmark].data(), r.hidden, r.hidden_wrong_trusted, r.visible, r.visible_missing, r.max_error);
    EXPECT_GT(r.hidden, 10) << kLandmarkNames[landmark];
    EXPECT_EQ(r.hidden_wrong_trusted, 0) << kLandmarkNames[landmark];
    EXPECT_EQ(r.visible_missing, 0) << kLandmarkNames[landmark];
    EXPECT_LT(r.max_error, kVisibleAccuracyPx) << kLandmarkNames[landmark];
  }
  // The points never hidden are unaffected.
  const Errors e = Compare(result, clip, {0, 1, 2});
  EXPECT_EQ(e.flagged_visible, 0);
  EXPECT_LT(e.max, 0.6);
}

TEST(LandmarkTracker, LimbsOnlyFeetReacquiredOrFlagged) {
  // Without markers the same clip: a re-found point must be as accurate as the tracked ones;
  // wherever it is not found it is missing, never guessed.
  const testing::SceneOptions options = BarrierScene(false);
  const int frames = 60;
  const Clip clip = MakeClip(options, frames);
  TrackerOptions tracker;
  tracker.direction = TrackDirection::kForward;
  const TrackResult result = TrackLandmarks(clip.Source(), frames, 0, Names(), Seeds(options, 0), tracker);
  for (int landmark : {3, 4, 5, 6}) {
    const Reappearance r = CheckReappearance(result, options, landmark, 1.0);
    std::printf("    %s: hidden %d (trusted and wrong %d), visible %d (missing %d), max error %.3f px\n",
                kLandmarkNames[landmark].data(), r.hidden, r.hidden_wrong_trusted, r.visible, r.visible_missing, r.max_error);
    EXPECT_EQ(r.hidden_wrong_trusted, 0) << kLandmarkNames[landmark];
    EXPECT_LT(r.max_error, 2.0) << kLandmarkNames[landmark];
  }
}


// Static edges of the scene behind the athlete (a striped banner all seven markers cross, the
// take-off table's dark block whose lit lip and end the ski passes just above): no marker is
// lost or flagged, since none is ever covered, and each stays as accurate as on a plain scene.
testing::SceneOptions StaticEdgeScene(testing::SceneOptions::MarkerStyle style) {
  testing::SceneOptions options;
  options.rise = 0;
  options.marker_style = style;
  const auto start = testing::ScenePose(options, 0);
  options.stripes_start_u = start[5].x() + 60;
  options.stripes_end_u = options.stripes_start_u + 90;
  options.table_top = std::max(start[5].y(), start[6].y()) + 6;  // the ski's markers pass just above the lip
  options.table_end_u = start[5].x() + 40;
  return options;
}

struct EdgeErrors {
  int missing = 0, flagged = 0, over_half = 0, count = 0;
  double max = 0, rms = 0;
};

EdgeErrors CompareAll(const TrackResult& result, const testing::SceneOptions& options) {
  EdgeErrors e;
  double sum = 0;
  for (size_t r = 0; r < result.series.rows(); ++r) {
    const auto truth = testing::ScenePose(options, result.series.frames[r]);
    for (int i = 0; i < 7; ++i) {
      const Eigen::Vector2d p = result.series.points[i][r];
      ++e.count;
      if (!p.allFinite()) {
        ++e.missing;
        continue;
      }
      const double d = (p - truth[i]).norm();
      if (result.series.quality[i][r] < kFlaggedQuality) {
        ++e.flagged;
        continue;
      }
      sum += d * d;
      e.max = std::max(e.max, d);
    }
  }
  e.rms = std::sqrt(sum / std::max(1, e.count - e.missing - e.flagged));
  std::printf("    %d point-frames: %d missing, %d flagged, rms %.3f px, max %.3f px (unflagged)\n", e.count, e.missing, e.flagged, e.rms,
              e.max);
  return e;
}

TEST(LandmarkTracker, MarkersPassStaticEdgesWithoutLoss) {
  const testing::SceneOptions options = StaticEdgeScene(testing::SceneOptions::MarkerStyle::kDisc);
  const int frames = 60;
  const Clip clip = MakeClip(options, frames);
  TrackerOptions tracker;
  const TrackResult result = TrackLandmarks(clip.Source(), frames, 20, Names(), Seeds(options, 20), tracker);
  EXPECT_TRUE(result.marked);
  const EdgeErrors e = CompareAll(result, options);
  EXPECT_EQ(e.missing, 0);
  EXPECT_EQ(e.flagged, 0);
  EXPECT_LT(e.rms, 0.3);
  EXPECT_LT(e.max, 1.0);
}

// Every marker style is detected on the seeds (the clip is treated as marked, each seed
// snapped onto its marker's centre) and tracked on the plain scene, at 1280 px width (the
// rings' 0.2-radius bands are then a pixel wide).
TEST(LandmarkTracker, EveryMarkerStyleDetectedAndTracked) {
  using Style = testing::SceneOptions::MarkerStyle;
  // Not yet the tape band (a thin bar, not a blob: FitMarker's disc and ring do not fit it).
  for (Style style : {Style::kWhite, Style::kRings}) {
    SCOPED_TRACE(static_cast<int>(style));
    testing::SceneOptions options;
    options.width = 1280;
    options.height = 960;
    options.supersample = 2;
    options.rise = 0;
    options.marker_style = style;
    const int frames = 40;
    const Clip clip = MakeClip(options, frames);
    const TrackResult result = TrackLandmarks(clip.Source(), frames, 20, Names(), Seeds(options, 20), TrackerOptions{});
    EXPECT_TRUE(result.marked);
    const auto truth = testing::ScenePose(options, 20);
    for (size_t i = 0; i < result.points.size(); ++i) {
      EXPECT_TRUE(result.points[i].on_marker) << result.points[i].name;
      EXPECT_LT((result.points[i].used - truth[i]).norm(), 0.3) << result.points[i].name;
    }
    const EdgeErrors e = CompareAll(result, options);
    EXPECT_EQ(e.missing, 0);
    EXPECT_EQ(e.flagged, 0);
    EXPECT_LT(e.rms, 0.3);
    EXPECT_LT(e.max, 1.0);
  }
}

// Tape bands across the limbs (thin bars, not blobs): detected on the seeds, the clip treated
// as marked, and each band matched over its whole length, so that it does not slide along it.
TEST(LandmarkTracker, TapeBandsDetectedAndTrackedAlongTheBand) {
  testing::SceneOptions options;
  options.width = 1280;
  options.height = 960;
  options.supersample = 2;
  options.rise = 0;
  options.marker_style = testing::SceneOptions::MarkerStyle::kTape;
  const int frames = 30;
  const Clip clip = MakeClip(options, frames);
  const TrackResult result = TrackLandmarks(clip.Source(), frames, 15, Names(), Seeds(options, 15), TrackerOptions{});
  EXPECT_TRUE(result.marked);
  for (const PointTrackReport& point : result.points) EXPECT_TRUE(point.on_marker) << point.name;
  const EdgeErrors e = CompareAll(result, options);
  EXPECT_EQ(e.missing, 0);
  EXPECT_EQ(e.flagged, 0);
  EXPECT_LT(e.rms, 0.3);
  EXPECT_LT(e.max, 1.0);
}

// A post in front of the whole athlete (a fence post, a pole: static, covering every marker in
// turn): each landmark, not only the ski group, is flagged or missing while covered and found
// again as soon as its whole marker is clear of the post, as accurately as before.
TEST(LandmarkTracker, EveryLandmarkReacquiredAfterAPost) {
  testing::SceneOptions options;
  options.rise = 0;
  options.barrier = true;
  const auto start = testing::ScenePose(options, 0);
  options.barrier_top = -1;
  options.barrier_start_u = start[5].x() + 20;  // ahead of the ski tip
  options.barrier_end_u = options.barrier_start_u + 12;
  const int frames = 70;
  const Clip clip = MakeClip(options, frames);
  TrackerOptions tracker;
  tracker.direction = TrackDirection::kForward;
  const TrackResult result = TrackLandmarks(clip.Source(), frames, 0, Names(), Seeds(options, 0), tracker);
  const double margin = 2.7 + 1;  // marker disc radius + 1 px
  for (int landmark = 0; landmark < 7; ++landmark) {
    const Reappearance r = CheckReappearance(result, options, landmark, margin);
    std::printf("    %s: hidden %d (trusted and wrong %d), visible %d (missing %d), max error %.3f px\n",
                kLandmarkNames[landmark].data(), r.hidden, r.hidden_wrong_trusted, r.visible, r.visible_missing, r.max_error);
    EXPECT_GT(r.hidden, 1) << kLandmarkNames[landmark];
    EXPECT_EQ(r.hidden_wrong_trusted, 0) << kLandmarkNames[landmark];
    EXPECT_EQ(r.visible_missing, 0) << kLandmarkNames[landmark];
    EXPECT_LT(r.max_error, 0.6) << kLandmarkNames[landmark];
  }
}

}  // namespace
}  // namespace skjump
