// calib.png is faithful: libapriltag finds the four tag36h11 tags with the documented ids (docs/calibration.md §1) at the
// projected frame corners, and the layout reports where the frame stands and where the edge images.
#include "synth/render_calibration.h"

#include <filesystem>
#include <unistd.h>

#include <apriltag/apriltag.h>
#include <apriltag/tag36h11.h>
#include <gtest/gtest.h>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include "synth/render_camera.h"
#include "synth/render_scene.h"
#include "synth/render_test_support.h"

namespace skjump {
namespace {

const InrunProfile& Hill() {
  static const InrunProfile hill = InrunProfile::Load(std::string(SKJUMP_SOURCE_DIR) + "/data/hills/hakuba_k90_takeoff.json");
  return hill;
}

struct Detection {
  int id;
  Eigen::Vector2d centre;
};

std::vector<Detection> DetectTags(const cv::Mat& bgr) {
  cv::Mat grey;
  cv::cvtColor(bgr, grey, cv::COLOR_BGR2GRAY);
  apriltag_family_t* family = tag36h11_create();
  apriltag_detector_t* detector = apriltag_detector_create();
  apriltag_detector_add_family(detector, family);
  detector->quad_decimate = 1.0;
  detector->nthreads = 1;
  image_u8_t image{grey.cols, grey.rows, static_cast<int32_t>(grey.step), grey.data};
  zarray_t* found = apriltag_detector_detect(detector, &image);
  std::vector<Detection> out;
  for (int i = 0; i < zarray_size(found); ++i) {
    apriltag_detection_t* d;
    zarray_get(found, i, &d);
    // libapriltag puts pixel centres at +0.5 (pixel (0, 0) spans [0, 1]); skjump's pixel centres
    // are at integer coordinates. Measured here: without this shift every centre is off by
    // about (+0.45, +0.4) px.
    out.push_back({d->id, {d->c[0] - 0.5, d->c[1] - 0.5}});
  }
  apriltag_detections_destroy(found);
  apriltag_detector_destroy(detector);
  tag36h11_destroy(family);
  return out;
}

struct Case {
  int width, height;
  double k1;
  bool barrier;
  double noise;
  CameraSide side = CameraSide::kRight;
};

TEST(RenderCalibration, TagsAreDetectedAtTheProjectedCorners) {
  for (const Case& c : {Case{640, 480, 0, true, 2}, Case{640, 480, -0.1, true, 2}, Case{640, 480, 0.08, false, 0},
                        Case{1280, 1024, 0, true, 2}, Case{1280, 1024, -0.1, true, 2},
                        Case{640, 480, 0, true, 2, CameraSide::kLeft}, Case{640, 480, -0.1, true, 2, CameraSide::kLeft}}) {
    RenderOptions render;
    render.width = c.width;
    render.height = c.height;
    render.barrier = c.barrier;
    render.noise_sigma = c.noise;
    const CameraModel camera = DefaultSyntheticCamera(c.width, c.height, c.k1, c.side);
    CalibrationTargetLayout layout;
    const cv::Mat image = RenderCalibrationFrame(camera, Hill(), {}, render, &layout);
    ASSERT_EQ(image.cols, c.width);
    ASSERT_EQ(image.rows, c.height);
    const std::vector<Detection> found = DetectTags(image);
    EXPECT_EQ(found.size(), 4u);
    std::array<bool, 4> seen{};
    double max_error = 0;
    for (const Detection& d : found) {
      ASSERT_GE(d.id, 0);
      ASSERT_LT(d.id, 4);
      EXPECT_FALSE(seen[d.id]) << "tag " << d.id << " found twice";
      seen[d.id] = true;
      const double error = (d.centre - layout.corners_px[d.id]).norm();
      max_error = std::max(max_error, error);
      EXPECT_LT(error, 0.5) << "tag " << d.id << " at " << d.centre.transpose() << ", expected "
                            << layout.corners_px[d.id].transpose();
    }
    // Tag ids as seen by the camera (bottom-left, bottom-right, ...) on either side.
    EXPECT_LT(layout.corners_px[0].x(), layout.corners_px[1].x());
    EXPECT_EQ(layout.corners_world[0].x() > layout.corners_world[1].x(), c.side == CameraSide::kLeft);
    std::printf("[ calib ] %s %dx%d k1=%+.2f barrier=%d noise=%.0f: %zu tags, centre error max %.3f px\n", CameraSideName(c.side).c_str(), c.width,
                c.height, c.k1, c.barrier, c.noise, found.size(), max_error);
  }
}

TEST(RenderCalibration, LayoutFollowsTheSpec) {
  const RenderOptions render;
  const CameraModel camera = DefaultSyntheticCamera(640, 480);
  CalibrationTargetOptions target;
  const CalibrationTargetLayout layout = CalibrationTargetPlacement(camera, Hill(), target, render);
  const auto& c = layout.corners_world;
  // ids 0 bottom-left, 1 bottom-right, 2 top-right, 3 top-left; a 2 m square, bottom edge level.
  EXPECT_DOUBLE_EQ(c[0].x(), -3.0);
  EXPECT_DOUBLE_EQ(c[1].x() - c[0].x(), 2.0);
  EXPECT_DOUBLE_EQ(c[1].y(), c[0].y());
  EXPECT_DOUBLE_EQ(c[2].x(), c[1].x());
  EXPECT_DOUBLE_EQ(c[2].y() - c[1].y(), 2.0);
  EXPECT_DOUBLE_EQ(c[3].x(), c[0].x());
  EXPECT_DOUBLE_EQ(c[3].y(), c[2].y());
  EXPECT_LT(layout.corners_px[0].x(), layout.corners_px[1].x());  // as seen by the camera
  EXPECT_GT(layout.corners_px[0].y(), layout.corners_px[3].y());
  // The bottom tags' plates (0.3125 m half width + margin) stand clear of the in-run surface.
  EXPECT_GT(c[0].y() - 0.36, InrunSurfaceY(Hill(), c[0].x() - 0.36));
  // The frame is about 78 px wide at 640x480 (SyntheticCamera's scale).
  EXPECT_NEAR(layout.corners_px[1].x() - layout.corners_px[0].x(), 2.0 * 640 / 16.5, 0.5);
  EXPECT_EQ(layout.origin_px, camera.Project({0, 0, 0}));
  EXPECT_DOUBLE_EQ(layout.tag_size, 0.5);
  EXPECT_DOUBLE_EQ(layout.frame_size, 2.0);
  // An explicit placement is used as given.
  target.bottom_left_y = 2.0;
  target.bottom_left_x = -4.0;
  target.frame_size = 1.5;
  const CalibrationTargetLayout moved = CalibrationTargetPlacement(camera, Hill(), target, render);
  EXPECT_EQ(moved.corners_world[2], Eigen::Vector2d(-2.5, 3.5));
  EXPECT_THROW(CalibrationTargetPlacement(camera, Hill(), CalibrationTargetOptions{.frame_size = 0.4}, render),
               std::invalid_argument);
}

TEST(RenderCalibration, TheTakeoffEdgeIsVisibleAtOriginPx) {
  // The edge is the corner where the white in-run band ends above the table's dark front face
  // with its red marker stripe: bright up-track of origin_px, dark just below-right of it.
  RenderOptions render;
  render.noise_sigma = 0;
  render.barrier = false;
  const CameraModel camera = DefaultSyntheticCamera(640, 480);
  CalibrationTargetLayout layout;
  const cv::Mat image = RenderCalibrationFrame(camera, Hill(), {}, render, &layout);
  auto grey = [&](const Eigen::Vector3d& world) {
    const Eigen::Vector2d p = camera.Project(world);
    const cv::Vec3b v = image.at<cv::Vec3b>(static_cast<int>(std::lround(p.y())), static_cast<int>(std::lround(p.x())));
    return (v[0] + v[1] + v[2]) / 3.0;
  };
  EXPECT_GT(grey({-0.3, -0.06, 0}), 200);  // the in-run's snow band just before the edge
  EXPECT_LT(grey({-0.03, -0.4, 0}), 120);  // the red marker stripe on the front face
  EXPECT_GT(layout.origin_px.x(), 0);
  EXPECT_LT(layout.origin_px.x(), 639);
  EXPECT_GT(layout.origin_px.y(), 0);
  EXPECT_LT(layout.origin_px.y(), 479);
}

TEST(RenderCalibration, CornerDiscsWithoutTags) {
  RenderOptions render;
  render.noise_sigma = 0;
  const CameraModel camera = DefaultSyntheticCamera(640, 480, -0.1);
  CalibrationTargetOptions target;
  target.tags = false;
  CalibrationTargetLayout layout;
  const cv::Mat image = RenderCalibrationFrame(camera, Hill(), target, render, &layout);
  EXPECT_TRUE(DetectTags(image).empty());
  for (int id = 0; id < 4; ++id) {
    const auto found = render_test::BlobCentroid(image, layout.corners_px[id], 4.5, 132.5);
    ASSERT_TRUE(found.has_value()) << "corner " << id;
    EXPECT_LT((*found - layout.corners_px[id]).norm(), 0.3) << "corner " << id;
  }
}

TEST(RenderCalibration, WritesAPngAtomically) {
  const auto dir = std::filesystem::temp_directory_path() / ("skjump_render_calib_" + std::to_string(::getpid()));
  std::filesystem::create_directories(dir);
  const RenderOptions render;
  const CameraModel camera = DefaultSyntheticCamera(640, 480);
  const CalibrationTargetLayout layout = RenderCalibrationImage(camera, Hill(), {}, render, dir / "calib.png");
  const cv::Mat read = cv::imread((dir / "calib.png").string(), cv::IMREAD_COLOR);
  EXPECT_EQ(read.cols, 640);
  EXPECT_EQ(read.rows, 480);
  EXPECT_EQ(DetectTags(read).size(), 4u);
  // Same seed, same image.
  EXPECT_EQ(cv::norm(read, RenderCalibrationFrame(camera, Hill(), {}, render), cv::NORM_INF), 0.0);
  EXPECT_EQ(std::distance(std::filesystem::directory_iterator(dir), {}), 1);
  std::filesystem::remove_all(dir);
  (void)layout;
}

}  // namespace
}  // namespace skjump
