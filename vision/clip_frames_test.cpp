// A camera-file calibration clip as calib's frame source: every frame once, in order, then the end;
// containers and single images are left to calib, folders and patterns of images are clips.
#include "vision/clip_frames.h"

#include <filesystem>
#include <unistd.h>

#include <gtest/gtest.h>
#include <opencv2/imgcodecs.hpp>

#include "vision/camera_file_writer.h"

namespace fs = std::filesystem;

namespace skjump {
namespace {

class ClipFramesTest : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() / ("skjump_clip_frames_" + std::to_string(::getpid()));
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }
  fs::path dir_;
};

TEST_F(ClipFramesTest, MrawFramesComeInOrderThenEnd) {
  CameraFileSpec spec;
  spec.format = "mraw8";
  spec.fps = 30;
  WriteCameraFile([](int n) { return cv::Mat(24, 32, CV_8UC1, cv::Scalar(40 + 50 * n)); }, 3, spec, dir_ / "clip");
  const auto clip = OpenCameraClip(dir_ / "clip.cih");
  ASSERT_TRUE(clip);
  EXPECT_EQ(clip->frames.count, 3);
  cv::Mat frame;
  for (int n = 0; n < 3; ++n) {
    ASSERT_TRUE(clip->frames.next(frame)) << n;
    EXPECT_EQ(frame.type(), CV_8UC1);
    EXPECT_EQ(frame.at<uchar>(5, 5), 40 + 50 * n);
  }
  EXPECT_FALSE(clip->frames.next(frame));
}

TEST_F(ClipFramesTest, ClassifiesClipsAndImages) {
  const cv::Mat image(24, 32, CV_8UC1, cv::Scalar(100));
  fs::create_directories(dir_ / "seq");
  for (int n = 0; n < 2; ++n) cv::imwrite((dir_ / "seq" / ("img_0000" + std::to_string(n) + ".tif")).string(), image);
  EXPECT_FALSE(IsCalibrationClipInput(dir_ / "seq" / "img_00000.tif"));  // a single image
  EXPECT_TRUE(IsCalibrationClipInput(dir_ / "seq"));
  EXPECT_TRUE(IsCalibrationClipInput(dir_ / "seq" / "img_%05d.tif"));
  EXPECT_TRUE(IsCalibrationClipInput(dir_ / "clip.mraw"));
  EXPECT_FALSE(IsCalibrationClipInput(dir_ / "missing.mp4"));
  EXPECT_FALSE(OpenCameraClip(dir_ / "seq" / "img_00000.tif"));
  const auto sequence = OpenCameraClip(dir_ / "seq" / "img_%05d.tif");  // no frame rate: not needed
  ASSERT_TRUE(sequence);
  EXPECT_EQ(sequence->frames.count, 2);
}

}  // namespace
}  // namespace skjump
