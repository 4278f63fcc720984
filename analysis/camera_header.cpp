#include "analysis/camera_header.h"

#include <algorithm>
#include <cmath>
#include <filesystem>

#include "core/string_printf.h"

namespace skjump {

double TrialVideoFpsOverride(const Trial& trial) {
  if (trial.raw.contains("fps") || !trial.video || !IsCameraFilePath(*trial.video)) return trial.fps;
  return 0;
}

std::optional<CameraHeaderUse> ApplyCameraHeader(Trial& trial, const VideoInfo& info, const std::vector<VideoIssue>& issues) {
  if (info.format == "container") return std::nullopt;
  CameraHeaderUse use;
  use.format = info.format;
  use.header = info.header.filename().string();
  use.bit_depth = info.bit_depth;
  use.header_fps = info.FpsFromHeader() ? info.container_fps : 0;
  use.trigger_frame = info.TriggerFrame();
  use.contrast = info.contrast;
  if (use.header_fps > 0) {
    if (!trial.raw.contains("fps")) {
      trial.fps = use.header_fps;
      use.taken.push_back("fps");
    } else if (std::abs(trial.fps - use.header_fps) > 1e-6 * use.header_fps) {
      use.warnings.push_back(StringPrintf("trial.json's fps %g overrides the %g fps the camera header %s states", trial.fps,
                                          use.header_fps, use.header.c_str()));
    }
  }
  if (use.trigger_frame) {
    const double latency = -*use.trigger_frame / trial.fps;
    if (!trial.raw.contains("trigger_latency")) {
      trial.trigger_latency = latency;
      use.taken.push_back("trigger_latency");
    } else if (std::abs(trial.trigger_latency - latency) > 0.5 / trial.fps) {
      use.warnings.push_back(StringPrintf("trial.json's trigger_latency %.4f s overrides the %.4f s of the trigger frame %d in %s",
                                          trial.trigger_latency, latency, *use.trigger_frame, use.header.c_str()));
    }
  }
  for (const VideoIssue& issue : issues)
    if (issue.kind == "dropped") use.warnings.push_back("video: " + issue.detail);
  return use;
}

Json CameraHeaderJson(const CameraHeaderUse& use) {
  Json j = {{"format", use.format},
            {"header", use.header},
            {"bit_depth", use.bit_depth},
            {"fps", use.header_fps > 0 ? Json(use.header_fps) : Json(nullptr)},
            {"trigger_frame", use.trigger_frame ? Json(*use.trigger_frame) : Json(nullptr)},
            {"taken_from_header", use.taken},
            {"contrast_window", use.contrast ? Json::array({use.contrast->lo, use.contrast->hi}) : Json(nullptr)}};
  return j;
}

std::string CameraHeaderLine(const CameraHeaderUse& use) {
  std::string line = "video header " + use.header + " (" + use.format + "): " + std::to_string(use.bit_depth) + "-bit";
  if (use.header_fps > 0) line += StringPrintf(", %g fps", use.header_fps) + (std::count(use.taken.begin(), use.taken.end(), "fps") ? " (used)" : " (trial.json's fps used)");
  if (use.trigger_frame)
    line += StringPrintf(", trigger at frame %d", *use.trigger_frame) +
            (std::count(use.taken.begin(), use.taken.end(), "trigger_latency") ? " (used as the trigger latency)" : " (trial.json's trigger_latency used)");
  if (use.contrast) line += StringPrintf("; 8-bit processing through the contrast window %g-%g of %d levels", use.contrast->lo, use.contrast->hi, 1 << use.bit_depth);
  return line;
}

}  // namespace skjump
