// The scene randomiser keeps the truth exact: on random scenes (clutter, light, shake, camera
// distance, zoom and roll, suit colours) the rendered marker centroids are the projected
// landmarks plus the frame's shake; every marker style is point-symmetric about its landmark;
// the draws stay in their documented ranges and are deterministic.
#include "synth/scene_style.h"

#include <cmath>
#include <set>

#include <gtest/gtest.h>
#include <opencv2/imgproc.hpp>

#include "core/error.h"
#include "synth/render_athlete.h"
#include "synth/render_camera.h"
#include "synth/render_scene.h"
#include "synth/render_test_support.h"
#include "synth/render_video.h"

namespace skjump {
namespace {

const InrunProfile& Hill() {
  static const InrunProfile hill = InrunProfile::Load(std::string(SKJUMP_SOURCE_DIR) + "/data/hills/hakuba_k90_takeoff.json");
  return hill;
}

TEST(SceneStyle, RandomDrawsStayInTheirRangesAndAreDeterministic) {
  std::set<std::string> sizes, fps, styles, suits;
  for (uint64_t seed = 1; seed <= 60; ++seed) {
    const SceneStyle s = SceneStyleFor("random", seed);
    EXPECT_GE(s.noise, 1);
    EXPECT_LE(s.noise, 8);
    EXPECT_GE(s.exposure_s, 1.0 / 2000 - 1e-12);
    EXPECT_LE(s.exposure_s, 1.0 / 250 + 1e-12);
    EXPECT_GE(s.distance_m, 6);
    EXPECT_LE(s.distance_m, 15);
    EXPECT_LE(std::abs(s.roll_deg), 3);
    EXPECT_LE(s.shake_px, 1);
    EXPECT_GE(s.width, 640);
    EXPECT_LE(s.width, 1920);
    EXPECT_LE(s.height, 1080);
    for (int n = 0; n < 500; ++n) EXPECT_LE(s.Shake(n, s.fps).norm(), s.shake_px + 1e-12);
    sizes.insert(std::to_string(s.width) + "x" + std::to_string(s.height));
    fps.insert(std::to_string(s.fps));
    styles.insert(MarkerStyleName(s.markers));
    suits.insert(s.look.suit);
    EXPECT_EQ(SceneStyleJson(s), SceneStyleJson(SceneStyleFor("random", seed)));
  }
  EXPECT_EQ(fps.size(), 4u);    // 120, 240, 500, 1000
  EXPECT_EQ(styles.size(), 5u);  // none, disc, white, rings, tape
  EXPECT_GE(sizes.size(), 5u);
  EXPECT_EQ(suits.size(), 5u);
  EXPECT_THROW(SceneStyleFor("nonsense", 1), UsageError);
  EXPECT_THROW(MarkerStyleByName("square"), UsageError);
  EXPECT_EQ(SceneStyleJson(SceneStyleFor("plain", 3))["family"]["background"], "plain");
  EXPECT_EQ(SceneStyleJson(SceneStyleFor("cluttered", 3))["family"]["background"], "cluttered");
}

TEST(SceneStyle, MainsFlickerAliasesAtTheFrameRate) {
  SceneStyle s;
  s.flicker_depth = 0.1;
  s.flicker_hz = 120;
  // 240 fps samples 120 Hz twice a period: alternate frames bright and dark.
  const double a = s.LightGain(0 / 240.0, 1, 0), b = s.LightGain(1 / 240.0, 1, 0), c = s.LightGain(2 / 240.0, 1, 0);
  EXPECT_NEAR(a, 1.1, 1e-12);
  EXPECT_NEAR(b, 0.9, 1e-12);
  EXPECT_NEAR(c, 1.1, 1e-12);
  // A 1/120 s exposure integrates a whole period: no flicker left.
  EXPECT_NEAR(s.LightGain(0.0, 1, 1.0 / 120), 1.0, 1e-12);
  s = SceneStyle();
  s.cloud_depth = 0.3;
  EXPECT_NEAR(s.LightGain(0.5, 1, 0), 0.7, 1e-12);  // the cloud's middle
  EXPECT_GT(s.LightGain(0.0, 1, 0), 0.95);
}

// Each marker style's drawn coverage, landmark by landmark, has its centroid on the landmark.
TEST(SceneStyle, EveryMarkerStyleIsCentredOnItsLandmark) {
  const CameraModel camera = DefaultSyntheticCamera(1280, 720);
  const BodyPose pose = render_test::FlightPose(1.0, 0.4);
  const size_t limbs = AthleteShapes(pose, 0).size();
  for (const auto& name : MarkerStyleNames()) {
    const MarkerStyle style = MarkerStyleByName(name);
    const auto shapes = AthleteShapes(pose, 0.065, AthleteLook(), style);
    const size_t per = style == MarkerStyle::kNone ? 0 : (shapes.size() - limbs) / 7;
    ASSERT_EQ(shapes.size(), limbs + 7 * per) << name;
    for (size_t i = 0; i < 7 && per > 0; ++i) {
      const Eigen::Vector2d truth = ProjectAthletePoint(camera, pose.landmarks[i], 0);
      const cv::Rect roi(static_cast<int>(truth.x()) - 30, static_cast<int>(truth.y()) - 30, 61, 61);
      SampleCanvas canvas(roi, kSupersampling);
      // Shapes of landmark i: for disc, ring i and disc i; otherwise consecutive.
      for (size_t k = limbs; k < shapes.size(); ++k) {
        const size_t owner = style == MarkerStyle::kDisc ? (k - limbs) % 7 : (k - limbs) / per;
        if (owner == i) canvas.Fill(ProjectPolygon(camera, shapes[k].world, 0), shapes[k].colour);
      }
      cv::Mat premultiplied, alpha;
      canvas.Accumulate(premultiplied, alpha, 1.0f);
      const cv::Moments m = cv::moments(alpha);
      ASSERT_GT(m.m00, 1) << name;
      const Eigen::Vector2d centroid(roi.x + m.m10 / m.m00, roi.y + m.m01 / m.m00);
      // Coverage is quantised to the 4x4 sample grid: about 1/16 px at worst.
      EXPECT_LT((centroid - truth).norm(), 0.05) << name << " landmark " << i;
    }
  }
}

// Random scenes rendered sharp and noise-free with disc markers (light, roll, distance, side,
// clutter and a 1 px shake kept): the bright blob's centroid is the projected landmark plus the
// frame's shake.
TEST(SceneStyle, RandomScenesKeepMarkerCentroidsOnTheShakenTruth) {
  for (uint64_t seed : {7u, 12u}) {
    SceneStyle style = SceneStyleFor("random", seed);
    style.shake_px = 1.0;
    style.markers = MarkerStyle::kDisc;
    RenderOptions o;
    o.width = 960;
    o.height = 600;
    o.noise_sigma = 0;
    o.exposure_s = 0;
    o.style = style;
    o.clip_frames = 40;
    const FrameRenderer renderer(SceneCamera(o.width, o.height, 0, style.distance_m, style.zoom, style.roll_deg, style.side), Hill(), o);
    const PoseFunction pose = render_test::MovingPose(Hill(), 24);
    double worst = 0, sum2 = 0;
    int n = 0;
    for (int frame = 0; frame < 40; frame += 3) {
      const double t = -0.25 + frame / 240.0;
      const cv::Mat image = renderer.RenderFrame(pose, t, frame);
      const double gain = style.LightGain(frame / o.fps, 40 / o.fps, 0);
      const BodyPose truth = pose(t);
      for (size_t i = 0; i < 7; ++i) {
        if (!renderer.LandmarkVisible(truth.landmarks[i], renderer.MarkerRadiusPx(truth.landmarks[i]) * kMarkerRingFactor + 2))
          continue;
        const Eigen::Vector2d p = renderer.Project(truth.landmarks[i]) + renderer.ShakeOffset(frame);
        const auto found = render_test::BlobCentroid(image, p, kMarkerRingFactor * renderer.MarkerRadiusPx(truth.landmarks[i]),
                                                     0.5 * (250 + 15) * gain);
        ASSERT_TRUE(found.has_value()) << "seed " << seed << " frame " << frame << " landmark " << i;
        const double e = (*found - p).norm();
        worst = std::max(worst, e);
        sum2 += e * e;
        ++n;
      }
    }
    std::printf("[ scene ] random seed %llu (roll %.1f deg, distance %.1f m): %d markers, rms %.3f max %.3f px\n",
                static_cast<unsigned long long>(seed), style.roll_deg, style.distance_m, n, std::sqrt(sum2 / n), worst);
    // As RenderVideo.MarkerCentroidsMatchProjection allows for the thresholded (binary) centroid
    // (max 0.3 px), plus the bilinear shift's smoothing of the blob's edge.
    EXPECT_GT(n, 40);
    EXPECT_LT(std::sqrt(sum2 / n), 0.15);
    EXPECT_LT(worst, 0.35);
  }
}

}  // namespace
}  // namespace skjump
