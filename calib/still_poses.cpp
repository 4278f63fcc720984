#include "calib/still_poses.h"

#include <algorithm>
#include <chrono>

#include <opencv2/imgproc.hpp>
#include <opencv2/videoio.hpp>

#include "core/error.h"

namespace skjump {
namespace {

constexpr int kMotionScale = 4;      // motion is measured on 4x4 averages (noise / 4)
constexpr int kFallbackCandidates = 3;

double Seconds(std::chrono::steady_clock::time_point since) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - since).count();
}

double ChangedFraction(const cv::Mat& a, const cv::Mat& b, double threshold) {
  cv::Mat difference;
  cv::absdiff(a, b, difference);
  return static_cast<double>(cv::countNonZero(difference > threshold)) / static_cast<double>(a.total());
}

// The tags' bounding box grown by half its size (and 16 px), inside the image; empty without tags.
cv::Rect TagsRegion(const std::vector<TagDetection>& tags, cv::Size size) {
  if (tags.empty()) return {};
  double x0 = 1e300, y0 = 1e300, x1 = -1e300, y1 = -1e300;
  for (const auto& tag : tags)
    for (const auto& c : tag.corners) x0 = std::min(x0, c.x()), y0 = std::min(y0, c.y()), x1 = std::max(x1, c.x()), y1 = std::max(y1, c.y());
  const double mx = 0.5 * (x1 - x0) + 16, my = 0.5 * (y1 - y0) + 16;
  const cv::Rect box(cv::Point(static_cast<int>(x0 - mx), static_cast<int>(y0 - my)), cv::Point(static_cast<int>(x1 + mx), static_cast<int>(y1 + my)));
  return box & cv::Rect(0, 0, size.width, size.height);
}

// Detections in a crop moved back to full-image pixels.
std::vector<TagDetection> Shifted(std::vector<TagDetection> tags, cv::Point offset) {
  const Eigen::Vector2d d(offset.x, offset.y);
  for (auto& tag : tags) {
    for (auto& c : tag.corners) c += d;
    tag.centre += d;
    for (auto& side : tag.edge_points)
      for (auto& p : side) p += d;
  }
  return tags;
}

struct Run {
  int first = -1;
  cv::Mat start_small;
  std::vector<std::pair<int, cv::Mat>> kept;  // frame number, grey
};

// Detects and averages the tags of a finished run: a pose, or a note saying why not.
void FinishRun(const Run& run, int last, const StillPoseOptions& options, const TagDetector& detector, StillPoseScan& scan) {
  const int length = last - run.first + 1;
  const std::string frames = "frames " + std::to_string(run.first) + "-" + std::to_string(last);
  if (length < options.min_still_frames) return;  // a pause while carried, not a pose
  const auto start = std::chrono::steady_clock::now();
  std::vector<std::vector<TagDetection>> per_frame;
  std::vector<int> numbers;
  // The first kept frame in full, the others only around the tags it found.
  cv::Rect roi;
  for (const auto& [number, grey] : run.kept) {
    if (roi.empty()) {
      per_frame.push_back(detector.Detect(grey));
      roi = TagsRegion(per_frame.back(), grey.size());
    } else {
      per_frame.push_back(Shifted(detector.Detect(grey(roi)), roi.tl()));
    }
    numbers.push_back(number);
  }
  scan.detect_seconds += Seconds(start);
  StillPose pose;
  pose.first_frame = run.first;
  pose.last_frame = last;
  pose.tags = AverageTags(per_frame, numbers);
  if (static_cast<int>(pose.tags.tags.size()) < options.min_tags) {
    scan.notes.push_back(frames + ": still, but only " + std::to_string(pose.tags.tags.size()) + " usable frame tag(s)");
    return;
  }
  for (const auto& tag : pose.tags.tags) pose.centre_px += tag.centre / static_cast<double>(pose.tags.tags.size());
  const bool most = scan.poses.empty() ||
                    std::all_of(scan.poses.begin(), scan.poses.end(),
                                [&](const StillPose& p) { return p.tags.tags.size() < pose.tags.tags.size(); });
  if (most && !run.kept.empty()) scan.best_frame = run.kept.front().second;
  if (!run.kept.empty()) pose.picture = run.kept.front().second;
  scan.poses.push_back(pose);
}

