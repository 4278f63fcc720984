#include "calib/calibrate.h"

#include <cmath>
#include <filesystem>
#include <fstream>
#include <random>
#include <tuple>

#include <Eigen/Geometry>

#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>
#include <opencv2/videoio.hpp>

#include <gtest/gtest.h>

#include "calib/camera_estimation.h"
#include "calib/test_scene.h"
#include "core/error.h"

#include <unistd.h>

namespace skjump {
namespace {

using testing::FrameScene;
using testing::FrameSceneCorner;

// The study-like scene: camera 10 m from the plane, 640x480, the frame standing on the in-run
// before the edge (tag 0's centre at X = -3, Y = 0.2).
FrameScene StudyScene(double k1 = 0) {
  FrameScene scene = testing::SceneWith(testing::StudyCamera(k1));
  scene.origin = {-3.0, 0.2};
  scene.noise_sigma = 1.0;
  return scene;
}

CalibrateOptions OptionsFor(const FrameScene& scene) {
  CalibrateOptions options;
  options.origin_px = scene.camera.Project({0, 0, 0});
  return options;
}

CalibrationResult CalibrateScene(const FrameScene& scene, CalibrateOptions options) {
  const cv::Mat image = testing::RenderFrameScene(scene);
  TagDetector detector;
  const auto tags = detector.Detect(image);
  return CalibrateFromTags(tags, {}, image.cols, image.rows, options, "scene");
}

// RMS world error (m) of the calibration at world points of the plane Z = z.
double WorldRms(const CalibrationResult& result, const CameraModel& camera, const std::vector<Eigen::Vector2d>& world, double z = 0) {
  double sum = 0;
  for (const auto& w : world) {
    const Eigen::Vector2d pixel = camera.Project({w.x(), w.y(), z});
    sum += (result.calibration.ToWorld(pixel) - w).squaredNorm();
  }
  return std::sqrt(sum / world.size());
}

std::vector<Eigen::Vector2d> FrameCorners(const FrameScene& scene) {
  std::vector<Eigen::Vector2d> corners;
  for (int i = 0; i < 4; ++i) corners.push_back(FrameSceneCorner(scene, i, -1));
  return corners;
}

// Points 5 m before and after the edge in the athlete's plane (heights 0 to 1.5 m).
std::vector<Eigen::Vector2d> FarPoints() { return {{-5, 0}, {-5, 1.5}, {5, 0}, {5, -1.0}, {5, 1.0}}; }

TEST(Calibrate, StudySceneMeetsTheAccuracyBounds) {
  const FrameScene scene = StudyScene();
  const auto result = CalibrateScene(scene, OptionsFor(scene));
  EXPECT_EQ(result.report.control_points, 16);
  const double corners = WorldRms(result, scene.camera, FrameCorners(scene));
  const double far = WorldRms(result, scene.camera, FarPoints());
  std::printf("frame corners %.2f mm, +-5 m %.2f mm, report rms %.3f px %.2f mm\n", corners * 1000, far * 1000, result.report.rms_px,
              result.report.rms_mm);
  EXPECT_LE(corners, 0.002);
  EXPECT_LE(far, 0.020);
  // The origin is where the edge is.
  EXPECT_LT(result.calibration.ToWorld(scene.camera.Project({0, 0, 0})).norm(), 1e-6);
}

TEST(Calibrate, DistortionFittedMeetsTheBoundsAndUnfittedShowsTheError) {
  const FrameScene scene = StudyScene(-0.15);
  CalibrateOptions options = OptionsFor(scene);
  options.distortion = DistortionModel::kK1;
  const auto fitted = CalibrateScene(scene, options);
  options.distortion = DistortionModel::kNone;
  const auto plain = CalibrateScene(scene, options);
  const double corners = WorldRms(fitted, scene.camera, FrameCorners(scene));
  const double far = WorldRms(fitted, scene.camera, FarPoints());
  const double plain_far = WorldRms(plain, scene.camera, FarPoints());
  std::printf("k1 fitted: corners %.2f mm, +-5 m %.2f mm (k1 %.4f); not fitted: +-5 m %.2f mm; report rms %.3f vs %.3f px, edge %.1f vs %.1f mm\n",
              corners * 1000, far * 1000, fitted.report.k1, plain_far * 1000, fitted.report.rms_px, plain.report.rms_px,
              fitted.report.coverage.predicted_edge_error_mm, plain.report.coverage.predicted_edge_error_mm);
  EXPECT_LE(corners, 0.002);
  EXPECT_LE(far, 0.020);
  EXPECT_GT(plain_far, 0.040);
  EXPECT_GT(plain.report.rms_px, 1.5 * fitted.report.rms_px);
}


// The camera with its pose removed (what an intrinsics file gives).
CameraModel IntrinsicsOf(const CameraModel& camera) {
  CameraModel k = camera;
  k.R.setIdentity();
  k.t.setZero();
  return k;
}

std::vector<Eigen::Vector2d> FieldGrid() {
  std::vector<Eigen::Vector2d> grid;
  for (double x = -7; x <= 5; x += 1)
    for (double y = -1; y <= 3; y += 1) grid.push_back({x, y});
  return grid;
}

// Extra world control points: posts at s = 6 and 3 m (foot and 1.5 m up) on a 10.5 deg in-run,
// the edge, a marker on the landing slope; pixels from the truth camera plus 0.05 px noise.
std::vector<ControlPoint> FieldPoints(const CameraModel& camera) {
  const double a = 10.5 * M_PI / 180;
  std::vector<std::pair<std::string, Eigen::Vector2d>> world = {{"edge", {0, 0}}, {"landing", {4, -1.5}}, {"far_right", {4.5, 1.0}}};
  for (double s : {6.0, 3.0}) {
    const Eigen::Vector2d foot(-s * std::cos(a), s * std::sin(a));
    world.push_back({"post_s" + std::to_string(static_cast<int>(s)), foot});
    world.push_back({"post_s" + std::to_string(static_cast<int>(s)) + "_top", foot + Eigen::Vector2d(0, 1.5)});
  }
  cv::RNG rng(3);
  std::vector<ControlPoint> points;
  for (const auto& [label, w] : world) {
    ControlPoint p;
    p.label = label;
    p.position = w;
    p.pixel = camera.Project({w.x(), w.y(), 0}) + Eigen::Vector2d(rng.gaussian(0.05), rng.gaussian(0.05));
    points.push_back(p);
  }
  return points;
}

TEST(Calibrate, PointsAcrossTheFieldKeepTheWholeFieldWithin10mm) {
  for (double k1 : {0.0, -0.15}) {
    const FrameScene scene = StudyScene(k1);
    CalibrateOptions options = OptionsFor(scene);
    options.distortion = k1 != 0 ? DistortionModel::kK1 : DistortionModel::kNone;
    const cv::Mat image = testing::RenderFrameScene(scene);
    const auto tags = TagDetector().Detect(image);
    const auto result = CalibrateFromTags(tags, FieldPoints(scene.camera), image.cols, image.rows, options, "scene");
    const auto grid = FieldGrid();
    double worst = 0;
    for (const auto& w : grid) worst = std::max(worst, (result.calibration.ToWorld(scene.camera.Project({w.x(), w.y(), 0})) - w).norm());
    std::printf("k1 %.2f: tags + posts + edge: worst field error %.2f mm, rms over the field %.2f mm\n", k1, worst * 1000,
                WorldRms(result, scene.camera, grid) * 1000);
    EXPECT_LE(worst, 0.010);
    EXPECT_EQ(result.report.control_points, 16 + 7);
    // One tag set with world points: the joint fit, placed by the points, with its error field.
    EXPECT_EQ(result.report.extra["world_frame"]["placed_by"], "world points");
    EXPECT_FALSE(result.report.parameters.empty());
    ASSERT_TRUE(result.field.has_value());
    EXPECT_TRUE(result.report.extra.contains("error_field"));
  }
}

TEST(Calibrate, IntrinsicsPathMapsTheOffsetPlaneExactly) {
  FrameScene scene = StudyScene();
  CalibrateOptions options = OptionsFor(scene);
  options.plane_offset = 0.25;
  const cv::Mat image = testing::RenderFrameScene(scene);
  const auto tags = TagDetector().Detect(image);
  const auto with_camera = CalibrateFromTags(tags, {}, image.cols, image.rows, options, "scene", IntrinsicsOf(scene.camera), "intrinsics");
  const auto plain = CalibrateFromTags(tags, {}, image.cols, image.rows, options, "scene");
  ASSERT_TRUE(with_camera.calibration.camera().has_value());
  std::vector<Eigen::Vector2d> athlete = {{-5, 0.5}, {-3, 1.0}, {-1, 0.8}, {0, 0.3}, {2, 0.5}, {5, -0.5}};
  const double camera_error = WorldRms(with_camera, scene.camera, athlete, 0.25);
  const double plain_error = WorldRms(plain, scene.camera, athlete, 0.25);
  // The plain mapping magnifies the offset plane about the camera's foot point by D / (D - 0.25).
  const Eigen::Vector2d foot = scene.camera.Centre().head<2>();
  double predicted = 0;
  for (const auto& w : athlete) predicted += std::pow((w - foot).norm() * plain.report.plane_offset_scale_pct / 100, 2);
  predicted = std::sqrt(predicted / athlete.size());
  std::printf("offset plane 0.25 m: camera path %.2f mm, plain homography %.1f mm (report's %.2f %% predicts %.1f mm); "
              "scale error 0.5 m: %.1f mm (%.2f %%) at %.2f m (%s)\n",
              camera_error * 1000, plain_error * 1000, plain.report.plane_offset_scale_pct, predicted * 1000,
              with_camera.report.scale_error.horizontal_mm, with_camera.report.scale_error.horizontal_pct,
              with_camera.report.scale_error.camera_distance_m, with_camera.report.scale_error.distance_source.c_str());
  EXPECT_LE(camera_error, 0.005);
  EXPECT_GT(plain_error, 0.05);
  EXPECT_NEAR(plain_error, predicted, 0.1 * predicted);
  // 0.5 m in front of a plane 10 m away: 2 m * 0.5 / 9.5.
  EXPECT_NEAR(with_camera.report.scale_error.horizontal_mm, 2000 * 0.5 / 9.5, 1.0);
  EXPECT_NEAR(with_camera.report.scale_error.camera_distance_m, 10.0, 0.05);
  EXPECT_EQ(with_camera.report.scale_error.distance_source, "intrinsics");
}

TEST(Calibrate, IntrinsicsFileRoundTripAndObliqueViewDistance) {
  const CameraModel truth = testing::StudyCamera(-0.05);
  const auto dir = std::filesystem::temp_directory_path() / ("skjump_calib_test_" + std::to_string(::getpid()));
  std::filesystem::create_directories(dir);
  const auto path = dir / "intrinsics.yml";
  std::ofstream(path) << OpenCvIntrinsicsYaml(truth);
  const CameraModel loaded = LoadOpenCvIntrinsics(path, 640, 480);
  EXPECT_DOUBLE_EQ(loaded.fx, truth.fx);
  EXPECT_DOUBLE_EQ(loaded.cy, truth.cy);
  EXPECT_DOUBLE_EQ(loaded.k1, truth.k1);
  EXPECT_THROW(LoadOpenCvIntrinsics(path, 1280, 960), InputError);
  std::filesystem::remove_all(dir);

  // A camera turned 25 deg about the vertical: the homography alone gives the distance.
  CameraModel oblique = testing::StudyCamera();
  oblique.R = oblique.R * Eigen::AngleAxisd(25 * M_PI / 180, Eigen::Vector3d::UnitY()).toRotationMatrix();
  oblique.t = -oblique.R * Eigen::Vector3d(-3.0, 1.0, 8.0);
  FrameScene scene = testing::SceneWith(oblique);
  scene.origin = {-3.0, 0.2};
  CalibrateOptions options = OptionsFor(scene);
  const auto result = CalibrateScene(scene, options);
  std::printf("oblique view: distance %.2f m (%s), truth 8.00 m\n", result.report.scale_error.camera_distance_m,
              result.report.scale_error.distance_source.c_str());
  EXPECT_EQ(result.report.scale_error.distance_source, "homography");
  EXPECT_NEAR(result.report.scale_error.camera_distance_m, 8.0, 0.4);
}

TEST(Calibrate, IntrinsicsEstimatedFromSeveralViews) {
  const CameraModel truth = testing::StudyCamera();
  std::vector<ViewPoints> views;
  int index = 0;
  for (const auto& [ax, ay] : std::vector<std::pair<double, double>>{{25, 0}, {-25, 10}, {0, 30}, {15, -30}, {-20, -20}}) {
    // A camera 5 m from the frame's centre, looking at it from a direction turned by Q.
    CameraModel camera = truth;
    const Eigen::Matrix3d q = (Eigen::AngleAxisd(ax * M_PI / 180, Eigen::Vector3d::UnitX()) *
                               Eigen::AngleAxisd(ay * M_PI / 180, Eigen::Vector3d::UnitY())).toRotationMatrix();
    const Eigen::Vector3d target(1.0, 1.0, 0.0);
    camera.R = truth.R * q.transpose();
    camera.t = -camera.R * (target + q * Eigen::Vector3d(0, 0, 5));
    FrameScene scene = testing::SceneWith(camera);
    scene.origin = {0, 0};
    scene.seed = ++index;
    scene.noise_sigma = 1;
    ViewPoints view;
    view.source = "view" + std::to_string(index);
    for (const auto& p : FrameTagControlPoints(TagDetector().Detect(testing::RenderFrameScene(scene)), 0.5, 2.0, 0)) {
      view.plane.push_back(p.position);
      view.pixels.push_back(p.pixel);
    }
    views.push_back(view);
  }
  double rms = 0;
  const CameraModel estimated = EstimateIntrinsicsFromViews(views, 640, 480, &rms);
  std::printf("intrinsics from %zu views: fx %.1f fy %.1f (truth 525), cx %.1f cy %.1f, rms %.3f px\n", views.size(), estimated.fx,
              estimated.fy, estimated.cx, estimated.cy, rms);
  EXPECT_NEAR(estimated.fx, 525, 525 * 0.03);
  EXPECT_NEAR(estimated.cx, truth.cx, 15);
  EXPECT_LT(rms, 0.3);
}

TEST(Calibrate, TiltedFramePlacedByRotation) {
  FrameScene scene = StudyScene();
  scene.rotation_deg = 4;
  CalibrateOptions options = OptionsFor(scene);
  options.rotation_deg = 4;
  const auto result = CalibrateScene(scene, options);
  const double far = WorldRms(result, scene.camera, FarPoints());
  std::printf("frame tilted 4 deg: +-5 m error %.2f mm\n", far * 1000);
  EXPECT_LE(far, 0.02);
}

TEST(Calibrate, ClipAveragesGoodFramesAndSkipsBlurredAndHidden) {
  const auto dir = std::filesystem::temp_directory_path() / ("skjump_clip_test_" + std::to_string(::getpid()));
  std::filesystem::create_directories(dir);
  const auto clip = dir / "clip.avi";
  FrameScene scene = StudyScene();
  {
    cv::VideoWriter writer(clip.string(), cv::VideoWriter::fourcc('M', 'J', 'P', 'G'), 25, cv::Size(640, 480), false);
    ASSERT_TRUE(writer.isOpened());
    for (int i = 0; i < 8; ++i) {
      FrameScene frame = scene;
      frame.seed = 10 + i;
      if (i == 3) frame.blur_sigma = 1.5;
      if (i == 5) {
        const Eigen::Vector2d w = FrameSceneCorner(scene, 2, -1);
        const Eigen::Vector2d p = scene.camera.Project({w.x(), w.y(), 0});
        frame.occluder = cv::Rect(static_cast<int>(p.x()) - 4, static_cast<int>(p.y()) - 20, 20, 40);
      }
      writer.write(testing::RenderFrameScene(frame));
    }
  }
  CalibrationSources sources;
  sources.image = clip;
  const auto result = Calibrate(sources, OptionsFor(scene));
  std::filesystem::remove_all(dir);
  for (const auto& s : result.report.clip_skipped) std::printf("skipped %s\n", s.c_str());
  EXPECT_EQ(result.report.clip_frames_read, 8);
  EXPECT_EQ(result.report.clip_frames_used, 6);
  ASSERT_EQ(result.report.clip_skipped.size(), 2u);
  EXPECT_NE(result.report.clip_skipped[0].find("frame 3: tag"), std::string::npos);
  EXPECT_NE(result.report.clip_skipped[0].find("blurred"), std::string::npos);
  EXPECT_NE(result.report.clip_skipped[1].find("frame 5: tag 2"), std::string::npos);
  const double corners = WorldRms(result, scene.camera, FrameCorners(scene));
  std::printf("clip (MJPEG): frame corners %.2f mm, +-5 m %.2f mm\n", corners * 1000, WorldRms(result, scene.camera, FarPoints()) * 1000);
  EXPECT_LE(corners, 0.002);
}

TEST(Calibrate, BadInputIsRefusedWithAClearMessage) {
  const auto dir = std::filesystem::temp_directory_path() / ("skjump_bad_test_" + std::to_string(::getpid()));
  std::filesystem::create_directories(dir);
  // No tags: the message lists what was found and suggests the points file.
  cv::imwrite((dir / "blank.png").string(), cv::Mat(480, 640, CV_8U, cv::Scalar(128)));
  CalibrationSources sources;
  sources.image = dir / "blank.png";
  try {
    Calibrate(sources, CalibrateOptions());
    ADD_FAILURE() << "no error";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("tags found: none"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("--points"), std::string::npos) << e.what();
  }
  // Only tag 1 visible.
  FrameScene scene = StudyScene();
  scene.ids = {500, 1, 501, 502};  // other tag36h11 ids on three corners
  cv::imwrite((dir / "one.png").string(), testing::RenderFrameScene(scene));
  sources.image = dir / "one.png";
  try {
    Calibrate(sources, CalibrateOptions());
    ADD_FAILURE() << "no error";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("tags found: 1, 500, 501, 502"), std::string::npos) << e.what();
  }
  // Image of another size than the trial video.
  sources.image = dir / "blank.png";
  sources.video_size = Eigen::Vector2i(1280, 1024);
  sources.video_name = "video.mp4";
  try {
    Calibrate(sources, CalibrateOptions());
    ADD_FAILURE() << "no error";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("trial video video.mp4 is 1280x1024"), std::string::npos) << e.what();
  }
  std::filesystem::remove_all(dir);
  // Frame points without an origin.
  const FrameScene good = StudyScene();
  const cv::Mat image = testing::RenderFrameScene(good);
  EXPECT_THROW(CalibrateFromTags(TagDetector().Detect(image), {}, 640, 480, CalibrateOptions(), "scene"), UsageError);
}

