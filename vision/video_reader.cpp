#include "vision/video_reader.h"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <fstream>

#include <opencv2/imgproc.hpp>

#include "core/error.h"

namespace fs = std::filesystem;

namespace skjump {
namespace {

std::string FourccText(double value) {
  const int code = static_cast<int>(value);
  std::string text;
  for (int i = 0; i < 4; ++i) {
    const char c = static_cast<char>((code >> (8 * i)) & 0xff);
    if (c > 32 && c < 127) text += c;
  }
  return text;
}

// Whether two grey images of one size are equal pixel for pixel, row by row (cv::norm with
// NORM_INF costs about 0.3 ms per 640 x 480 frame, a quarter of decoding it).
bool SamePixels(const cv::Mat& a, const cv::Mat& b) {
  for (int y = 0; y < a.rows; ++y)
    if (std::memcmp(a.ptr(y), b.ptr(y), a.cols * a.elemSize()) != 0) return false;
  return true;
}

// A frame in the pixel layout the reader hands out.
cv::Mat ToPixels(const cv::Mat& frame, VideoReader::Pixels pixels) {
  cv::Mat out;
  if (pixels == VideoReader::Pixels::kGray && frame.channels() == 3)
    cv::cvtColor(frame, out, cv::COLOR_BGR2GRAY);
  else if (pixels == VideoReader::Pixels::kColor && frame.channels() == 1)
    cv::cvtColor(frame, out, cv::COLOR_GRAY2BGR);
  else
    out = frame.clone();
  return out;
}

}  // namespace

bool VideoInfo::FpsFromHeader() const { return std::find(from_header.begin(), from_header.end(), "fps") != from_header.end(); }

VideoReader::VideoReader(const fs::path& path, double fps_override, Pixels pixels, size_t cache_bytes,
                         const CameraFileOptions& source_options)
    : pixels_(pixels), cache_budget_(cache_bytes) {
  info_.path = path;
  if (fps_override < 0 || !std::isfinite(fps_override))
    throw InputError(path.string(), "--fps", "frame rate must be positive");
  source_ = OpenCameraFile(path, source_options);
  if (source_) {
    OpenSource(fps_override);
    return;
  }
  std::error_code ec;
  if (!fs::is_regular_file(path, ec))
    throw InputError(path.string(), "", "no such video file", "check the path");
  OpenCapture();
  info_.width = static_cast<int>(capture_.get(cv::CAP_PROP_FRAME_WIDTH));
  info_.height = static_cast<int>(capture_.get(cv::CAP_PROP_FRAME_HEIGHT));
  info_.container_fps = capture_.get(cv::CAP_PROP_FPS);
  const double count = capture_.get(cv::CAP_PROP_FRAME_COUNT);
  info_.container_frames = count > 0 ? static_cast<int>(std::lround(count)) : -1;
  info_.codec = FourccText(capture_.get(cv::CAP_PROP_FOURCC));
  info_.fps = fps_override > 0 ? fps_override : info_.container_fps;
  if (!(info_.fps > 0))
    throw InputError(path.string(), "", "the container states no frame rate", "give the camera's rate with --fps");
  if (!HasFrame(0))
    throw InputError(path.string(), "", "the video holds no decodable frame",
                     "the file is empty, truncated before its first frame, or uses a codec FFmpeg cannot decode");
  info_.width = Frame(0).cols;
  info_.height = Frame(0).rows;
}

void VideoReader::OpenSource(double fps_override) {
  const CameraFileInfo& s = source_->info();
  info_.format = s.format;
  info_.header = s.header;
  info_.width = s.width, info_.height = s.height;
  info_.container_fps = s.fps;
  info_.container_frames = s.frames;
  info_.bit_depth = s.bit_depth;
  info_.start_frame = s.start_frame;
  info_.from_header = s.from_header;
  info_.codec = (s.format == "image_sequence" ? s.header.extension().string().substr(1) : s.format) + std::to_string(s.bit_depth);
  info_.fps = fps_override > 0 ? fps_override : s.fps;
  if (!(info_.fps > 0))
    throw InputError(info_.path.string(), "", "states no frame rate (" + s.format + ")",
                     "give the camera's rate with --fps, or \"fps\" in trial.json");
  for (const auto& [frame, detail] : s.gaps) issues_.push_back({frame, "dropped", detail});
  pts_ms_.resize(s.frames);
  for (int n = 0; n < s.frames; ++n) pts_ms_[n] = n * 1000.0 / info_.fps;
  at_end_ = true;
  checked_up_to_ = s.frames - 1;
  next_ = s.frames;
  if (s.bit_depth > 8) {
    // The window over up to nine frames spread over the clip (about 1 % of a 1000-frame clip).
    std::vector<cv::Mat> samples;
    const int count = std::min(9, s.frames);
    for (int k = 0; k < count; ++k) samples.push_back(source_->Read(count > 1 ? k * (s.frames - 1) / (count - 1) : 0));
    info_.contrast = AutoContrastWindow(samples, s.bit_depth);
  }
}

cv::Mat VideoReader::FromSource(int n) {
  cv::Mat native = source_->Read(n);
  if (native.depth() != CV_8U) native = ApplyContrastWindow(native, info_.contrast.value_or(ContrastWindow{}));
  return ToPixels(native, pixels_);
}

void VideoReader::OpenCapture() {
  capture_.release();
  const bool opened = capture_.open(info_.path.string(), cv::CAP_FFMPEG);
  if (!opened || !capture_.isOpened())
    throw InputError(info_.path.string(), "", "cannot be opened as a video",
                     "it is not a video FFmpeg can read, or it is truncated (an MP4 cut before its index "
                     "was written cannot be read at all; re-export it, e.g. with ffmpeg -movflags +faststart)");
  next_ = 0;
}

bool VideoReader::ReadNext(cv::Mat& frame) {
  if (!capture_.grab()) return false;
  if (!capture_.retrieve(scratch_) || scratch_.empty()) return false;
  frame = ToPixels(scratch_, pixels_);
  return true;
}

void VideoReader::NoteTimestamp(int n, double pts_ms, const cv::Mat& frame) {
  if (n <= checked_up_to_) return;
  checked_up_to_ = n;
  // A timestamp running backwards is the backend's, not the file's: OpenCV reports 0 for the
  // frames drained from the decoder after the last packet (B-frame streams). Unknown, then.
  if (n > 0 && info_.container_fps > 0 && std::isfinite(pts_ms) && std::isfinite(pts_ms_[n - 1]) &&
      pts_ms < pts_ms_[n - 1] - 0.5 * 1000.0 / info_.container_fps)
    pts_ms = std::nan("");
  pts_ms_.push_back(pts_ms);
  cv::Mat gray;
  if (frame.channels() == 3)
    cv::cvtColor(frame, gray, cv::COLOR_BGR2GRAY);
  else
    gray = frame;
  if (n > 0) {
    const double interval = 1000.0 / info_.container_fps;
    const double previous = pts_ms_[n - 1];
    if (std::isfinite(pts_ms) && std::isfinite(previous) && info_.container_fps > 0) {
      const double gap = (pts_ms - previous) / interval;
      if (gap > 1.5) {
        const int dropped = static_cast<int>(std::lround(gap)) - 1;
        issues_.push_back({n, "dropped",
                           std::to_string(dropped) + " frame(s) missing before frame " + std::to_string(n) +
                               " (timestamp gap of " + std::to_string(pts_ms - previous) + " ms)"});
      } else if (gap < 0.5) {
        issues_.push_back({n, "duplicate_timestamp",
                           "frame " + std::to_string(n) + " has the timestamp of the frame before it"});
      }
    }
    if (!previous_gray_.empty() && previous_gray_.size() == gray.size() && SamePixels(previous_gray_, gray))
      issues_.push_back({n, "duplicate_image", "frame " + std::to_string(n) + " repeats frame " + std::to_string(n - 1) +
                                                   " pixel for pixel"});
  }
  previous_gray_ = gray;  // a decoded frame is never written again
}

void VideoReader::Store(int n, const cv::Mat& frame) {
  const size_t bytes = frame.total() * frame.elemSize();
  if (cache_.count(n)) return;
  while (!lru_.empty() && cache_used_ + bytes > cache_budget_) {
    const int victim = lru_.back();
    lru_.pop_back();
    auto it = cache_.find(victim);
    cache_used_ -= it->second.first.total() * it->second.first.elemSize();
    cache_.erase(it);
  }
  lru_.push_front(n);
  cache_[n] = {frame, lru_.begin()};
  cache_used_ += bytes;
}

const cv::Mat* VideoReader::Cached(int n) {
  auto it = cache_.find(n);
  if (it == cache_.end()) return nullptr;
  lru_.splice(lru_.begin(), lru_, it->second.second);
  return &it->second.first;
}

void VideoReader::DecodeUpTo(int n) {
  while (next_ <= n && !at_end_) {
    cv::Mat frame;
    if (!ReadNext(frame)) {
      if (next_ >= FramesKnown()) at_end_ = true;
      else rereads_ += 0;  // a frame known before but unreadable now cannot happen with a sane decoder
      break;
    }
    const double pts = capture_.get(cv::CAP_PROP_POS_MSEC);
    NoteTimestamp(next_, pts, frame);
    Store(next_, frame);
    ++next_;
  }
  if (at_end_ && !truncation_noted_ && info_.container_frames > 0 && FramesKnown() < info_.container_frames - 1) {
    truncation_noted_ = true;
    issues_.push_back({FramesKnown(), "truncated",
                       "truncated: the file ends after " + std::to_string(FramesKnown()) + " readable frames; its container states " +
                           std::to_string(info_.container_frames)});
  }
}

void VideoReader::SeekTo(int n) {
  // Seek a little before n and decode forward, then check that the frame we land on carries the
  // timestamp recorded for it on the first pass.
  ++seeks_;
  const int target = std::max(0, n - 1);
  bool verified = false;
  if (capture_.set(cv::CAP_PROP_POS_FRAMES, target)) {
    cv::Mat frame;
    if (ReadNext(frame)) {
      const double pts = capture_.get(cv::CAP_PROP_POS_MSEC);
      const double expected = pts_ms_[target];
      if (std::isfinite(pts) && std::isfinite(expected) && std::abs(pts - expected) < 0.25 * 1000.0 / info_.container_fps) {
        verified = true;
        next_ = target + 1;
        Store(target, frame);
      }
    }
  }
  if (!verified) {
    ++rereads_;
    OpenCapture();
  }
}

bool VideoReader::HasFrame(int n) {
  if (n < 0) return false;
  if (n < FramesKnown()) return true;
  DecodeUpTo(n);
  return n < FramesKnown();
}

const cv::Mat& VideoReader::Frame(int n) {
  if (const cv::Mat* hit = Cached(n)) return *hit;
  if (!HasFrame(n))
    throw InputError(info_.path.string(), "frame " + std::to_string(n),
                     "beyond the last readable frame (" + std::to_string(FramesKnown()) + " frames)");
  if (const cv::Mat* hit = Cached(n)) return *hit;
  if (source_) {  // random access by frame number
    Store(n, FromSource(n));
    return *Cached(n);
  }
  // Known but evicted: go back to it.
  if (n < next_) SeekTo(n);
  while (next_ <= n) {
    cv::Mat frame;
    if (!ReadNext(frame))
      throw InputError(info_.path.string(), "frame " + std::to_string(n), "could no longer be decoded after a seek");
    Store(next_, frame);
    ++next_;
  }
  return *Cached(n);
}

int VideoReader::CountFrames() {
  DecodeUpTo(std::numeric_limits<int>::max() - 1);
  return FramesKnown();
}

bool VideoReader::truncated() {
  CountFrames();
  return truncation_noted_;
}

double VideoReader::TimestampMs(int n) {
  if (!HasFrame(n)) return std::nan("");
  return pts_ms_[n];
}

}  // namespace skjump
