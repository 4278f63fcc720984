// The overlay's layout at 640x480 and at 1920x1080: on the take-off frame and 20 frames later no
// two strings overlap, every posture value is drawn (now, and from the take-off on, at the
// take-off), each string's box really holds drawn pixels, and the text grows with the frame.
#include "vision/overlay.h"

#include <cstdlib>

#include <gtest/gtest.h>
#include <opencv2/imgcodecs.hpp>

namespace skjump {
namespace {

// A jumper crossing the frame left to right on a ground line at 70 % of the height.
struct Clip {
  cv::Size size;
  OverlayScene scene;
  OverlayFrame FrameAt(int n) const {
    OverlayFrame f;
    const double s = size.width / 640.0, x = 60 * s + 2.5 * s * n, ground = 0.7 * size.height;
    f.frame = n;
    f.t = n / 240.0;
    f.t_from_takeoff = (n - 100) / 240.0;
    f.landmarks_px = {Eigen::Vector2d(x + 8 * s, ground - 60 * s), Eigen::Vector2d(x, ground - 35 * s),
                      Eigen::Vector2d(x + 10 * s, ground - 18 * s), Eigen::Vector2d(x, ground - 4 * s),
                      Eigen::Vector2d(x + 6 * s, ground - 2 * s), Eigen::Vector2d(x + 40 * s, ground - 6 * s),
                      Eigen::Vector2d(x - 25 * s, ground)};
    f.cog_px = Eigen::Vector2d(x + 4 * s, ground - 30 * s);
    f.velocity_tip_px = f.cog_px + Eigen::Vector2d(30 * s, -3 * s);
    for (size_t i = 0; i < f.posture.size(); ++i) f.posture[i] = 10.0 * i - 20.0 + 0.37 * n;
    f.speed = 23.5;
    f.is_takeoff = n == 100;
    return f;
  }
};

Clip MakeClip(cv::Size size) {
  Clip clip{size, {}};
  const double s = size.width / 640.0;
  OverlayScene& scene = clip.scene;
  scene.metre_px = 45 * s;
  for (int d = 0; d <= 5; ++d)
    scene.ground_marks_px.emplace_back(d == 0 ? "edge" : std::to_string(d) + " m",
                                       Eigen::Vector2d(310 * s + d * scene.metre_px, 0.7 * size.height));
  for (int n = 0; n < 180; ++n) {
    scene.cog_path_px.push_back(clip.FrameAt(n).cog_px);
    scene.cog_path_frames.push_back(n);
  }
  for (int i = 0; i <= 400; ++i) {
    scene.force_t.push_back(-1.0 + i * 0.0025);
    scene.force_value.push_back(i < 200 ? 9.8 + i * 0.06 : 0.0);
  }
  scene.force_t_origin = 0;
  scene.title = "synthetic athlete   trial 2026-01-05";
  scene.takeoff = clip.FrameAt(100);
  return clip;
}

void CheckFrame(const Clip& clip, int n) {
  SCOPED_TRACE("frame " + std::to_string(n) + " at " + std::to_string(clip.size.width) + "x" + std::to_string(clip.size.height));
  const cv::Mat background(clip.size, CV_8UC3, cv::Scalar(90, 60, 40));
  OverlayLayout layout;
  const OverlayFrame frame = clip.FrameAt(n);
  const cv::Mat drawn = DrawOverlay(background, frame, clip.scene, OverlayStyle::ForImage(clip.size.width, clip.size.height), &layout);
  if (const char* dir = std::getenv("SKJUMP_TEST_ARTIFACTS"))  // frames to look at
    cv::imwrite(std::string(dir) + "/overlay_" + std::to_string(clip.size.width) + "_" + std::to_string(n) + ".png", drawn);
  const cv::Rect image(0, 0, clip.size.width, clip.size.height);
  for (size_t i = 0; i < layout.texts.size(); ++i) {
    const OverlayText& a = layout.texts[i];
    EXPECT_EQ(a.box & image, a.box) << a.text << " leaves the image";
    cv::Mat diff;
    cv::absdiff(drawn(a.box), background(a.box), diff);
    EXPECT_GT(cv::countNonZero(diff.reshape(1) > 60), 4) << "'" << a.text << "' not drawn in its box";
    EXPECT_GE(a.box.height, 0.02 * clip.size.height) << "'" << a.text << "' too small to read";
    for (size_t j = i + 1; j < layout.texts.size(); ++j)
      EXPECT_EQ((a.box & layout.texts[j].box).area(), 0) << "'" << a.text << "' overlaps '" << layout.texts[j].text << "'";
  }
  auto text_of = [&](const std::string& key) {
    for (const OverlayText& t : layout.texts)
      if (t.key == key) return t.text;
    return std::string("(missing)");
  };
  for (size_t q = 0; q < kOverlayPostureQuantities.size(); ++q) {
    EXPECT_EQ(text_of(kOverlayPostureQuantities[q]), OverlayDegrees(frame.posture[q])) << kOverlayPostureQuantities[q];
    EXPECT_EQ(text_of(std::string(kOverlayPostureQuantities[q]) + "@takeoff"), OverlayDegrees(clip.scene.takeoff->posture[q]));
  }
  int banners = 0, scales = 0, marks = 0, force = 0;
  for (const OverlayText& t : layout.texts) {
    banners += t.role == "banner";
    scales += t.role == "scale";
    marks += t.role == "mark";
    force += t.role == "force";
  }
  EXPECT_EQ(banners, n == 100 ? 1 : 0);
  EXPECT_EQ(scales, 1);
  EXPECT_GE(marks, 5);
  EXPECT_GE(force, 5) << "title, force and time tick values";
}

TEST(Overlay, NoTextOverlapsAndEveryPostureValueIsDrawn) {
  for (const cv::Size size : {cv::Size(640, 480), cv::Size(1920, 1080)}) {
    const Clip clip = MakeClip(size);
    CheckFrame(clip, 100);
    CheckFrame(clip, 120);
  }
}

TEST(Overlay, DegreeSignAndUnknownValues) {
  EXPECT_EQ(OverlayDegrees(125.74), "125.7\xC2\xB0");
  EXPECT_EQ(OverlayDegrees(NAN), "-");
}

}  // namespace
}  // namespace skjump
