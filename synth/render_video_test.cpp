// The rendered video is faithful to the truth: marker centroids found by simple thresholding
// agree with CameraModel::Project, the barrier hides what LandmarkVisible says, noise is seeded,
// and video.mp4 decodes with the exact frame count and fps.
#include "synth/render_video.h"

#include <chrono>
#include <ctime>
#include <cstdio>
#include <filesystem>
#include <unistd.h>

#include <gtest/gtest.h>
#include <opencv2/videoio.hpp>

#include "core/landmarks.h"
#include "synth/render_athlete.h"
#include "synth/render_camera.h"
#include "synth/render_test_support.h"

namespace skjump {
namespace {

using render_test::BlobCentroid;
using render_test::FlightPose;
using render_test::InrunPose;

const InrunProfile& Hill() {
  static const InrunProfile hill = InrunProfile::Load(std::string(SKJUMP_SOURCE_DIR) + "/data/hills/hakuba_k90_takeoff.json");
  return hill;
}

RenderOptions Sharp(int width, int height) {
  RenderOptions o;
  o.width = width;
  o.height = height;
  o.noise_sigma = 0;
  o.exposure_s = 0;
  return o;
}

constexpr double kThreshold = 0.5 * (250 + 15);  // half-way between the marker's disc and ring

struct ErrorStats {
  double max = 0, sum2 = 0;
  int n = 0;
  void Add(double e) {
    max = std::max(max, e);
    sum2 += e * e;
    ++n;
  }
  double rms() const { return n ? std::sqrt(sum2 / n) : 0; }
};

// Marker centroid errors over every visible landmark of `poses`: binary (simple thresholding)
// and grey-weighted centroids of the thresholded blob.
struct MarkerStats {
  ErrorStats binary, weighted;
  int hidden = 0;
};
MarkerStats MarkerErrors(const FrameRenderer& renderer, const std::vector<BodyPose>& poses) {
  MarkerStats stats;
  for (const auto& pose : poses) {
    const cv::Mat image = renderer.RenderSharp(pose);
    for (size_t i = 0; i < pose.landmarks.size(); ++i) {
      const double ring = kMarkerRingFactor * renderer.MarkerRadiusPx(pose.landmarks[i]);
      if (!renderer.LandmarkVisible(pose.landmarks[i])) {
        ++stats.hidden;
        continue;
      }
      const Eigen::Vector2d truth = renderer.Project(pose.landmarks[i]);
      const auto binary = BlobCentroid(image, truth, ring, kThreshold);
      const auto weighted = BlobCentroid(image, truth, ring, kThreshold, true);
      EXPECT_TRUE(binary.has_value()) << kLandmarkNames[i] << " at " << truth.transpose();
      if (binary) stats.binary.Add((*binary - truth).norm());
      if (weighted) stats.weighted.Add((*weighted - truth).norm());
    }
  }
  return stats;
}

// Poses along the in-run and in the air, shifted by small irregular amounts so that the markers
// sample many sub-pixel phases.
std::vector<BodyPose> PoseSweep() {
  std::vector<BodyPose> poses;
  for (int k = 0; k < 12; ++k) {
    const double d = 0.0037 * k;
    poses.push_back(InrunPose(Hill(), 6.3 - 0.41 * k));
    poses.push_back(FlightPose(0.4 + 0.37 * k + d, 0.15 - 0.02 * k + 0.5 * d));
  }
  return poses;
}

TEST(RenderVideo, MarkerCentroidsMatchProjection) {
  struct Case {
    int width, height;
    double k1, plane_offset;
  };
  for (const Case& c : {Case{640, 480, 0, 0}, Case{640, 480, -0.1, 0}, Case{640, 480, 0.08, 0.2},
                        Case{1280, 1024, 0, 0}, Case{1280, 1024, -0.1, 0.2}}) {
    RenderOptions o = Sharp(c.width, c.height);
    o.plane_offset = c.plane_offset;
    const FrameRenderer renderer(DefaultSyntheticCamera(c.width, c.height, c.k1), Hill(), o);
    const MarkerStats stats = MarkerErrors(renderer, PoseSweep());
    const ErrorStats& binary = stats.binary;
    const ErrorStats& weighted = stats.weighted;
    const int hidden = stats.hidden;
    std::printf("[ centroid ] %dx%d k1=%+.2f offset=%.1f: %d markers (%d hidden): binary rms %.3f max %.3f px, "
                "weighted rms %.3f max %.3f px\n",
                c.width, c.height, c.k1, c.plane_offset, binary.n, hidden, binary.rms(), binary.max, weighted.rms(),
                weighted.max);
    EXPECT_GT(binary.n, 100);
    EXPECT_LT(binary.max, 0.3);
    EXPECT_LT(weighted.max, 0.3);
  }
}

TEST(RenderVideo, DistortionMovesMarkersWithTheCamera) {
  // With k1 the markers land where the distorted projection says, not where a pinhole would put
  // them: the error against the undistorted projection is several pixels near the image border.
  const RenderOptions o = Sharp(640, 480);
  const CameraModel distorted = DefaultSyntheticCamera(640, 480, -0.1);
  const CameraModel pinhole = DefaultSyntheticCamera(640, 480, 0);
  const FrameRenderer renderer(distorted, Hill(), o);
  const BodyPose pose = FlightPose(3.0, 0.0);
  const cv::Mat image = renderer.RenderSharp(pose);
  const Eigen::Vector3d tip(pose.landmarks[5].x(), pose.landmarks[5].y(), 0);
  const auto found = BlobCentroid(image, distorted.Project(tip), 6, kThreshold);
  ASSERT_TRUE(found.has_value());
  EXPECT_LT((*found - distorted.Project(tip)).norm(), 0.3);
  EXPECT_GT((*found - pinhole.Project(tip)).norm(), 3.0);
}

TEST(RenderVideo, BarrierHidesTheFeetOnTheInrun) {
  const RenderOptions with = Sharp(640, 480);
  RenderOptions without = with;
  without.barrier = false;
  const CameraModel camera = DefaultSyntheticCamera(640, 480);
  const FrameRenderer barrier(camera, Hill(), with), open(camera, Hill(), without);
  const BodyPose inrun = InrunPose(Hill(), 4.0);
  const auto v = barrier.VisibleLandmarks(inrun);
  EXPECT_TRUE(v[0] && v[1] && v[2]);      // shoulder, hip, knee above the barrier
  EXPECT_FALSE(v[3] || v[4] || v[6]);     // ankle, toe, ski tail behind it
  for (bool visible : open.VisibleLandmarks(inrun)) EXPECT_TRUE(visible);
  for (bool visible : barrier.VisibleLandmarks(FlightPose(2.5, 0.1))) EXPECT_TRUE(visible);
  // What LandmarkVisible calls hidden is really not drawn: no marker disc at the ankle.
  const cv::Mat image = barrier.RenderSharp(inrun);
  EXPECT_FALSE(BlobCentroid(image, barrier.Project(inrun.landmarks[3]), 3, 245).has_value());
  const cv::Mat open_image = open.RenderSharp(inrun);
  EXPECT_TRUE(BlobCentroid(open_image, open.Project(inrun.landmarks[3]), 3, kThreshold).has_value());
  // Outside the image: not visible.
  EXPECT_FALSE(barrier.LandmarkVisible({-9.0, 1.0}));
  // A point just clear of the barrier's end with its marker disc partly behind it: the point is
  // visible, the landmark (by default: its whole disc) is not.
  const CameraModel& cam = barrier.camera();
  const double zb = with.barrier_z;
  const Eigen::Vector2d end = cam.Project({0, with.barrier_height / 2, zb});  // barrier's end, mid-height
  const Eigen::Vector2d just_clear = cam.BackProjectToPlane(end + Eigen::Vector2d(1.5, 0), 0).head<2>();
  EXPECT_TRUE(barrier.LandmarkVisible(just_clear, 0));
  EXPECT_FALSE(barrier.LandmarkVisible(just_clear));
  const Eigen::Vector2d well_clear = cam.BackProjectToPlane(end + Eigen::Vector2d(6, 0), 0).head<2>();
  EXPECT_TRUE(barrier.LandmarkVisible(well_clear));
}

TEST(RenderVideo, MotionBlurKeepsTheCentroidAtTheFrameTime) {
  RenderOptions o = Sharp(640, 480);
  o.exposure_s = 1.0 / 250;  // 10 cm of motion at 25 m/s: about 5 px of blur
  const FrameRenderer renderer(DefaultSyntheticCamera(640, 480), Hill(), o);
  const PoseFunction moving = render_test::MovingPose(Hill(), 25);
  ErrorStats stats;
  for (double t : {-0.2, -0.13, 0.05, 0.12}) {
    const cv::Mat image = renderer.RenderFrame(moving, t, 0);
    const BodyPose pose = moving(t);
    for (size_t i = 0; i < 3; ++i) {  // shoulder, hip, knee: visible throughout
      const Eigen::Vector2d truth = renderer.Project(pose.landmarks[i]);
      const auto found = BlobCentroid(image, truth, 8, kThreshold);
      ASSERT_TRUE(found.has_value());
      stats.Add((*found - truth).norm());
    }
  }
  std::printf("[ blur ] 4 ms exposure: centroid rms %.3f max %.3f px\n", stats.rms(), stats.max);
  EXPECT_LT(stats.max, 0.3);
  // The blur is real: the sharp frame differs from the blurred one.
  RenderOptions sharp = o;
  sharp.exposure_s = 0;
  const cv::Mat a = renderer.RenderFrame(moving, -0.13, 0);
  const cv::Mat b = FrameRenderer(DefaultSyntheticCamera(640, 480), Hill(), sharp).RenderFrame(moving, -0.13, 0);
  EXPECT_GT(cv::norm(a, b, cv::NORM_L1), 1000.0);
}

TEST(RenderVideo, NoiseIsGaussianAndSeeded) {
  RenderOptions o = Sharp(640, 480);
  o.noise_sigma = 2.0;
  const CameraModel camera = DefaultSyntheticCamera(640, 480);
  const FrameRenderer renderer(camera, Hill(), o);
  const PoseFunction pose = render_test::MovingPose(Hill(), 24);
  const cv::Mat a = renderer.RenderFrame(pose, -0.1, 7), b = renderer.RenderFrame(pose, -0.1, 7);
  EXPECT_EQ(cv::norm(a, b, cv::NORM_INF), 0.0);
  const cv::Mat c = renderer.RenderFrame(pose, -0.1, 8);
  EXPECT_GT(cv::norm(a, c, cv::NORM_L1), 1e5);
  o.seed = 2;
  const cv::Mat d = FrameRenderer(camera, Hill(), o).RenderFrame(pose, -0.1, 7);
  EXPECT_GT(cv::norm(a, d, cv::NORM_L1), 1e5);
  // The difference to the noise-free frame has the requested standard deviation.
  RenderOptions clean = o;
  clean.noise_sigma = 0;
  cv::Mat diff;
  cv::subtract(d, FrameRenderer(camera, Hill(), clean).RenderFrame(pose, -0.1, 7), diff, cv::noArray(), CV_32F);
  cv::Scalar mean, stddev;
  cv::meanStdDev(diff.reshape(1), mean, stddev);
  EXPECT_NEAR(stddev[0], 2.0, 0.1);  // rounding to 8 bits adds about 0.08 in quadrature
  EXPECT_NEAR(mean[0], 0.0, 0.05);
}

struct TempDir {
  std::filesystem::path path;
  TempDir() {
    path = std::filesystem::temp_directory_path() / ("skjump_render_test_" + std::to_string(::getpid()) + "_" +
                                                     std::to_string(std::chrono::steady_clock::now().time_since_epoch().count()));
    std::filesystem::create_directories(path);
  }
  ~TempDir() { std::filesystem::remove_all(path); }
};

std::string RunCommand(const std::string& command) {
  std::string out;
  if (FILE* pipe = popen(command.c_str(), "r")) {
    char buffer[256];
    while (fgets(buffer, sizeof buffer, pipe)) out += buffer;
    pclose(pipe);
  }
  return out;
}

struct DecodedCheck {
  std::string codec;
  ErrorStats errors;
  std::string probe;
  double kilobytes = 0;
};

// Writes a 60-frame video with the given fourcc ("" = default) and measures the marker centroids
// in the decoded frames (noise, blur and compression) against the truth.
DecodedCheck WriteAndDecode(const std::string& fourcc) {
  TempDir dir;
  RenderOptions o;  // defaults: noise 2, 1 ms exposure
  o.fourcc = fourcc;
  const CameraModel camera = DefaultSyntheticCamera(o.width, o.height);
  const PoseFunction pose = render_test::MovingPose(Hill(), 24);
  std::vector<double> times;
  for (int n = 0; n < 60; ++n) times.push_back(-0.2 + n / o.fps);
  const auto path = dir.path / "video.mp4";
  const VideoReport report = RenderVideo(pose, times, camera, Hill(), o, path);
  DecodedCheck check;
  check.codec = report.codec;
  EXPECT_EQ(report.frames, 60);
  EXPECT_TRUE(std::filesystem::exists(path));
  if (!std::filesystem::exists(path)) return check;
  check.kilobytes = std::filesystem::file_size(path) / 1e3;
  EXPECT_EQ(std::distance(std::filesystem::directory_iterator(dir.path), {}), 1);  // no temporary left

  cv::VideoCapture capture(path.string(), cv::CAP_FFMPEG);
  EXPECT_TRUE(capture.isOpened());
  EXPECT_EQ(capture.get(cv::CAP_PROP_FRAME_COUNT), 60);
  EXPECT_DOUBLE_EQ(capture.get(cv::CAP_PROP_FPS), 240.0);
  EXPECT_EQ(capture.get(cv::CAP_PROP_FRAME_WIDTH), 640);
  EXPECT_EQ(capture.get(cv::CAP_PROP_FRAME_HEIGHT), 480);
  const FrameRenderer renderer(camera, Hill(), o);
  cv::Mat frame;
  int decoded = 0;
  while (capture.read(frame)) {
    const BodyPose truth = pose(times[decoded]);
    for (size_t i = 0; i < truth.landmarks.size(); ++i) {
      const double ring = kMarkerRingFactor * renderer.MarkerRadiusPx(truth.landmarks[i]);
      if (!renderer.LandmarkVisible(truth.landmarks[i])) continue;  // as truth/frames.csv says
      const Eigen::Vector2d p = renderer.Project(truth.landmarks[i]);
      const auto found = BlobCentroid(frame, p, ring, kThreshold);
      EXPECT_TRUE(found.has_value()) << "frame " << decoded << " " << kLandmarkNames[i];
      if (found) check.errors.Add((*found - p).norm());
    }
    ++decoded;
  }
  EXPECT_EQ(decoded, 60);
  if (std::filesystem::exists("/usr/bin/ffprobe"))
    check.probe = RunCommand("/usr/bin/ffprobe -v error -count_frames -select_streams v:0 -show_entries "
                             "stream=codec_name,r_frame_rate,nb_read_frames -of csv=p=0 '" + path.string() + "'");
  std::printf("[ video ] %s: %.0f kB for 60 frames, decoded marker centroids: %d markers, rms %.3f max %.3f px; "
              "ffprobe: %s",
              check.codec.c_str(), check.kilobytes, check.errors.n, check.errors.rms(), check.errors.max,
              check.probe.empty() ? "-\n" : check.probe.c_str());
  return check;
}

TEST(RenderVideo, DefaultVideoDecodesWithExactFramesAndFpsAndKeepsMarkers) {
  const DecodedCheck check = WriteAndDecode("");
  EXPECT_EQ(check.codec, "MJPG");
  EXPECT_GT(check.errors.n, 200);
  EXPECT_LT(check.errors.max, 0.3);
  if (!check.probe.empty()) {
    EXPECT_EQ(check.probe, "mjpeg,240/1,60\n");
  }
}

TEST(RenderVideo, OtherCodecsDecodeWithExactFramesAndFps) {
  // H.264 and MPEG-4 part 2 for comparison (and as fallbacks): frame count and fps exact; their
  // compression costs marker accuracy (reported, asserted loosely).
  for (const auto& [fourcc, name] : {std::pair{"avc1", "h264"}, std::pair{"mp4v", "mpeg4"}}) {
    const DecodedCheck check = WriteAndDecode(fourcc);
    EXPECT_EQ(check.codec, fourcc);
    EXPECT_GT(check.errors.n, 200);
    EXPECT_LT(check.errors.max, 0.6);
    if (!check.probe.empty()) {
      EXPECT_EQ(check.probe, std::string(name) + ",240/1,60\n");
    }
  }
}

}  // namespace
}  // namespace skjump