// --distortion auto (the default) on rendered images of the frame: a lens with k1 -0.08 is
// fitted from the 16 tag corners alone, k1 -0.03 with the 7 field points too (the corners alone
// bend by about the corner noise then); a distortion-free lens is left without distortion.
TEST(Calibrate, AutoDistortionFitsARealLensAndLeavesAPerfectOneAlone) {
  for (const auto& [k1, field] : std::vector<std::pair<double, bool>>{{-0.08, false}, {-0.03, true}}) {
    const FrameScene scene = StudyScene(k1);
    const cv::Mat image = testing::RenderFrameScene(scene);
    const auto tags = TagDetector().Detect(image);
    const auto extra = field ? FieldPoints(scene.camera) : std::vector<ControlPoint>{};
    const auto automatic = CalibrateFromTags(tags, extra, image.cols, image.rows, OptionsFor(scene), "scene");
    CalibrateOptions none = OptionsFor(scene);
    none.distortion = DistortionModel::kNone;
    const auto plain = CalibrateFromTags(tags, extra, image.cols, image.rows, none, "scene");
    const double far = WorldRms(automatic, scene.camera, FarPoints()), plain_far = WorldRms(plain, scene.camera, FarPoints());
    if (field) {
      // Tags and world points go into the joint fit: the F-test there, the points' share of k1.
      ASSERT_GE(automatic.report.parameters.size(), 4u);
      const ParameterEstimate& k = automatic.report.parameters[3];
      double points_share = 0;
      for (const auto& [source, share] : k.share) points_share += source == "points" ? share : 0;
      std::printf("k1 %.2f + field points: joint fit k1 %.4f +- %.4f (%s, points' share %.2f); +-5 m error %.1f mm (none: %.1f mm)\n",
                  k1, k.value, k.sigma, k.note.c_str(), points_share, far * 1000, plain_far * 1000);
      EXPECT_TRUE(k.determined);
      EXPECT_GT(points_share, 0.3);
      EXPECT_NEAR(k.value, k1, 3 * k.sigma);
    } else {
      ASSERT_TRUE(automatic.report.distortion_test.has_value());
      const DistortionChoice& test = *automatic.report.distortion_test;
      std::printf("k1 %.2f: auto chose %s (|k1|/sigma %.1f, p %.2g, RMS %.3f -> %.3f px); +-5 m error %.1f mm (none: %.1f mm)\n", k1,
                  automatic.report.distortion.c_str(), test.significance(), test.p_k1, test.rms_none_px, test.rms_k1_px, far * 1000,
                  plain_far * 1000);
    }
    EXPECT_EQ(automatic.report.distortion, "k1");
    EXPECT_EQ(automatic.report.distortion_requested, "auto");
    EXPECT_LT(far, 0.5 * plain_far);
    EXPECT_LE(far, 0.020);
    // Forced off, the check's warning names the distortion.
    bool warned = false;
    for (const auto& w : plain.report.warnings) warned |= w.find("lens distortion") != std::string::npos;
    EXPECT_TRUE(warned);
  }
  int chose_none = 0;
  double worst_change = 0;
  const int draws = 5;
  for (int seed = 1; seed <= draws; ++seed) {
    FrameScene scene = StudyScene(0);
    scene.seed = 40 + seed;
    const auto result = CalibrateScene(scene, OptionsFor(scene));
    ASSERT_TRUE(result.report.distortion_test.has_value());
    chose_none += result.report.distortion == "none";
    if (result.report.distortion != "none") worst_change = std::max(worst_change, result.report.distortion_test->k1_field_difference_m);
    std::printf("k1 0, noise seed %d: auto chose %s (|k1|/sigma %.1f, p %.2g)\n", scene.seed, result.report.distortion.c_str(),
                result.report.distortion_test->significance(), result.report.distortion_test->p_k1);
    for (const auto& w : result.report.warnings) EXPECT_EQ(w.find("show lens distortion"), std::string::npos) << w;
  }
  std::printf("k1 0: none chosen in %d of %d rendered images\n", chose_none, draws);
  EXPECT_GE(chose_none, draws - 1);
  EXPECT_LE(worst_change, 0.001);
}

