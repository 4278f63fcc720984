// Camera files: the writers and readers of MRAW (.cih/.cihx), CINE and image sequences agree
// sample for sample, the header's metadata reaches VideoInfo, and broken files are refused.
#include <filesystem>
#include <fstream>
#include <random>
#include <unistd.h>

#include <gtest/gtest.h>
#include <opencv2/imgproc.hpp>

#include "core/error.h"
#include "vision/camera_file_source.h"
#include "vision/camera_file_writer.h"
#include "vision/cih_header.h"
#include "vision/packed_pixels.h"
#include "vision/video_reader.h"

namespace fs = std::filesystem;

namespace skjump {
namespace {

class CameraFileTest : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() / ("skjump_camera_file_" + std::to_string(::getpid()));
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }

  // Frame n: random samples below 2^bits (seeded by n), with n written into the first sample.
  static cv::Mat Samples(int n, int bits, int channels = 1) {
    cv::Mat m(24, 32, CV_16UC(channels));
    std::mt19937 rng(static_cast<unsigned>(n + 7));
    std::uniform_int_distribution<int> value(0, (1 << bits) - 1);
    for (int i = 0; i < m.rows * m.cols * channels; ++i) m.ptr<uint16_t>()[i] = static_cast<uint16_t>(value(rng));
    m.ptr<uint16_t>()[0] = static_cast<uint16_t>(n);
    return m;
  }

  static bool Equal(const cv::Mat& a, const cv::Mat& b) {
    cv::Mat a16, b16;
    a.convertTo(a16, CV_16U), b.convertTo(b16, CV_16U);
    return a16.size() == b16.size() && a16.channels() == b16.channels() && cv::norm(a16, b16, cv::NORM_INF) == 0;
  }

  fs::path dir_;
};

TEST(PackedPixels, RoundTripsEveryDepth) {
  for (int bits : {8, 10, 12, 16}) {
    std::vector<uint16_t> in(37), out(37);
    for (size_t i = 0; i < in.size(); ++i) in[i] = static_cast<uint16_t>((i * 977 + 13) % (1u << bits));
    std::vector<uint8_t> packed(PackedBytes(in.size(), bits));
    PackSamples(in.data(), in.size(), bits, packed.data());
    UnpackSamples(packed.data(), in.size(), bits, out.data());
    EXPECT_EQ(in, out) << bits << " bits";
  }
  // 12 bits, most significant bit first: 0xABC, 0xDEF -> AB CD EF.
  const uint16_t two[2] = {0xABC, 0xDEF};
  uint8_t bytes[3];
  PackSamples(two, 2, 12, bytes);
  EXPECT_EQ(bytes[0], 0xAB);
  EXPECT_EQ(bytes[1], 0xCD);
  EXPECT_EQ(bytes[2], 0xEF);
}

TEST_F(CameraFileTest, EveryFormatReadsBackSampleForSampleWithItsHeader) {
  struct Case {
    std::string format;
    bool xml;
  };
  for (const Case& c : {Case{"mraw8", false}, Case{"mraw10", true}, Case{"mraw12", false}, Case{"mraw12", true},
                        Case{"mraw16", false}, Case{"cine", false}, Case{"cine16", false}, Case{"tiff16", false}, Case{"png", false}}) {
    const int bits = CameraFileBits(c.format);
    CameraFileSpec spec;
    spec.format = c.format, spec.fps = 5000, spec.start_frame = -4, spec.xml_header = c.xml;
    const fs::path stem = dir_ / (c.format + (c.xml ? "x" : ""));
    WriteCameraFile([&](int n) { return Samples(n, bits); }, 6, spec, stem);
    const fs::path path = CameraFileVideoPath(stem, c.format);
    auto source = OpenCameraFile(path);
    ASSERT_TRUE(source) << path;
    const CameraFileInfo& info = source->info();
    EXPECT_EQ(info.width, 32);
    EXPECT_EQ(info.height, 24);
    EXPECT_EQ(info.frames, 6);
    EXPECT_EQ(info.bit_depth, bits) << c.format;
    const bool raw = c.format.rfind("mraw", 0) == 0 || c.format.rfind("cine", 0) == 0;
    EXPECT_EQ(info.fps, raw ? 5000 : 0) << c.format;
    EXPECT_EQ(info.start_frame.value_or(99), raw ? -4 : 99) << c.format;
    for (int n : {5, 0, 3}) EXPECT_TRUE(Equal(source->Read(n), Samples(n, bits))) << c.format << " frame " << n;
  }
}

