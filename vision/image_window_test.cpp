#include "vision/image_window.h"

#include <gtest/gtest.h>

namespace skjump {
namespace {

TEST(ZoomView, FitsAndMapsPixelCentres) {
  const ZoomView view(cv::Size(640, 480), 0);
  EXPECT_DOUBLE_EQ(view.scale(), 2);
  EXPECT_EQ(view.view_size(), cv::Size(1280, 960));
  // Pixel centre u maps to canvas (u + 0.5) * S - 0.5 and back.
  const cv::Point2d c = view.ToCanvas(Eigen::Vector2d(10, 20));
  EXPECT_DOUBLE_EQ(c.x, 20.5);
  EXPECT_DOUBLE_EQ(c.y, 40.5);
  EXPECT_TRUE(view.ToImage(c.x, c.y).isApprox(Eigen::Vector2d(10, 20)));
  EXPECT_TRUE(view.ToImage(101, 81).isApprox(Eigen::Vector2d(50.25, 40.25)));
  EXPECT_TRUE(view.Contains({1279, 959}));
  EXPECT_FALSE(view.Contains({1280, 0}));
}

TEST(ZoomView, ZoomKeepsThePointUnderTheCursor) {
  ZoomView view(cv::Size(640, 480), 2);
  const cv::Point cursor(401, 301);
  const Eigen::Vector2d under = view.ToImage(cursor.x, cursor.y);
  view.Zoom(2, cursor);
  EXPECT_DOUBLE_EQ(view.scale(), 4);
  EXPECT_TRUE(view.ToImage(cursor.x, cursor.y).isApprox(under));
  EXPECT_TRUE(view.origin().isApprox(Eigen::Vector2d(100.375, 75.375)));
  view.Zoom(1000, cursor);  // at most 16x
  EXPECT_DOUBLE_EQ(view.zoom(), 16);
  view.Reset();
  EXPECT_DOUBLE_EQ(view.zoom(), 1);
  EXPECT_TRUE(view.origin().isZero());
}

TEST(ZoomView, ZoomNearAnEdgeKeepsTheImageInTheView) {
  ZoomView view(cv::Size(640, 480), 1);
  view.Zoom(4, cv::Point(639, 479));
  EXPECT_TRUE(view.ToImage(639, 479).isApprox(Eigen::Vector2d(639, 479)));  // the corner stays in the corner
  view.Zoom(0.5, cv::Point(0, 0));  // zooming out there would show beyond the image: clamped
  EXPECT_DOUBLE_EQ(view.origin().x(), 320);
  EXPECT_DOUBLE_EQ(view.origin().y(), 240);
  EXPECT_NEAR(view.ToImage(639, 479).x(), 639.25, 1e-9);  // 639.5 / 2 + 320 - 0.5
}

TEST(Keys, BackendCodes) {
  EXPECT_TRUE(IsEnterKey(13));
  EXPECT_TRUE(IsEnterKey(0x1000004));
  EXPECT_TRUE(IsEscapeKey(27));
  EXPECT_TRUE(IsBackspaceKey(0x1000003));
  EXPECT_EQ(Navigation(0x1000012), NavigationKey::kLeft);
  EXPECT_EQ(Navigation('a'), NavigationKey::kNone);
  EXPECT_EQ(KeyChar('D'), 'd');
  EXPECT_EQ(KeyChar(0x1000004), -1);
}

}  // namespace
}  // namespace skjump
