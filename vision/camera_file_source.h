#pragma once
// Frame sources behind VideoReader for the files a high-speed camera writes itself (docs/camera_files.md):
// Photron MRAW with its .cih/.cihx header, Phantom CINE, and numbered image sequences. Unlike a
// compressed container they are read by frame number (offset arithmetic, no decoding order), and
// their header states the frame rate, the bit depth and the trigger frame.
#include <filesystem>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include <opencv2/core.hpp>

namespace skjump {

struct CameraFileOptions {
  bool allow_gaps = false;  // an image sequence with missing numbers: repeat the frame before each gap (reported)
};

// What a camera file says about itself.
struct CameraFileInfo {
  std::string format;          // "mraw", "cine", "image_sequence"
  std::filesystem::path header;  // the file the metadata came from (.cih/.cihx, the .cine, the first image)
  int width = 0, height = 0, frames = 0;
  double fps = 0;              // frames per second the header states (0: it states none)
  int bit_depth = 8;           // significant bits per pixel sample
  bool color = false;          // frames are BGR (Bayer data demosaiced)
  std::optional<int> start_frame;  // camera frame number of file frame 0 relative to the trigger (negative: pre-trigger)
  std::vector<std::string> from_header;  // which of "fps", "bit_depth", "start_frame", "size", "frames" the header gave
  std::vector<std::pair<int, std::string>> gaps;  // image sequences bridged with allow_gaps: (frame, explanation)
};

class CameraFileSource {
 public:
  virtual ~CameraFileSource() = default;
  const CameraFileInfo& info() const { return info_; }
  // Frame n (0 <= n < info().frames) at its native depth: CV_8U or CV_16U (values < 2^bit_depth),
  // one channel, or three (BGR) when info().color. Throws InputError naming the file.
  virtual cv::Mat Read(int n) = 0;

 protected:
  CameraFileInfo info_;
};

// The camera-file source for `path`, or nullptr when `path` is a container for FFmpeg. Chosen by
// the path: NAME.mraw (NAME.cihx or NAME.cih beside it), NAME.cih/.cihx, NAME.cine, a folder of
// numbered images, or a printf pattern such as frames/img_%05d.tif. Throws InputError for a file
// that is truncated, whose header disagrees with its size or states an unknown bit depth, or a
// sequence with a gap (unless options.allow_gaps).
std::unique_ptr<CameraFileSource> OpenCameraFile(const std::filesystem::path& path, const CameraFileOptions& options = {});

// Whether OpenCameraFile would handle `path` (by its name alone).
bool IsCameraFilePath(const std::filesystem::path& path);

// Reads a whole (small) file; InputError when it cannot be read.
std::string ReadFileBytes(const std::filesystem::path& path);

// Bayer mosaic (CV_8UC1/CV_16UC1) to BGR; pattern of the top-left 2x2 cell: "RGGB", "GRBG", "GBRG", "BGGR".
cv::Mat DemosaicBayer(const cv::Mat& mosaic, const std::string& pattern);

}  // namespace skjump
