#pragma once
// The still poses of the calibration frame in a clip (issue 16: the frame carried through the
// field and held still a moment at each place). One pass over the video: each frame's motion is
// the share of pixels (grey, 4x4 averaged) that changed by more than `change_grey` against the
// previous frame and against the first frame of the current still run; a run of at least
// `min_still_frames` quiet frames is a still pose. The frame's tags are detected only in a few
// frames of each run (kept while reading) and averaged with AverageTags, which also checks that
// the corners did not move (sharp, within 0.5 px of their median), so decoding dominates the cost.
#include <filesystem>
#include <functional>
#include <string>
#include <vector>

#include <opencv2/core.hpp>

#include "calib/tag_averaging.h"
#include "calib/tag_detection.h"

namespace skjump {

struct StillPoseOptions {
  double change_grey = 6;          // grey levels (of the 4x4 average) that count as a change
  double still_fraction = 0.0005;  // share of changed pixels below which a frame is still
  int min_still_frames = 5;        // "several frames"
  int settle_frames = 1;           // frames skipped at a run's start (the frame settling)
  int frames_per_pose = 5;         // frames of a run whose tags are detected and averaged
  int min_tags = 2;                // frame tags a pose needs (each gives 4 corners)
  TagDetectorOptions detector;
};

struct StillPose {
  int first_frame = 0, last_frame = 0;  // the still run (inclusive)
  AveragedTags tags;                    // averaged over the run's detected frames
  Eigen::Vector2d centre_px = Eigen::Vector2d::Zero();  // mean of the tag centres
  cv::Mat picture;                      // grey, one of its frames
};

struct StillPoseScan {
  std::vector<StillPose> poses;
  int frames = 0;
  int width = 0, height = 0;
  std::vector<double> motion;       // per frame: share of changed pixels against the previous frame
  std::vector<std::string> notes;   // runs rejected and why
  cv::Mat first_frame;              // grey, the clip's first frame (automatic lines)
  cv::Mat best_frame;               // grey, the frame of the pose with most tags (a debug picture)
  // The fallback's best single frame when no pose was found: the quietest frame with the most tags.
  int fallback_frame = -1;
  std::vector<TagDetection> fallback_tags;
  double decode_seconds = 0, detect_seconds = 0;
};

// The clip's frames in order: the next one into `frame` (grey CV_8UC1 or BGR CV_8UC3), false at
// the end. A camera file (MRAW, CINE, image sequence) comes through vision/clip_frames.h, which
// calib cannot include.
using ClipFrameSource = std::function<bool(cv::Mat& frame)>;
struct ClipFrames {
  ClipFrameSource next;  // empty: none given
  int count = 0;         // frames the source holds (for the progress; <= 0 when unknown)
};

// Scans a video file (FFmpeg). Throws InputError when it cannot be opened or has no frames.
// `progress(done, total)` is called every 30 frames.
StillPoseScan FindStillPoses(const std::filesystem::path& clip, const StillPoseOptions& options,
                             const std::function<void(int, int)>& progress = {});

// Scans the frames of `frames`; `name` names the clip in errors.
StillPoseScan FindStillPoses(const ClipFrames& frames, const std::string& name, const StillPoseOptions& options,
                             const std::function<void(int, int)>& progress = {});

}  // namespace skjump
