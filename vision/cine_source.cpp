#include "vision/cine_source.h"

#include <cstring>
#include <fstream>

#include <opencv2/core.hpp>

#include "core/error.h"
#include "vision/cine_header.h"
#include "vision/packed_pixels.h"

namespace fs = std::filesystem;

namespace skjump {
namespace {

std::string ReadPrefix(std::ifstream& in, uint64_t bytes) {
  std::string b(bytes, '\0');
  in.clear();
  in.seekg(0);
  in.read(b.data(), static_cast<std::streamsize>(bytes));
  b.resize(static_cast<size_t>(in.gcount()));
  return b;
}

class CineSource : public CameraFileSource {
 public:
  explicit CineSource(const fs::path& path) : path_(path) {
    std::error_code ec;
    const uint64_t size = fs::file_size(path, ec);
    if (ec) throw InputError(path.string(), "", "no such CINE file", "check the path");
    in_.open(path, std::ios::binary);
    if (!in_) throw InputError(path.string(), "", "cannot be opened", "check its permissions");
    const std::string first = ReadPrefix(in_, 44);
    const uint64_t need = CineHeaderBytes(first);
    if (need == 0) throw InputError(path.string(), "CINEFILEHEADER", "does not start with the 'CI' signature", "is this a Phantom .cine?");
    header_ = ParseCineHeader(ReadPrefix(in_, std::min<uint64_t>(need, size)), size, path.string());
    info_.format = "cine";
    info_.header = path;
    info_.width = header_.width, info_.height = header_.height, info_.frames = static_cast<int>(header_.image_count);
    info_.fps = header_.fps;
    info_.bit_depth = header_.SignificantBits();
    info_.color = header_.compression == 2 || header_.Channels() == 3;
    info_.start_frame = header_.first_image_no;
    info_.from_header = {"bit_depth", "size", "frames", "start_frame"};
    if (header_.fps > 0) info_.from_header.insert(info_.from_header.begin(), "fps");
    buffer_.resize(header_.ImageBytes());
  }

  cv::Mat Read(int n) override {
    if (n < 0 || n >= info_.frames) throw InputError(path_.string(), "frame " + std::to_string(n), "beyond the recording's images");
    const std::string where = "image " + std::to_string(n);
    in_.clear();
    in_.seekg(header_.image_offsets[n]);
    uint32_t annotation = 0, image_size = 0;
    in_.read(reinterpret_cast<char*>(&annotation), 4);
    if (!in_ || annotation < 8 || annotation > (1u << 20))
      throw InputError(path_.string(), where, "its annotation size is damaged", "copy the file again from the camera");
    in_.seekg(header_.image_offsets[n] + annotation - 4);
    in_.read(reinterpret_cast<char*>(&image_size), 4);
    if (!in_ || image_size != buffer_.size())
      throw InputError(path_.string(), where,
                       "holds " + std::to_string(image_size) + " bytes but the header's image size and bit depth need " +
                           std::to_string(buffer_.size()),
                       "the header disagrees with the data; save the cine again from the camera software");
    if (!in_.read(reinterpret_cast<char*>(buffer_.data()), static_cast<std::streamsize>(buffer_.size())))
      throw InputError(path_.string(), where, "the file ends inside this image", "the file is truncated; copy it again");
    return Decode();
  }

 private:
  cv::Mat Decode() const {
    const int channels = header_.Channels();
    const int bits = header_.SampleBits();
    cv::Mat m;
    if (bits == 8) {
      m = cv::Mat(header_.height, header_.width, CV_8UC(channels), const_cast<uint8_t*>(buffer_.data())).clone();
    } else {
      m.create(header_.height, header_.width, CV_16UC(channels));
      UnpackSamples(buffer_.data(), m.total() * channels, bits, m.ptr<uint16_t>());
    }
    if (header_.bottom_up) cv::flip(m, m, 0);
    if (header_.compression == 2) {
      // CFA 4 is RG/GB on the top row; 3 (GB/RG) and the others are taken as GBRG.
      return DemosaicBayer(m, header_.cfa == 4 ? "RGGB" : header_.cfa == 3 ? "GBRG" : "RGGB");
    }
    return m;
  }

  fs::path path_;
  CineHeader header_;
  std::ifstream in_;
  std::vector<uint8_t> buffer_;
};

}  // namespace

std::unique_ptr<CameraFileSource> OpenCine(const fs::path& path) { return std::make_unique<CineSource>(path); }

}  // namespace skjump
