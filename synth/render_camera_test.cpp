// The synthetic camera frames the scene as documented, at every image size.
#include "synth/render_camera.h"

#include <Eigen/LU>
#include <gtest/gtest.h>

#include "core/error.h"

namespace skjump {
namespace {

TEST(RenderCamera, FramesTheEndOfTheInrunAndTheFirstMetresOfFlight) {
  const CameraModel camera = DefaultSyntheticCamera(640, 480);
  // 10 m from the calibration plane, optical axis along -Z (perpendicular to the plane).
  EXPECT_NEAR(camera.Centre().z(), 10.0, 1e-12);
  const Eigen::Vector3d axis = camera.R.transpose() * Eigen::Vector3d(0, 0, 1);
  EXPECT_NEAR((axis - Eigen::Vector3d(0, 0, -1)).norm(), 0, 1e-12);
  // X = -8.5 m at the left border, +8 m at the right (pixel edges at -0.5 and width - 0.5).
  EXPECT_NEAR(camera.Project({-8.5, 0.8, 0}).x(), -0.5, 1e-9);
  EXPECT_NEAR(camera.Project({8, 0.8, 0}).x(), 639.5, 1e-9);
  // The 2 m frame is about 78 px wide; the edge and 1 m below it are in the image.
  EXPECT_NEAR(camera.Project({-1, 1, 0}).x() - camera.Project({-3, 1, 0}).x(), 77.58, 0.01);
  const Eigen::Vector2d edge = camera.Project({0, 0, 0});
  EXPECT_GT(edge.y(), 0);
  EXPECT_LT(camera.Project({0, -1, 0}).y(), 479);
  EXPECT_GT(camera.Project({-8.5, 3.0, 0}).y(), 0);  // the athlete's head above the in-run at X = -8.5
  EXPECT_NEAR(edge.x(), 329.20, 0.01);
}

TEST(RenderCamera, SameAngleOfViewAtEverySize) {
  const CameraModel small = DefaultSyntheticCamera(640, 480), large = DefaultSyntheticCamera(1280, 1024);
  EXPECT_DOUBLE_EQ(large.fx / large.width, small.fx / small.width);
  EXPECT_DOUBLE_EQ(large.fx, large.fy);
  const Eigen::Vector3d p(3.0, -0.5, 0);
  const double u_small = (small.Project(p).x() + 0.5) / small.width, u_large = (large.Project(p).x() + 0.5) / large.width;
  EXPECT_NEAR(u_small, u_large, 1e-12);
}

TEST(RenderCamera, AthletePlaneIsNearerTheCamera) {
  const CameraModel camera = DefaultSyntheticCamera(640, 480, 0);
  const Eigen::Vector2d world(2.0, -0.5);
  const Eigen::Vector2d in_plane = ProjectAthletePoint(camera, world, 0);
  const Eigen::Vector2d nearer = ProjectAthletePoint(camera, world, 0.2);
  const Eigen::Vector2d principal(camera.cx, camera.cy);
  // Magnified about the principal point by 10 / 9.8.
  EXPECT_NEAR(((nearer - principal) - (in_plane - principal) * (10.0 / 9.8)).norm(), 0, 1e-9);
  EXPECT_EQ(in_plane, camera.Project({2.0, -0.5, 0}));
}

TEST(RenderCamera, TheLeftSideCameraSeesTheMirrorOfTheRightSideView) {
  for (double offset : {0.0, 0.3}) {
    const CameraModel right = DefaultSyntheticCamera(640, 480, -0.05), left = DefaultSyntheticCamera(640, 480, -0.05, CameraSide::kLeft);
    EXPECT_EQ(SideOf(right), CameraSide::kRight);
    EXPECT_EQ(SideOf(left), CameraSide::kLeft);
    EXPECT_NEAR(left.Centre().z(), -10.0, 1e-12);
    EXPECT_NEAR(left.R.determinant(), 1.0, 1e-12);  // a real camera, not a mirror
    for (const Eigen::Vector2d& world : {Eigen::Vector2d(2.0, -0.5), Eigen::Vector2d(-6.0, 2.5), Eigen::Vector2d(0, 0)}) {
      // The jump direction (+X) goes to the image's left; rows are unchanged; nearer the camera is -Z.
      const Eigen::Vector2d r = ProjectAthletePoint(right, world, offset), l = ProjectAthletePoint(left, world, offset);
      EXPECT_NEAR(l.x(), 639 - r.x(), 1e-9);
      EXPECT_NEAR(l.y(), r.y(), 1e-9);
    }
    EXPECT_DOUBLE_EQ(TowardsCamera(left, 0.6), -0.6);
    EXPECT_DOUBLE_EQ(TowardsCamera(right, 0.6), 0.6);
  }
  EXPECT_EQ(ParseCameraSide("left", "--camera-side"), CameraSide::kLeft);
  EXPECT_THROW(ParseCameraSide("up", "--camera-side"), UsageError);
}

TEST(RenderCamera, DistortionIsTheCamerasAndFoldingIsRefused) {
  const CameraModel camera = DefaultSyntheticCamera(640, 480, -0.1);
  EXPECT_DOUBLE_EQ(camera.k1, -0.1);
  EXPECT_NO_THROW(DefaultSyntheticCamera(640, 480, -0.12));
  EXPECT_NO_THROW(DefaultSyntheticCamera(640, 480, 0.5));
  EXPECT_THROW(DefaultSyntheticCamera(640, 480, -0.15), UsageError);
  EXPECT_THROW(DefaultSyntheticCamera(8, 8), UsageError);
}

}  // namespace
}  // namespace skjump