// The fallback's frame: of the quietest frames, the one with most tags (then the sharpest).
void ChooseFallback(const std::vector<std::pair<double, std::pair<int, cv::Mat>>>& quiet, const TagDetector& detector,
                    StillPoseScan& scan) {
  double best_sharpness = -1;
  for (const auto& [motion, frame] : quiet) {
    std::vector<TagDetection> tags = detector.Detect(frame.second);
    tags.erase(std::remove_if(tags.begin(), tags.end(), [](const TagDetection& t) { return t.id < 0 || t.id > 3; }), tags.end());
    double sharpness = 0;
    for (const auto& t : tags) sharpness += t.sharpness;
    if (tags.size() > scan.fallback_tags.size() || (tags.size() == scan.fallback_tags.size() && sharpness > best_sharpness)) {
      scan.fallback_tags = tags;
      scan.fallback_frame = frame.first;
      scan.best_frame = frame.second;
      best_sharpness = sharpness;
    }
  }
}

}  // namespace

StillPoseScan FindStillPoses(const std::filesystem::path& clip, const StillPoseOptions& options,
                             const std::function<void(int, int)>& progress) {
  cv::VideoCapture capture(clip.string(), cv::CAP_FFMPEG);
  if (!capture.isOpened()) throw InputError(clip.string(), "", "cannot be opened as a video", "give the calibration clip (mp4, avi)");
  const int total = static_cast<int>(capture.get(cv::CAP_PROP_FRAME_COUNT));
  return FindStillPoses({[&capture](cv::Mat& frame) { return capture.read(frame); }, total}, clip.string(), options, progress);
}

StillPoseScan FindStillPoses(const ClipFrames& frames, const std::string& name, const StillPoseOptions& options,
                             const std::function<void(int, int)>& progress) {
  const int total = frames.count;
  const TagDetector detector(options.detector);
  StillPoseScan scan;
  Run run;
  cv::Mat frame, grey, small, previous;
  std::vector<std::pair<double, std::pair<int, cv::Mat>>> quiet;  // the quietest frames (motion, frame)
  for (int i = 0;; ++i) {
    const auto start = std::chrono::steady_clock::now();
    if (!frames.next(frame) || frame.empty()) break;
    if (frame.channels() == 1) grey = frame.clone();
    else cv::cvtColor(frame, grey, cv::COLOR_BGR2GRAY);
    scan.decode_seconds += Seconds(start);
    cv::resize(grey, small, cv::Size(grey.cols / kMotionScale, grey.rows / kMotionScale), 0, 0, cv::INTER_AREA);
    if (i == 0) {
      scan.first_frame = grey.clone();
      scan.width = grey.cols;
      scan.height = grey.rows;
    }
    const double motion = i == 0 ? 1.0 : ChangedFraction(small, previous, options.change_grey);
    scan.motion.push_back(motion);
    bool still = motion < options.still_fraction;
    if (still && run.first >= 0) still = ChangedFraction(small, run.start_small, options.change_grey) < options.still_fraction;
    if (still) {
      if (run.first < 0) run = {i - 1, previous.clone(), {}};
      if (i - run.first >= options.settle_frames && static_cast<int>(run.kept.size()) < options.frames_per_pose)
        run.kept.emplace_back(i, grey.clone());
    } else if (run.first >= 0) {
      FinishRun(run, i - 1, options, detector, scan);
      run = {};
    }
    if (i > 0 && (static_cast<int>(quiet.size()) < kFallbackCandidates || motion < quiet.back().first)) {
      if (static_cast<int>(quiet.size()) == kFallbackCandidates) quiet.pop_back();
      quiet.push_back({motion, {i, grey.clone()}});
      std::sort(quiet.begin(), quiet.end(), [](const auto& a, const auto& b) { return a.first < b.first; });
    }
    std::swap(previous, small);
    ++scan.frames;
    if (progress && scan.frames % 30 == 0) progress(scan.frames, total);
  }
  if (scan.frames == 0) throw InputError(name, "", "has no frames that decode", "give the calibration clip");
  if (run.first >= 0) FinishRun(run, scan.frames - 1, options, detector, scan);
  if (scan.poses.empty()) {
    if (quiet.empty()) quiet.push_back({0.0, {0, scan.first_frame}});
    ChooseFallback(quiet, detector, scan);
  }
  return scan;
}

}  // namespace skjump