TEST_F(CameraFileTest, VideoReaderTakesFpsTriggerAndBitDepthFromTheHeaderAndWindowsTo8Bit) {
  CameraFileSpec spec;
  spec.format = "mraw12", spec.fps = 2000, spec.start_frame = -3;
  // A dim 12-bit clip: levels 400..1400 of 4095.
  const auto frame = [](int n) {
    cv::Mat m(24, 32, CV_16UC1);
    for (int y = 0; y < m.rows; ++y)
      for (int x = 0; x < m.cols; ++x) m.at<uint16_t>(y, x) = static_cast<uint16_t>(400 + (x * 1000) / 31 + n);
    return m;
  };
  WriteCameraFile(frame, 10, spec, dir_ / "clip");
  VideoReader reader(dir_ / "clip.mraw", 0, VideoReader::Pixels::kGray);
  EXPECT_EQ(reader.info().format, "mraw");
  EXPECT_DOUBLE_EQ(reader.info().fps, 2000);
  EXPECT_TRUE(reader.info().FpsFromHeader());
  EXPECT_EQ(reader.info().bit_depth, 12);
  EXPECT_EQ(reader.info().TriggerFrame().value_or(0), 3);
  EXPECT_EQ(reader.CountFrames(), 10);
  ASSERT_TRUE(reader.info().contrast);
  EXPECT_NEAR(reader.info().contrast->lo, 400, 10);
  EXPECT_NEAR(reader.info().contrast->hi, 1409, 10);
  const cv::Mat& f = reader.Frame(7);
  ASSERT_EQ(f.type(), CV_8UC1);
  double lo = 0, hi = 0;
  cv::minMaxLoc(f, &lo, &hi);
  EXPECT_LE(lo, 2);     // the dim clip fills the 8-bit range
  EXPECT_GE(hi, 250);
  VideoReader fixed(dir_ / "clip.cih", 480, VideoReader::Pixels::kColor);  // the header named, an override
  EXPECT_DOUBLE_EQ(fixed.info().fps, 480);
  EXPECT_EQ(fixed.Frame(0).type(), CV_8UC3);
}

TEST_F(CameraFileTest, BayerMraWIsDemosaicedToColour) {
  CameraFileSpec spec;
  spec.format = "mraw8", spec.bayer = "GRBG";
  const cv::Mat bgr(24, 32, CV_8UC3, cv::Scalar(40, 120, 200));
  WriteCameraFile([&](int) { return bgr; }, 2, spec, dir_ / "colour");
  auto source = OpenCameraFile(dir_ / "colour.mraw");
  ASSERT_TRUE(source->info().color);
  const cv::Mat out = source->Read(1);
  ASSERT_EQ(out.type(), CV_8UC3);
  const cv::Vec3b centre = out.at<cv::Vec3b>(12, 16);
  EXPECT_NEAR(centre[0], 40, 2);
  EXPECT_NEAR(centre[1], 120, 2);
  EXPECT_NEAR(centre[2], 200, 2);
}

TEST_F(CameraFileTest, RandomAccessIsByOffsetWithoutDecodingTheFramesBefore) {
  CameraFileSpec spec;
  spec.format = "cine";
  WriteCameraFile([&](int n) { return Samples(n, 12); }, 40, spec, dir_ / "long");
  VideoReader reader(dir_ / "long.cine", 0, VideoReader::Pixels::kGray, 0);  // no cache at all
  for (int n : {39, 2, 25, 0, 39}) EXPECT_TRUE(reader.HasFrame(n));
  auto source = OpenCameraFile(dir_ / "long.cine");
  for (int n : {39, 2, 25}) EXPECT_EQ(source->Read(n).at<uint16_t>(0, 0), n);
  EXPECT_EQ(reader.seeks(), 0);
  EXPECT_EQ(reader.rereads(), 0);
}

