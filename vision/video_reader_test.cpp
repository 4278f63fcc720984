#include "vision/video_reader.h"

#include <filesystem>
#include <fstream>
#include <unistd.h>

#include <gtest/gtest.h>
#include <opencv2/imgproc.hpp>
#include <opencv2/videoio.hpp>

#include "core/error.h"

namespace fs = std::filesystem;

namespace skjump {
namespace {

class VideoReaderTest : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() / ("skjump_video_reader_" + std::to_string(::getpid()));
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }

  // A clip whose frame n shows the number n as a bar pattern (so frames are tellable apart),
  // with frame `repeat` (if >= 0) written twice.
  fs::path WriteClip(int frames, int repeat = -1, const char* codec = "MJPG", const char* name = "clip.avi") {
    const fs::path path = dir_ / name;
    cv::VideoWriter writer(path.string(), cv::CAP_FFMPEG, cv::VideoWriter::fourcc(codec[0], codec[1], codec[2], codec[3]), 240,
                           cv::Size(160, 120));
    EXPECT_TRUE(writer.isOpened());
    for (int n = 0; n < frames; ++n) {
      const cv::Mat frame = Pattern(n);
      writer.write(frame);
      if (n == repeat) writer.write(frame);
    }
    return path;
  }

  static cv::Mat Pattern(int n) {
    cv::Mat frame(120, 160, CV_8UC3, cv::Scalar(30, 30, 30));
    for (int bit = 0; bit < 8; ++bit)
      if (n & (1 << bit)) cv::rectangle(frame, cv::Rect(10 + bit * 18, 20, 14, 80), cv::Scalar(230, 230, 230), cv::FILLED);
    return frame;
  }

  // Which number a decoded frame shows.
  static int Number(const cv::Mat& frame) {
    cv::Mat grey;
    if (frame.channels() == 3)
      cv::cvtColor(frame, grey, cv::COLOR_BGR2GRAY);
    else
      grey = frame;
    int n = 0;
    for (int bit = 0; bit < 8; ++bit)
      if (grey.at<uint8_t>(60, 17 + bit * 18) > 128) n |= 1 << bit;
    return n;
  }

  fs::path dir_;
};

TEST_F(VideoReaderTest, CountsFramesAndReadsFpsOrOverride) {
  const fs::path path = WriteClip(40);
  VideoReader reader(path);
  EXPECT_EQ(reader.info().width, 160);
  EXPECT_EQ(reader.info().height, 120);
  EXPECT_NEAR(reader.info().container_fps, 240, 1e-6);
  EXPECT_EQ(reader.CountFrames(), 40);
  EXPECT_FALSE(reader.truncated());
  EXPECT_TRUE(reader.issues().empty());
  VideoReader override(path, 1000);
  EXPECT_NEAR(override.info().fps, 1000, 1e-9);
  EXPECT_NEAR(override.TimeOf(10), 0.01, 1e-12);
}

TEST_F(VideoReaderTest, StepsForwardAndBackwardExactlyEvenWithoutCache) {
  const fs::path path = WriteClip(60);
  // A cache of about three frames forces seeks (verified by timestamps) when stepping back.
  VideoReader reader(path, 0, VideoReader::Pixels::kGray, 3 * 160 * 120);
  for (int n = 0; n < 60; n += 7) EXPECT_EQ(Number(reader.Frame(n)), n) << n;
  for (int n = 59; n >= 0; --n) EXPECT_EQ(Number(reader.Frame(n)), n) << n;
  for (int n : {31, 2, 58, 0, 45, 44, 46}) EXPECT_EQ(Number(reader.Frame(n)), n) << n;
  EXPECT_GT(reader.seeks() + reader.rereads(), 0);
  EXPECT_THROW(reader.Frame(60), InputError);
  EXPECT_FALSE(reader.HasFrame(-1));
}

TEST_F(VideoReaderTest, ReportsAPixelIdenticalRepeatedFrame) {
  const fs::path path = WriteClip(20, 7);
  VideoReader reader(path);
  reader.CountFrames();
  bool found = false;
  for (const auto& issue : reader.issues())
    if (issue.kind == "duplicate_image" && issue.frame == 8) found = true;
  EXPECT_TRUE(found);
}

TEST_F(VideoReaderTest, TextFileNamedMp4IsAClearInputError) {
  const fs::path path = dir_ / "notes.mp4";
  std::ofstream(path) << "this is not a video\n";
  try {
    VideoReader reader(path);
    FAIL() << "no error";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("notes.mp4"), std::string::npos);
  }
  EXPECT_THROW(VideoReader(dir_ / "missing.mp4"), InputError);
}

TEST_F(VideoReaderTest, TruncatedFileKeepsItsReadableFrames) {
  const fs::path path = WriteClip(80);
  // An AVI cut in the middle: the frames before the cut still decode.
  const auto size = fs::file_size(path);
  fs::resize_file(path, size / 2);
  VideoReader reader(path);
  const int frames = reader.CountFrames();
  EXPECT_GT(frames, 10);
  EXPECT_LT(frames, 80);
  EXPECT_TRUE(reader.truncated());
  for (int n = 0; n < frames; n += 5) EXPECT_EQ(Number(reader.Frame(n)), n);
}

}  // namespace
}  // namespace skjump