// --frame-position places the frame by the world position of a tag's centre: the same
// calibration as the origin pixel it implies.
TEST(Calibrate, FramePositionGivesTheCalibrationOfItsOriginPixel) {
  FrameScene scene = StudyScene();
  scene.rotation_deg = 3;
  const cv::Mat image = testing::RenderFrameScene(scene);
  const auto tags = TagDetector().Detect(image);
  for (int tag : {0, 2}) {
    CalibrateOptions options;
    options.rotation_deg = 3;
    options.frame_position = FrameSceneCorner(scene, tag, -1);  // the truth: tag `tag`'s centre
    options.frame_position_tag = tag;
    const auto by_frame = CalibrateFromTags(tags, {}, 640, 480, options, "scene");
    ASSERT_TRUE(by_frame.origin_px.has_value());
    const Eigen::Vector2d truth_origin = scene.camera.Project({0, 0, 0});
    std::printf("frame position of tag %d: origin at (%.3f, %.3f) px, truth (%.3f, %.3f); truth origin pixel maps to %.2f mm\n", tag,
                by_frame.origin_px->x(), by_frame.origin_px->y(), truth_origin.x(), truth_origin.y(),
                by_frame.calibration.ToWorld(truth_origin).norm() * 1000);
    EXPECT_LT(by_frame.calibration.ToWorld(truth_origin).norm(), 0.002);
    CalibrateOptions by_origin_options;
    by_origin_options.rotation_deg = 3;
    by_origin_options.origin_px = by_frame.origin_px;
    const auto by_origin = CalibrateFromTags(tags, {}, 640, 480, by_origin_options, "scene");
    double worst = 0;
    for (int u = 0; u < 640; u += 80)
      for (int v = 0; v < 480; v += 80)
        worst = std::max(worst, (by_frame.calibration.ToWorld({u, v}) - by_origin.calibration.ToWorld({u, v})).norm());
    EXPECT_LT(worst, 1e-6) << "tag " << tag;
    EXPECT_EQ(by_frame.report.extra["world_frame"]["placed_by"], "frame position");
  }
}

