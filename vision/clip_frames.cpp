#include "vision/clip_frames.h"

#include "calib/field_calibration.h"

namespace skjump {

// The scan reads every frame once, in order: a small cache is enough.
constexpr size_t kClipCacheBytes = size_t(64) << 20;
// The still poses are found in frame numbers; the rate is not used (an image sequence states none).
constexpr double kNominalFps = 1;

std::optional<CameraClip> OpenCameraClip(const std::filesystem::path& path, const CameraFileOptions& options) {
  if (!IsCameraFilePath(path)) return std::nullopt;
  CameraClip clip;
  clip.reader = std::make_shared<VideoReader>(path, kNominalFps, VideoReader::Pixels::kGray, kClipCacheBytes, options);
  const std::shared_ptr<VideoReader> reader = clip.reader;
  auto next = std::make_shared<int>(0);
  clip.frames.next = [reader, next](cv::Mat& frame) {
    if (!reader->HasFrame(*next)) return false;
    frame = reader->Frame((*next)++);
    return true;
  };
  clip.frames.count = reader->info().container_frames;
  return clip;
}

bool IsCalibrationClipInput(const std::filesystem::path& path) {
  std::error_code ec;
  return IsCameraFilePath(path) || (std::filesystem::is_regular_file(path, ec) && IsCalibrationClip(path));
}

}  // namespace skjump
