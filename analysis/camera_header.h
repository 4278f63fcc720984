#pragma once
// What a camera file's own header contributes to a trial (docs/camera_files.md): its frame rate
// becomes the trial's fps and its trigger frame the video time of the trigger (trigger_latency =
// -trigger frame / fps), unless trial.json states them; each use is recorded, for the summary,
// results.json ("video_header") and the quality section.
#include <optional>
#include <string>
#include <vector>

#include "core/json_file.h"
#include "core/trial.h"
#include "vision/video_reader.h"

namespace skjump {

struct CameraHeaderUse {
  std::string format;            // "mraw", "cine", "image_sequence"
  std::string header;            // the file the metadata came from
  int bit_depth = 8;
  double header_fps = 0;         // 0: the header states none
  std::optional<int> trigger_frame;  // frame index of the trigger (-start frame)
  std::vector<std::string> taken;    // trial fields set from the header: "fps", "trigger_latency"
  std::optional<ContrastWindow> contrast;
  std::vector<std::string> warnings;  // trial.json disagreeing with the header, bridged gaps
};

// The frame-rate override to open the trial's video with: trial.json's fps when it states one
// (or the video is a container, as before), else 0 so the camera header's rate is used.
double TrialVideoFpsOverride(const Trial& trial);

// Applies the header of `info` (a camera file; nullopt for a container) to `trial`.
std::optional<CameraHeaderUse> ApplyCameraHeader(Trial& trial, const VideoInfo& info, const std::vector<VideoIssue>& issues);

// results.json's "video_header": {"format", "header", "bit_depth", "fps", "trigger_frame",
// "taken_from_header", "contrast_window"}.
Json CameraHeaderJson(const CameraHeaderUse& use);
// One line for the console summary, e.g. "video header video.cih: 12-bit, 240 fps -> fps, trigger frame 12 -> trigger_latency -0.05 s".
std::string CameraHeaderLine(const CameraHeaderUse& use);

}  // namespace skjump