TEST(Calibrate, BadPlacementIsRefusedOrWarned) {
  const FrameScene scene = StudyScene();
  const cv::Mat image = testing::RenderFrameScene(scene);
  const auto tags = TagDetector().Detect(image);
  auto message = [&](const CalibrateOptions& options) -> std::string {
    try {
      CalibrateFromTags(tags, {}, 640, 480, options, "scene");
    } catch (const std::exception& e) {
      return e.what();
    }
    return "no error";
  };
  CalibrateOptions outside;
  outside.origin_px = Eigen::Vector2d(700, 100);
  EXPECT_NE(message(outside).find("--origin (700.0, 100.0) is outside the 640x480 calibration image"), std::string::npos) << message(outside);
  EXPECT_NE(message(outside).find("--frame-position"), std::string::npos);
  outside.placement_file = "trial.json";
  EXPECT_NE(message(outside).find("calibration.origin_px"), std::string::npos) << message(outside);
  CalibrateOptions both = OptionsFor(scene);
  both.frame_position = Eigen::Vector2d(-3, 0.2);
  EXPECT_NE(message(both).find("--origin and --frame-position are both given"), std::string::npos) << message(both);
  CalibrateOptions nan;
  nan.frame_position = Eigen::Vector2d(NAN, 1);
  EXPECT_NE(message(nan).find("--frame-position must be finite"), std::string::npos) << message(nan);
  CalibrateOptions bad_tag;
  bad_tag.frame_position = Eigen::Vector2d(-3, 0.2);
  bad_tag.frame_position_tag = 4;
  EXPECT_NE(message(bad_tag).find("--frame-position-tag is 4"), std::string::npos) << message(bad_tag);
  // A frame position putting the edge out of view is allowed, and said.
  CalibrateOptions far;
  far.frame_position = Eigen::Vector2d(-12, 0.2);
  const auto result = CalibrateFromTags(tags, {}, 640, 480, far, "scene");
  bool warned = false;
  for (const auto& w : result.report.warnings) warned |= w.find("world origin (the take-off edge) outside the image") != std::string::npos;
  EXPECT_TRUE(warned);
}

