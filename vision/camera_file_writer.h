#pragma once
// Writers of camera files from the published format descriptions (docs/camera_files.md), for
// tests with known truth: `skjump synth --format` writes the synthetic trial's video with them,
// and the readers (vision/frame_source.h) are checked on what they wrote.
#include <filesystem>
#include <functional>
#include <optional>
#include <string>

#include <opencv2/core.hpp>

namespace skjump {

struct CameraFileSpec {
  std::string format = "mraw12";  // mraw8, mraw10, mraw12, mraw16, cine (12-bit packed), cine16, tiff16, png
  double fps = 240;
  int start_frame = 0;            // camera frame number of frame 0 relative to the trigger (MRAW, CINE)
  bool xml_header = false;        // MRAW: NAME.cihx instead of NAME.cih
  std::string bayer;              // MRAW: write a Bayer mosaic of this pattern (RGGB, ...) from BGR frames; "" = grey
};

// Bits per sample a format stores (8 for png, 16 for tiff16 and cine16, else its number; cine 12).
int CameraFileBits(const std::string& format);
// Whether `format` is one of the formats above.
bool IsCameraFileFormat(const std::string& format);
// Whether the format's header stores the frame rate and the trigger frame (MRAW and CINE).
bool CameraFileHoldsTiming(const std::string& format);
// The file or pattern to name as the trial's video for `stem` (DIR/video): video.mraw, video.cine,
// video/img_%05d.tif, video/img_%05d.png.
std::filesystem::path CameraFileVideoPath(const std::filesystem::path& stem, const std::string& format);

// Writes `count` frames from `frame(n)` (CV_8UC1/3 or CV_16UC1/3, values < 2^bits of the format;
// colour only with spec.bayer) as the camera file of `stem`. Throws std::runtime_error on I/O failure.
void WriteCameraFile(const std::function<cv::Mat(int n)>& frame, int count, const CameraFileSpec& spec,
                     const std::filesystem::path& stem);

// An 8-bit frame as the samples of a `bits`-bit camera: v x 2^(bits-8) (v x 257 for 16 bits, the whole range).
cv::Mat Widen8Bit(const cv::Mat& frame8, int bits);

}  // namespace skjump
