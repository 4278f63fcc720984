#pragma once
// H.264 writer (overlay.mp4, synthetic videos at a low bitrate): BGR frames piped to the `ffmpeg` program (libx264, yuv420p,
// moov atom first), which lets us choose the x264 preset (OpenCV 4.6's VideoWriter always uses
// x264's slow default "medium" and ignores encoder options). Without an ffmpeg program it falls
// back to OpenCV's VideoWriter ('avc1'). Either way the file is H.264 High, yuv420p, at `fps`:
// what browsers play.
#include <filesystem>
#include <memory>
#include <string>

#include <opencv2/core.hpp>
#include <opencv2/videoio.hpp>

namespace skjump {

class H264Encoder {
 public:
  // Throws InputError naming `out` when neither ffmpeg nor OpenCV can write it.
  // crf >= 0: x264's constant rate factor (23 is its default; 28-32 a low bitrate); ignored by
  // the OpenCV fallback.
  H264Encoder(const std::filesystem::path& out, double fps, cv::Size size, const std::string& preset = "veryfast",
              int crf = -1);
  ~H264Encoder();  // kills an unfinished ffmpeg (an error on the way); the partial file is the caller's
  H264Encoder(const H264Encoder&) = delete;
  H264Encoder& operator=(const H264Encoder&) = delete;

  void Write(const cv::Mat& bgr);  // 8-bit BGR of `size`
  // Finishes the file; throws InputError when the encoder failed.
  void Close();
  // "ffmpeg libx264 preset veryfast" or "OpenCV VideoWriter (x264 medium)".
  const std::string& description() const { return description_; }

 private:
  std::filesystem::path out_;
  cv::Size size_;
  int socket_ = -1;  // our end of ffmpeg's stdin (a socket: a dead reader gives EPIPE, not SIGPIPE)
  int pid_ = -1;
  std::string log_;  // ffmpeg's stderr file
  std::unique_ptr<cv::VideoWriter> fallback_;
  std::string description_;
};

}  // namespace skjump
