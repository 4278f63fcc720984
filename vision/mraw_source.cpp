#include "vision/mraw_source.h"

#include <fstream>

#include "core/error.h"
#include "vision/cih_header.h"
#include "vision/packed_pixels.h"

namespace fs = std::filesystem;

namespace skjump {
namespace {

class MrawSource : public CameraFileSource {
 public:
  MrawSource(const fs::path& mraw, const fs::path& header_file, const CihHeader& header) : path_(mraw), header_(header) {
    info_.format = "mraw";
    info_.header = header_file;
    info_.width = header.width, info_.height = header.height, info_.frames = header.frames;
    info_.fps = header.fps;
    info_.bit_depth = header.effective_bit;
    info_.color = header.color_type != "Mono";
    info_.start_frame = header.start_frame;
    info_.from_header = {"fps", "bit_depth", "size", "frames"};
    if (header.start_frame) info_.from_header.push_back("start_frame");
    samples_ = static_cast<size_t>(header.width) * header.height;
    frame_bytes_ = PackedBytes(samples_, header.color_bit);
    std::error_code ec;
    const uint64_t size = fs::file_size(mraw, ec);
    if (ec) throw InputError(mraw.string(), "", "cannot be read", "check the path");
    const uint64_t expected = uint64_t(frame_bytes_) * header.frames;
    if (size < expected)
      throw InputError(mraw.string(), "",
                       "holds " + std::to_string(size / frame_bytes_) + " whole frames (" + std::to_string(size) + " bytes) but " +
                           header_file.filename().string() + " states " + std::to_string(header.frames) + " frames of " +
                           std::to_string(frame_bytes_) + " bytes",
                       "the file is truncated: copy it again from the camera, or check that the header belongs to this .mraw");
    if (size > expected)
      throw InputError(mraw.string(), "",
                       "is " + std::to_string(size) + " bytes, more than the " + std::to_string(header.frames) + " frames of " +
                           std::to_string(frame_bytes_) + " bytes its header " + header_file.filename().string() + " states",
                       "the header disagrees with the data (image size, bit depth or frame count): use the header saved with this .mraw");
    in_.open(mraw, std::ios::binary);
    if (!in_) throw InputError(mraw.string(), "", "cannot be opened", "check its permissions");
    buffer_.resize(frame_bytes_);
  }

  cv::Mat Read(int n) override {
    if (n < 0 || n >= info_.frames) throw InputError(path_.string(), "frame " + std::to_string(n), "beyond the recording's frames");
    in_.clear();
    in_.seekg(static_cast<std::streamoff>(uint64_t(n) * frame_bytes_));
    if (!in_.read(reinterpret_cast<char*>(buffer_.data()), static_cast<std::streamsize>(frame_bytes_)))
      throw InputError(path_.string(), "frame " + std::to_string(n), "could not be read", "the file changed or is damaged");
    cv::Mat samples;
    if (header_.color_bit == 8) {
      samples = cv::Mat(header_.height, header_.width, CV_8UC1, buffer_.data()).clone();
    } else {
      samples.create(header_.height, header_.width, CV_16UC1);
      UnpackSamples(buffer_.data(), samples_, header_.color_bit, samples.ptr<uint16_t>());
      if (header_.effective_high && header_.effective_bit < header_.color_bit)
        samples.convertTo(samples, CV_16U, 1.0 / (1 << (header_.color_bit - header_.effective_bit)));
    }
    return info_.color ? DemosaicBayer(samples, header_.bayer) : samples;
  }

 private:
  fs::path path_;
  CihHeader header_;
  size_t samples_ = 0, frame_bytes_ = 0;
  std::ifstream in_;
  std::vector<uint8_t> buffer_;
};

}  // namespace

std::unique_ptr<CameraFileSource> OpenMraw(const fs::path& path) {
  fs::path mraw = path, cihx = path, cih = path;
  mraw.replace_extension(".mraw"), cihx.replace_extension(".cihx"), cih.replace_extension(".cih");
  std::error_code ec;
  if (!fs::is_regular_file(mraw, ec))
    throw InputError(mraw.string(), "", "no such MRAW file", "give the .mraw (with its .cih or .cihx beside it)");
  const bool xml = fs::is_regular_file(cihx, ec) && (path.extension() != ".cih" || !fs::is_regular_file(cih, ec));
  if (!xml && !fs::is_regular_file(cih, ec))
    throw InputError(mraw.string(), "", "has no header beside it (" + cihx.filename().string() + " or " + cih.filename().string() + ")",
                     "copy the .cihx or .cih the camera software saved with the .mraw into the same folder");
  const fs::path header_file = xml ? cihx : cih;
  const std::string text = ReadFileBytes(header_file);
  const CihHeader header = xml ? ParseCihx(text, header_file.string()) : ParseCih(text, header_file.string());
  return std::make_unique<MrawSource>(mraw, header_file, header);
}

}  // namespace skjump