// The message of the InputError `f` throws ("" when it throws none).
template <typename F>
std::string ErrorOf(F f) {
  try {
    f();
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

TEST_F(CameraFileTest, TruncatedOversizedAndUnknownDepthFilesAreRefusedNamingTheFile) {
  CameraFileSpec spec;
  spec.format = "mraw12";
  WriteCameraFile([&](int n) { return Samples(n, 12); }, 5, spec, dir_ / "cut");
  fs::resize_file(dir_ / "cut.mraw", fs::file_size(dir_ / "cut.mraw") - 100);
  std::string e = ErrorOf([&] { VideoReader(dir_ / "cut.mraw"); });
  EXPECT_NE(e.find("cut.mraw"), std::string::npos) << e;
  EXPECT_NE(e.find("truncated"), std::string::npos) << e;

  WriteCameraFile([&](int n) { return Samples(n, 12); }, 5, spec, dir_ / "long");
  std::ofstream(dir_ / "long.mraw", std::ios::app) << std::string(4000, 'x');
  e = ErrorOf([&] { VideoReader(dir_ / "long.mraw"); });
  EXPECT_NE(e.find("disagrees"), std::string::npos) << e;

  WriteCameraFile([&](int n) { return Samples(n, 12); }, 5, spec, dir_ / "deep");
  std::string text = ReadFileBytes(dir_ / "deep.cih");
  text.replace(text.find("Color Bit : 12"), 14, "Color Bit : 14");
  std::ofstream(dir_ / "deep.cih") << text;
  e = ErrorOf([&] { VideoReader(dir_ / "deep.mraw"); });
  EXPECT_NE(e.find("deep.cih"), std::string::npos) << e;
  EXPECT_NE(e.find("bit depth 14"), std::string::npos) << e;

  fs::remove(dir_ / "deep.cih");
  e = ErrorOf([&] { VideoReader(dir_ / "deep.mraw"); });
  EXPECT_NE(e.find("no header"), std::string::npos) << e;

  spec.format = "cine";
  WriteCameraFile([&](int n) { return Samples(n, 12); }, 5, spec, dir_ / "cut");
  fs::resize_file(dir_ / "cut.cine", fs::file_size(dir_ / "cut.cine") - 10);
  e = ErrorOf([&] { VideoReader(dir_ / "cut.cine"); });
  EXPECT_NE(e.find("cut.cine"), std::string::npos) << e;
  EXPECT_NE(e.find("truncated"), std::string::npos) << e;
}

TEST_F(CameraFileTest, SequenceGapIsRefusedOrBridgedAndReported) {
  CameraFileSpec spec;
  spec.format = "png";
  WriteCameraFile([&](int n) { return Samples(n, 8); }, 8, spec, dir_ / "seq");
  fs::remove(dir_ / "seq" / "img_00003.png");
  fs::remove(dir_ / "seq" / "img_00004.png");
  std::string e = ErrorOf([&] { VideoReader(dir_ / "seq", 240); });
  EXPECT_NE(e.find("gap"), std::string::npos) << e;
  EXPECT_NE(e.find("--allow-gaps"), std::string::npos) << e;
  EXPECT_NE(e.find("3-4"), std::string::npos) << e;
  CameraFileOptions bridge;
  bridge.allow_gaps = true;
  e = ErrorOf([&] { VideoReader(dir_ / "seq", 0, VideoReader::Pixels::kGray, size_t(1) << 20, bridge); });
  EXPECT_NE(e.find("--fps"), std::string::npos) << e;  // a sequence states no frame rate

  VideoReader reader(dir_ / "seq" / "img_%05d.png", 240, VideoReader::Pixels::kGray, size_t(1) << 20, bridge);
  EXPECT_EQ(reader.CountFrames(), 8);  // numbers 0-7, the gap filled
  ASSERT_EQ(reader.issues().size(), 1u);
  EXPECT_EQ(reader.issues()[0].kind, "dropped");
  EXPECT_EQ(reader.issues()[0].frame, 3);
  EXPECT_TRUE(Equal(reader.Frame(4), Samples(2, 8)));
  EXPECT_TRUE(Equal(reader.Frame(5), Samples(5, 8)));
}

}  // namespace
}  // namespace skjump
