#pragma once
// overlay.mp4 (and `skjump overlay`): the trial's video with the measured landmarks, angles,
// CoG and force curve drawn on every frame (vision/overlay.h), H.264 at the video's frame rate.
#include <filesystem>
#include <optional>

#include <opencv2/core.hpp>

#include "vision/camera_file_source.h"
#include "calib/plane_calibration.h"
#include "core/landmarks.h"
#include "kinematics/kinematics.h"
#include "sync/force_analysis.h"
#include "vision/overlay.h"

namespace skjump {

struct OverlayVideoOptions {
  int slow_motion = 1;             // written at fps / slow_motion (every frame kept)
  std::optional<cv::Size> crop;    // a window of this size following the athlete's CoG
  std::string title;
  // x264 preset (vision/h264_encoder.h). "veryfast" takes about half the CPU time of x264's
  // default "medium" on a 200-frame 640x480 clip; still H.264 High, yuv420p, which browsers play.
  std::string encoder_preset = "veryfast";
  // overlay_layout.json: every frame's drawn strings and their boxes (vision/overlay.h's
  // OverlayLayout), for tests and tools that check the layout; empty: not written.
  std::filesystem::path layout_file;
  CameraFileOptions source;        // how a camera-file video is opened (--allow-gaps)
  double contrast = 1, brightness = 0;  // display window on the 8-bit frames (vision/contrast_window.h)
};

// The drawing inputs of one frame: tracked pixels as they are, the quantities of the kinematics
// table row of that frame, CoG and velocity through the calibration.
OverlayFrame OverlayFrameAt(int frame, const LandmarkSeries& pixels, const KinematicsResult& kinematics,
                            const PlaneCalibration& calibration);
// Distance marks (0..5 m at the edge's height), CoG path, force inset.
OverlayScene MakeOverlayScene(const KinematicsResult& kinematics, const PlaneCalibration& calibration,
                              const std::optional<ForceAnalysis>& force, const std::string& title);

// Reads `video`, draws every frame and writes `out` (H.264 'avc1') and options.layout_file.
// Returns the frames written.
int WriteOverlayVideo(const std::filesystem::path& video, double fps, const LandmarkSeries& pixels,
                      const KinematicsResult& kinematics, const PlaneCalibration& calibration,
                      const std::optional<ForceAnalysis>& force, const OverlayVideoOptions& options,
                      const std::filesystem::path& out);

}  // namespace skjump
