#include "vision/image_sequence_source.h"

#include <algorithm>
#include <map>
#include <optional>
#include <regex>

#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include "core/error.h"

namespace fs = std::filesystem;

namespace skjump {
namespace {

bool IsImageName(const fs::path& p) {
  std::string ext = p.extension().string();
  std::transform(ext.begin(), ext.end(), ext.begin(), [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  return ext == ".tif" || ext == ".tiff" || ext == ".png" || ext == ".bmp" || ext == ".jpg" || ext == ".jpeg";
}

// The pattern's name as a regex with the number captured: img_%05d.tif -> ^img_(\d{5,})\.tif$.
std::regex PatternRegex(const std::string& name) {
  static const std::regex conversion(R"(%(0?)(\d*)d)");
  std::smatch m;
  if (!std::regex_search(name, m, conversion)) return std::regex("^$");
  auto escape = [](const std::string& s) { return std::regex_replace(s, std::regex(R"([.^$|()\[\]{}*+?\\])"), R"(\$&)"); };
  const std::string digits = m[2].length() ? "\\d{" + m[2].str() + ",}" : "\\d+";
  return std::regex("^" + escape(m.prefix().str()) + "(" + digits + ")" + escape(m.suffix().str()) + "$");
}

// Numbered images of the folder (all image names ending in a number, or those matching the pattern).
std::map<long long, fs::path> NumberedImages(const fs::path& dir, const std::optional<std::regex>& pattern) {
  std::map<long long, fs::path> images;
  static const std::regex trailing(R"((\d+)$)");
  std::error_code ec;
  for (const auto& entry : fs::directory_iterator(dir, ec)) {
    const fs::path p = entry.path();
    if (!entry.is_regular_file() || !IsImageName(p)) continue;
    std::smatch m;
    const std::string name = pattern ? p.filename().string() : p.stem().string();
    if (!std::regex_search(name, m, pattern ? *pattern : trailing)) continue;
    if (m[1].length() > 12) continue;
    images.emplace(std::stoll(m[1].str()), p);
  }
  return images;
}

class ImageSequenceSource : public CameraFileSource {
 public:
  ImageSequenceSource(const fs::path& where, const std::map<long long, fs::path>& images, const CameraFileOptions& options) {
    const long long first = images.begin()->first, last = images.rbegin()->first;
    if (last - first >= 10000000) throw InputError(where.string(), "", "its image numbers span more than 10^7", "check the numbering");
    for (long long number = first; number <= last; ++number) {
      auto it = images.find(number);
      if (it != images.end()) {
        files_.push_back(it->second);
        continue;
      }
      long long end = number;
      while (!images.count(end + 1)) ++end;
      const std::string missing = std::to_string(number) + (end > number ? "-" + std::to_string(end) : "");
      if (!options.allow_gaps)
        throw InputError(where.string(), "", "the image sequence has a gap: number(s) " + missing + " missing after " +
                                                 files_.back().filename().string(),
                         "restore the missing images, or pass --allow-gaps to bridge the gap by repeating the image before it");
      info_.gaps.push_back({static_cast<int>(files_.size()), std::to_string(end - number + 1) + " image(s) missing (numbers " + missing +
                                                                  ") after " + files_.back().filename().string() + ", bridged by repeating it"});
      for (long long k = number; k <= end; ++k) files_.push_back(files_.back());
      number = end;
    }
    first_ = Load(0);
    info_.format = "image_sequence";
    info_.header = files_.front();
    info_.width = first_.cols, info_.height = first_.rows, info_.frames = static_cast<int>(files_.size());
    info_.bit_depth = first_.depth() == CV_16U ? 16 : 8;
    info_.color = first_.channels() == 3;
    info_.from_header = {"bit_depth", "size", "frames"};
  }

  cv::Mat Read(int n) override {
    if (n < 0 || n >= info_.frames) throw InputError(info_.header.string(), "frame " + std::to_string(n), "beyond the sequence's images");
    cv::Mat image = Load(n);
    if (image.size() != first_.size() || image.type() != first_.type())
      throw InputError(files_[n].string(), "", "differs in size or pixel type from " + files_.front().filename().string(),
                       "all images of a sequence must come from one recording (same size and bit depth)");
    return image;
  }

 private:
  cv::Mat Load(int n) const {
    cv::Mat image = cv::imread(files_[n].string(), cv::IMREAD_ANYDEPTH | cv::IMREAD_ANYCOLOR);
    if (image.empty()) throw InputError(files_[n].string(), "", "cannot be read as an image", "the file is damaged or truncated");
    if (image.channels() == 4) cv::cvtColor(image, image, cv::COLOR_BGRA2BGR);
    if (image.depth() != CV_8U && image.depth() != CV_16U)
      throw InputError(files_[n].string(), "", "is not an 8- or 16-bit image", "export the frames as 8- or 16-bit TIFF or PNG");
    return image;
  }

  std::vector<fs::path> files_;
  cv::Mat first_;
};

}  // namespace

bool IsSequencePattern(const fs::path& path) {
  static const std::regex conversion(R"(%0?\d*d)");
  return std::regex_search(path.filename().string(), conversion);
}

namespace {

std::map<long long, fs::path> ImagesOf(const fs::path& path) {
  const bool pattern = IsSequencePattern(path);
  const fs::path dir = pattern ? (path.has_parent_path() ? path.parent_path() : fs::path(".")) : path;
  std::error_code ec;
  if (!fs::is_directory(dir, ec)) throw InputError(path.string(), "", "no such folder of images", "check the path");
  return NumberedImages(dir, pattern ? std::optional<std::regex>(PatternRegex(path.filename().string())) : std::nullopt);
}

}  // namespace

std::vector<fs::path> SequenceImages(const fs::path& path) {
  std::vector<fs::path> files;
  for (const auto& [number, file] : ImagesOf(path)) files.push_back(file);
  return files;
}

std::unique_ptr<CameraFileSource> OpenImageSequence(const fs::path& path, const CameraFileOptions& options) {
  const bool pattern = IsSequencePattern(path);
  const auto images = ImagesOf(path);
  if (images.empty())
    throw InputError(path.string(), "", pattern ? "no image matches the pattern" : "the folder holds no numbered TIFF, PNG, BMP or JPEG images",
                     "name the images with a frame number, e.g. img_00001.tif, or give the pattern frames/img_%05d.tif");
  return std::make_unique<ImageSequenceSource>(path, images, options);
}

}  // namespace skjump
