#pragma once
// Frame-exact video input through OpenCV's FFmpeg backend.
//
// Frames are numbered from 0 in decoding order. The reader decodes sequentially and keeps
// decoded frames in a memory cache (a byte budget, least recently used out first), so stepping
// backward, as the digitiser and backward tracking do, costs nothing while the clip fits. A
// frame that fell out of the cache is reached by seeking, and the seek is verified against the
// presentation timestamp recorded when that frame was first decoded; if they disagree the
// reader re-opens the file and decodes from the start. Either way, Frame(n) is always frame n.
//
// While decoding, the reader checks the container timestamps: a gap of about k frame intervals
// means k-1 dropped frames; a repeated timestamp or a pixel-identical repeat of the previous
// image means a duplicated frame. A file that ends before the frame count its container
// claims is truncated: its readable frames stay usable, and truncated() says so.
//
// Camera files (Photron MRAW, Phantom CINE, numbered image sequences; vision/camera_file_source.h) are
// read by frame number from their frame source instead, with the header's frame rate, bit
// depth and trigger frame in info(); 10-16 bit frames pass through the clip's automatic contrast
// window (vision/contrast_window.h) to 8 bits (docs/camera_files.md).
#include <cstddef>
#include <filesystem>
#include <list>
#include <map>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include <opencv2/core.hpp>
#include <opencv2/videoio.hpp>

#include "vision/contrast_window.h"
#include "vision/camera_file_source.h"

namespace skjump {

// Something odd found while decoding (dropped or duplicated frames, truncation).
struct VideoIssue {
  int frame = 0;        // the frame at which it was noticed
  std::string kind;     // "dropped", "duplicate_timestamp", "duplicate_image", "truncated"
  std::string detail;   // human-readable explanation
};

struct VideoInfo {
  std::filesystem::path path;
  int width = 0, height = 0;
  double container_fps = 0;      // frame rate the container states (may be wrong for high-speed cameras)
  double fps = 0;                // frame rate used: the override when given, else the container's
  int container_frames = -1;     // frame count the container states (-1 when it states none)
  std::string codec;             // fourcc as text, e.g. "h264", "avc1", "MJPG"; for camera files "mraw12", "cine12", "tiff16"
  // Camera files (vision/camera_file_source.h): what their header states.
  std::string format = "container";  // "container" (FFmpeg), "mraw", "cine", "image_sequence"
  std::filesystem::path header;      // the file the metadata came from
  int bit_depth = 8;                 // significant bits per sample
  std::optional<int> start_frame;    // camera frame number of frame 0 relative to the trigger (negative: pre-trigger)
  std::vector<std::string> from_header;  // "fps", "bit_depth", "start_frame", "size", "frames" as the header gave them
  std::optional<ContrastWindow> contrast;  // the window that made 8-bit frames of a 10-16 bit clip
  // Frame index at which the camera was triggered (-start_frame), when the header states it.
  std::optional<int> TriggerFrame() const { return start_frame ? std::optional<int>(-*start_frame) : std::nullopt; }
  bool FpsFromHeader() const;
};

class VideoReader {
 public:
  enum class Pixels { kColor, kGray };  // what Frame() returns: CV_8UC3 (BGR) or CV_8UC1

  // Opens `path` and decodes its first frame. fps_override > 0 replaces the container's rate.
  // Throws InputError when the file is missing, is not a video FFmpeg can decode (e.g. a text
  // file named .mp4, or an MP4 cut before its index was written), or holds no frame.
  // A camera file (MRAW, CINE, image folder or pattern) is opened through its frame source with
  // `source_options` (--allow-gaps), and the same errors for its header and size.
  explicit VideoReader(const std::filesystem::path& path, double fps_override = 0, Pixels pixels = Pixels::kColor,
                       size_t cache_bytes = size_t(1) << 30, const CameraFileOptions& source_options = {});
  VideoReader(const VideoReader&) = delete;
  VideoReader& operator=(const VideoReader&) = delete;

  const VideoInfo& info() const { return info_; }
  Pixels pixels() const { return pixels_; }

  // True when frame n exists (decodes up to it if needed). n < 0 is false.
  bool HasFrame(int n);
  // Frame n; throws InputError when n is beyond the readable frames. The reference stays valid
  // until the next call that decodes; to keep the frame longer, copy the cv::Mat (a header
  // sharing the pixels, which the reader never writes again once decoded).
  const cv::Mat& Frame(int n);
  // Decodes to the end (once) and returns the number of readable frames.
  int CountFrames();
  // Readable frames found so far (all of them once CountFrames() has run).
  int FramesKnown() const { return static_cast<int>(pts_ms_.size()); }
  // After CountFrames(): the file ended at least two frames before the count its container states.
  bool truncated();
  // Container presentation time of frame n in ms (NaN when the container gives none).
  double TimestampMs(int n);
  // Time of frame n in s at the rate in use: n / fps.
  double TimeOf(int n) const { return n / info_.fps; }
  // Dropped / duplicated frames and truncation noticed so far.
  const std::vector<VideoIssue>& issues() const { return issues_; }
  // How many seeks and how many full re-reads were needed (for tests and benchmarks).
  int seeks() const { return seeks_; }
  int rereads() const { return rereads_; }

 private:
  void OpenCapture();
  void OpenSource(double fps_override);
  cv::Mat FromSource(int n);
  // Reads the next frame in decoding order into `frame`; false at the end of the stream.
  bool ReadNext(cv::Mat& frame);
  void Store(int n, const cv::Mat& frame);
  void NoteTimestamp(int n, double pts_ms, const cv::Mat& frame);
  const cv::Mat* Cached(int n);
  void DecodeUpTo(int n);
  void SeekTo(int n);

  VideoInfo info_;
  Pixels pixels_;
  size_t cache_budget_;
  cv::VideoCapture capture_;
  std::unique_ptr<CameraFileSource> source_;  // camera files; null for containers
  int next_ = 0;            // frame number the capture returns next
  bool at_end_ = false;     // the stream has ended (all readable frames are known)
  std::vector<double> pts_ms_;  // timestamps of the frames decoded so far, by frame number
  std::map<int, std::pair<cv::Mat, std::list<int>::iterator>> cache_;
  std::list<int> lru_;      // most recently used first
  size_t cache_used_ = 0;
  cv::Mat previous_gray_;   // for duplicate-image detection during the first sequential pass
  int checked_up_to_ = -1;  // timestamps/duplicates checked for frames <= this
  cv::Mat scratch_;
  std::vector<VideoIssue> issues_;
  bool truncation_noted_ = false;
  int seeks_ = 0, rereads_ = 0;
};

}  // namespace skjump