// A camera facing the plane, frame corners with 0.1 px errors (the corner accuracy of a real or
// synthetic image): the tiny perspective terms those errors create must not be read as an oblique
// view (they once put the camera 487 m away and the scale error at 0.1 % instead of 5.3 %).
TEST(Calibrate, CornerErrorsDoNotFakeAnObliqueView) {
  // The 16 tag corners detected in `skjump synth`'s default calib.png (camera 10 m away, facing
  // the plane; corners within about 0.1 px), u, v (px), world x, y (m).
  const double corners[16][4] = {
      {199.4921, 227.5005, -3.249882, 1.026619},
      {226.2519, 227.5011, -2.749882, 1.026619},
      {226.2458, 200.7564, -2.749882, 1.526619},
      {199.4962, 200.7601, -3.249882, 1.526619},
      {306.2430, 227.5059, -1.249882, 1.026619},
      {332.7578, 227.4973, -0.749882, 1.026619},
      {332.7507, 200.7560, -0.749882, 1.526619},
      {306.2441, 200.7556, -1.249882, 1.526619},
      {306.2392, 120.7391, -1.249882, 3.026619},
      {332.7598, 120.7582, -0.749882, 3.026619},
      {332.7481, 94.2563, -0.749882, 3.526619},
      {306.2619, 94.2361, -1.249882, 3.526619},
      {199.4991, 120.7473, -3.249882, 3.026619},
      {226.2559, 120.7513, -2.749882, 3.026619},
      {226.2223, 94.2442, -2.749882, 3.526619},
      {199.4908, 94.2519, -3.249882, 3.526619}};
  std::vector<ControlPoint> points;
  for (const auto& c : corners) {
    ControlPoint p;
    p.pixel = {c[0], c[1]};
    p.position = {c[2], c[3]};
    points.push_back(p);
  }
  const CalibrationResult result = CalibrateFromControlPoints(points, 640, 480, CalibrateOptions(), "test");
  EXPECT_EQ(result.report.scale_error.distance_source.rfind("assumed", 0), 0u) << result.report.scale_error.distance_source;
  EXPECT_NEAR(result.report.scale_error.horizontal_mm, 2000 * 0.5 / 9.5, 3);
  EXPECT_LT(result.report.extra["perspective_variation"].get<double>(), 0.01);
}

}  // namespace
}  // namespace skjump

