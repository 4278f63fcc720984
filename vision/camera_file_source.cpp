#include "vision/camera_file_source.h"

#include <algorithm>
#include <fstream>
#include <sstream>

#include <opencv2/imgproc.hpp>

#include "core/error.h"
#include "vision/cine_source.h"
#include "vision/image_sequence_source.h"
#include "vision/mraw_source.h"

namespace fs = std::filesystem;

namespace skjump {
namespace {

std::string Lower(std::string s) {
  std::transform(s.begin(), s.end(), s.begin(), [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  return s;
}

}  // namespace

bool IsCameraFilePath(const fs::path& path) {
  const std::string ext = Lower(path.extension().string());
  std::error_code ec;
  return ext == ".mraw" || ext == ".cih" || ext == ".cihx" || ext == ".cine" || fs::is_directory(path, ec) ||
         IsSequencePattern(path);
}

std::unique_ptr<CameraFileSource> OpenCameraFile(const fs::path& path, const CameraFileOptions& options) {
  const std::string ext = Lower(path.extension().string());
  std::error_code ec;
  if (ext == ".mraw" || ext == ".cih" || ext == ".cihx") return OpenMraw(path);
  if (ext == ".cine") return OpenCine(path);
  if (fs::is_directory(path, ec) || IsSequencePattern(path)) return OpenImageSequence(path, options);
  return nullptr;
}

std::string ReadFileBytes(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InputError(path.string(), "", "cannot be read", "check the path and its permissions");
  std::ostringstream bytes;
  bytes << in.rdbuf();
  return bytes.str();
}

cv::Mat DemosaicBayer(const cv::Mat& mosaic, const std::string& pattern) {
  int code = cv::COLOR_BayerRGGB2BGR;
  if (pattern == "GRBG") code = cv::COLOR_BayerGRBG2BGR;
  else if (pattern == "GBRG") code = cv::COLOR_BayerGBRG2BGR;
  else if (pattern == "BGGR") code = cv::COLOR_BayerBGGR2BGR;
  cv::Mat bgr;
  cv::cvtColor(mosaic, bgr, code);
  return bgr;
}

}  // namespace skjump
