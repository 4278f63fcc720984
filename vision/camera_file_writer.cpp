#include "vision/camera_file_writer.h"

#include <fstream>
#include <stdexcept>

#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include "vision/cih_header.h"
#include "vision/cine_header.h"
#include "vision/packed_pixels.h"

namespace fs = std::filesystem;

namespace skjump {
namespace {

// One frame's samples packed at `bits` (row-major, all channels interleaved).
std::string PackedFrame(const cv::Mat& m, int bits) {
  cv::Mat wide;
  m.convertTo(wide, CV_16U);
  if (!wide.isContinuous()) wide = wide.clone();
  std::string bytes(PackedBytes(wide.total() * wide.channels(), bits), '\0');
  PackSamples(wide.ptr<uint16_t>(), wide.total() * wide.channels(), bits, reinterpret_cast<uint8_t*>(bytes.data()));
  return bytes;
}

// A BGR frame as the Bayer mosaic of `pattern` (the colour each photosite sees).
cv::Mat Mosaic(const cv::Mat& bgr, const std::string& pattern) {
  cv::Mat out(bgr.rows, bgr.cols, CV_MAKETYPE(bgr.depth(), 1));
  auto channel = [&](int y, int x) {  // index in BGR
    const char c = pattern[(y % 2) * 2 + (x % 2)];
    return c == 'B' ? 0 : c == 'G' ? 1 : 2;
  };
  for (int y = 0; y < bgr.rows; ++y)
    for (int x = 0; x < bgr.cols; ++x) {
      if (bgr.depth() == CV_16U) out.at<uint16_t>(y, x) = bgr.at<cv::Vec3w>(y, x)[channel(y, x)];
      else out.at<uint8_t>(y, x) = bgr.at<cv::Vec3b>(y, x)[channel(y, x)];
    }
  return out;
}

void WriteText(const fs::path& path, const std::string& text) {
  std::ofstream out(path, std::ios::binary);
  out << text;
  if (!out) throw std::runtime_error("cannot write " + path.string());
}

void WriteMraw(const std::function<cv::Mat(int)>& frame, int count, const CameraFileSpec& spec, const fs::path& stem) {
  const int bits = CameraFileBits(spec.format);
  std::ofstream out(fs::path(stem).replace_extension(".mraw"), std::ios::binary);
  CihHeader h;
  h.fps = spec.fps, h.frames = count, h.start_frame = spec.start_frame, h.color_bit = bits, h.effective_bit = bits;
  if (!spec.bayer.empty()) h.color_type = "Color", h.bayer = spec.bayer;
  for (int n = 0; n < count; ++n) {
    cv::Mat m = frame(n);
    if (!spec.bayer.empty()) m = Mosaic(m, spec.bayer);
    h.width = m.cols, h.height = m.rows;
    const std::string bytes = PackedFrame(m, bits);
    out.write(bytes.data(), static_cast<std::streamsize>(bytes.size()));
  }
  if (!out) throw std::runtime_error("cannot write " + stem.string() + ".mraw");
  fs::path header = stem;
  header.replace_extension(spec.xml_header ? ".cihx" : ".cih");
  WriteText(header, spec.xml_header ? CihxText(h) : CihText(h));
}

void WriteCine(const std::function<cv::Mat(int)>& frame, int count, const CameraFileSpec& spec, const fs::path& stem) {
  const cv::Mat first = frame(0);
  CineHeader h;
  h.first_image_no = spec.start_frame;
  h.image_count = static_cast<uint32_t>(count);
  h.width = first.cols, h.height = first.rows, h.bottom_up = true;
  h.bi_compression = spec.format == "cine" ? 1024 : 0;
  h.bit_count = 16;
  h.fps = spec.fps;
  h.real_bpp = spec.format == "cine" ? 12 : 16;
  const uint64_t image_bytes = h.ImageBytes();
  for (int n = 0; n < count; ++n) h.image_offsets.push_back(static_cast<int64_t>(CineFirstImageOffset(h.image_count) + n * (8 + image_bytes)));
  std::ofstream out(fs::path(stem).replace_extension(".cine"), std::ios::binary);
  const std::string head = CineHeaderBlob(h);
  out.write(head.data(), static_cast<std::streamsize>(head.size()));
  for (int n = 0; n < count; ++n) {
    cv::Mat m = n == 0 ? first : frame(n);
    cv::flip(m, m, 0);  // bottom-up rows
    const std::string bytes = PackedFrame(m, h.SampleBits());
    const uint32_t annotation[2] = {8, static_cast<uint32_t>(bytes.size())};
    out.write(reinterpret_cast<const char*>(annotation), 8);
    out.write(bytes.data(), static_cast<std::streamsize>(bytes.size()));
  }
  if (!out) throw std::runtime_error("cannot write " + stem.string() + ".cine");
}

}  // namespace

int CameraFileBits(const std::string& format) {
  if (format == "png" || format == "mraw8") return 8;
  if (format == "mraw10") return 10;
  if (format == "mraw12" || format == "cine") return 12;
  return 16;
}

bool IsCameraFileFormat(const std::string& f) {
  return f == "mraw8" || f == "mraw10" || f == "mraw12" || f == "mraw16" || f == "cine" || f == "cine16" || f == "tiff16" || f == "png";
}

bool CameraFileHoldsTiming(const std::string& format) { return format.rfind("mraw", 0) == 0 || format.rfind("cine", 0) == 0; }

fs::path CameraFileVideoPath(const fs::path& stem, const std::string& format) {
  if (format.rfind("mraw", 0) == 0) return fs::path(stem).replace_extension(".mraw");
  if (format.rfind("cine", 0) == 0) return fs::path(stem).replace_extension(".cine");
  return stem / (format == "png" ? "img_%05d.png" : "img_%05d.tif");
}

void WriteCameraFile(const std::function<cv::Mat(int)>& frame, int count, const CameraFileSpec& spec, const fs::path& stem) {
  if (!IsCameraFileFormat(spec.format)) throw std::invalid_argument("unknown camera file format " + spec.format);
  if (spec.format.rfind("mraw", 0) == 0) return WriteMraw(frame, count, spec, stem);
  if (spec.format.rfind("cine", 0) == 0) return WriteCine(frame, count, spec, stem);
  fs::create_directories(stem);
  for (int n = 0; n < count; ++n) {
    char name[32];
    std::snprintf(name, sizeof name, spec.format == "png" ? "img_%05d.png" : "img_%05d.tif", n);
    cv::Mat m = frame(n);
    if (spec.format == "png") m.convertTo(m, CV_8U);
    else m.convertTo(m, CV_16U);
    if (!cv::imwrite((stem / name).string(), m)) throw std::runtime_error("cannot write " + (stem / name).string());
  }
}

cv::Mat Widen8Bit(const cv::Mat& frame8, int bits) {
  if (bits <= 8) return frame8;
  cv::Mat wide;
  frame8.convertTo(wide, CV_16U, bits == 16 ? 257.0 : double(1 << (bits - 8)));
  return wide;
}

}  // namespace skjump