namespace skjump {
namespace {

// Tags of a frame pose as a camera sees them (projected corners with noise, no rendering), the
// frame placed by tag 0's centre at `origin` (world X, Y), `dz` in front of the plane, tilted
// about its vertical axis by `tilt_deg`.
std::vector<TagDetection> ProjectedTags(const CameraModel& camera, const Eigen::Vector2d& origin, double dz, double tilt_deg,
                                        std::mt19937& rng) {
  std::normal_distribution<double> noise(0, 0.05);
  const Eigen::Matrix3d r = Eigen::AngleAxisd(tilt_deg * M_PI / 180, Eigen::Vector3d::UnitY()).toRotationMatrix();
  std::vector<TagDetection> tags;
  for (int id = 0; id < 4; ++id) {
    TagDetection tag;
    tag.id = id;
    const Eigen::Vector2d centre(id == 1 || id == 2 ? 2 : 0, id >= 2 ? 2 : 0);
    const Eigen::Vector2d offsets[4] = {{-0.25, -0.25}, {0.25, -0.25}, {0.25, 0.25}, {-0.25, 0.25}};
    for (int c = 0; c < 4; ++c) {
      const Eigen::Vector2d local = centre + offsets[c];
      const Eigen::Vector3d world = r * Eigen::Vector3d(local.x(), local.y(), 0) + Eigen::Vector3d(origin.x(), origin.y(), dz);
      tag.corners[c] = camera.Project(world) + Eigen::Vector2d(noise(rng), noise(rng));
    }
    tag.centre = (tag.corners[0] + tag.corners[2]) / 2;
    tags.push_back(tag);
  }
  return tags;
}

// The field calibration from a clip's still poses, placed by the origin pixel: the whole field
// within +-5 m is right to 25 mm, and the report carries the parameter table with sources.
TEST(CalibrateField, PosesAlongTheFieldPlacedByTheOrigin) {
  CameraModel truth = testing::StudyCamera(-0.05);
  std::mt19937 rng(5);
  const std::vector<std::tuple<double, double, double, double>> places = {
      {-1.0, 0.0, 0, 0}, {-6.5, 1.9, 0.15, 25}, {-5.0, 1.2, -0.1, -20}, {1.0, -1.0, 0.2, 30}, {3.0, -2.2, -0.15, -25}};
  std::vector<TagPose> poses;
  for (const auto& [x, y, dz, tilt] : places) poses.push_back({ProjectedTags(truth, {x, y}, dz, tilt, rng), 10, 20});
  CalibrateOptions options;
  options.origin_px = truth.Project({0, 0, 0});
  const CalibrationResult result = CalibrateField(poses, -1, {}, {}, 640, 480, options, "clip.mp4");
  double worst = 0;
  for (double x = -5; x <= 5.01; x += 1)
    for (double y = -2; y <= 2.51; y += 0.5)
      worst = std::max(worst, (result.calibration.ToWorld(truth.Project({x, y, 0})) - Eigen::Vector2d(x, y)).norm());
  EXPECT_LT(worst, 0.025);
  EXPECT_EQ(result.report.distortion, "k1");
  ASSERT_EQ(result.report.parameters.size(), 6u);
  EXPECT_TRUE(result.report.parameters[0].determined);  // f from the tilted poses
  EXPECT_NEAR(result.report.parameters[5].value, 10.0, 0.3);
  EXPECT_EQ(result.report.poses.size(), 5u);
  ASSERT_TRUE(result.field.has_value());
  EXPECT_GT(result.field->WorldSigmaAt(truth.Project({5, 0, 0})), 0);
  EXPECT_NEAR(result.report.poses[3].dz, 0.2 - std::sin(30 * M_PI / 180), 0.05);  // the centre of the frame turned about tag 0
  const std::string text = result.report.ToText();
  EXPECT_NE(text.find("parameters (joint fit):"), std::string::npos) << text;
  EXPECT_NE(text.find("tags pose"), std::string::npos) << text;
  const Json json = result.ToJson();
  EXPECT_TRUE(json["report"].contains("parameters"));
  EXPECT_EQ(json["report"]["parameters"][3]["name"], "k1");
  // The calibration file reloads to the same mapping.
  const PlaneCalibration reloaded = PlaneCalibration::FromJson(json, "calib.json");
  const Eigen::Vector2d pixel = truth.Project({4, -1, 0});
  EXPECT_LT((reloaded.ToWorld(pixel) - result.calibration.ToWorld(pixel)).norm(), 1e-6);
}

// One image plus straight lines (--lines): the joint fit through CalibrateFromTags.
TEST(CalibrateField, OneImagePlusLinesThroughCalibrateFromTags) {
  CameraModel truth = testing::StudyCamera(-0.05);
  std::mt19937 rng(6);
  const auto tags = ProjectedTags(truth, {-1, 0}, 0, 0, rng);
  CalibrateOptions options;
  options.origin_px = truth.Project({0, 0, 0});
  std::normal_distribution<double> noise(0, 0.2);
  for (const auto& [a, b] : std::vector<std::pair<Eigen::Vector3d, Eigen::Vector3d>>{
           {{-7.5, 3.0, 0}, {0, 0, 0}}, {{0, -0.3, 0}, {5.5, -3.0, 0}}, {{-6.6, -3.5, 0}, {-6.6, 5.5, 0}}, {{4.6, -3.5, 0}, {4.6, 5.5, 0}},
           {{-7.5, -3.2, 0}, {5.5, -3.2, 0}}, {{-7.5, 5.0, -30}, {5.5, 5.0, -30}}}) {
    PixelPolyline line{"line", "test", {}};
    for (int i = 0; i <= 40; ++i) {
      const Eigen::Vector2d p = truth.Project(a + (b - a) * (i / 40.0)) + Eigen::Vector2d(noise(rng), noise(rng));
      if (p.x() > 2 && p.y() > 2 && p.x() < 637 && p.y() < 477) line.pixels.push_back(p);
    }
    options.lines.push_back(line);
  }
  const CalibrationResult result = CalibrateFromTags(tags, {}, 640, 480, options, "frame.png");
  double worst = 0;
  for (double x = -5; x <= 5.01; x += 1)
    for (double y = -2; y <= 2.51; y += 0.5)
      worst = std::max(worst, (result.calibration.ToWorld(truth.Project({x, y, 0})) - Eigen::Vector2d(x, y)).norm());
  EXPECT_LT(worst, 0.025);
  ASSERT_FALSE(result.report.parameters.empty());
  EXPECT_EQ(result.report.parameters[3].share.front().first, "lines");
  EXPECT_EQ(result.report.control_points, 16);
  EXPECT_LT(result.report.rms_px, 0.2);
}

}  // namespace
}  // namespace skjump
