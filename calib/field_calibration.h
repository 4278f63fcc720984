#pragma once
// `skjump calibrate CLIP` and `calibrate IMAGE --lines FILE`: the whole-field calibration from
// what a jumping hill allows (issue 16). The clip's still poses of the frame (still_poses.h), an
// image's tags, lines straight in the world (pixel_lines.h, auto_lines.h) and control points go
// into one joint fit (field_fit.h); its predicted error over the picture (error_map.h) is kept.
//
// Placement: one pose stands in the athlete's plane and defines the world ("placed"): pose
// `pose` (1-based, in the clip's order), else, of the poses facing the camera (the four tag
// centres as wide as high within 3 %), the one whose tags are nearest the origin pixel;
// with --frame-position and several poses, --pose is needed. World points alone also place it.
// Fallback (documented in the README): a clip where the frame never stands still, or stands still
// at one place only, gets the single-image calibration (calibrate.h) of its best frame (the
// quietest with most tags) or of its one still pose, with a warning.
#include <filesystem>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "calib/calibrate.h"
#include "calib/error_map.h"
#include "calib/field_fit.h"
#include "calib/still_poses.h"
#include "core/trial.h"

namespace skjump {

struct FieldCalibrateOptions {
  CalibrateOptions base;     // placement, frame and tag size, plane offset, distortion, camera distance
  std::optional<int> pose;   // 1-based: the placed pose
  StillPoseOptions still;
};

struct FieldCalibrateInputs {
  std::filesystem::path input;              // clip or still image of the frame
  std::vector<PixelPolyline> lines;         // lines file and/or automatic lines
  std::vector<ControlPoint> points;         // world control points (--points)
  // The clip's frames when `input` is a camera file (vision/clip_frames.h); empty: FFmpeg reads it.
  ClipFrames frames;
};

struct FieldCalibration {
  PlaneCalibration calibration;
  std::optional<FieldFit> fit;                // the joint fit; empty for the fallback
  std::optional<CalibrationResult> fallback;  // the single-image calibration
  std::vector<StillPose> poses;               // still poses found (a still image: one)
  int placed = -1;                            // index into poses
  int frames = 0;                             // frames read (1 for an image)
  std::vector<std::string> notes, warnings;
  ErrorField error_field;
  std::vector<AthleteError> athlete;          // at X = -5, 0, +5 m (Y 1 m)
  cv::Mat picture;                            // grey frame for the error map (the placed pose's)
  int lines = 0;
  std::vector<PixelPolyline> lines_used;      // the lines given to the fit (file and automatic)
  double decode_seconds = 0, detect_seconds = 0, fit_seconds = 0;

  // calib.json: the mapping plus "report" (method, poses, the fit, warnings, error_field).
  Json ToJson() const;
  std::string ToText() const;  // the console summary
};

// True when `path` is a video (not a still image OpenCV reads). Camera files (MRAW, CINE, image
// folders and patterns) are clips too; vision/clip_frames.h's IsCalibrationClipInput names them.
bool IsCalibrationClip(const std::filesystem::path& path);

FieldCalibration CalibrateField(const FieldCalibrateInputs& inputs, const FieldCalibrateOptions& options,
                                const std::function<void(const std::string&)>& progress = {});

// The result as the rest of the pipeline takes a calibration: the mapping, the picture, and a
// report carrying the warnings, the error field and the joint fit (under extra).
CalibrationResult ToCalibrationResult(const FieldCalibration& field);

// analyze's path for a trial whose calibration.image is a clip: its origin_px (or frame_position
// with calibration.clip_pose), rotation_deg, tag_size, frame_size, plane_offset, distortion and
// points, `overrides` (the options) first. `frames`: the clip's frames when it is a camera file.
CalibrationResult CalibrateClipOfTrial(const Trial& trial, const CalibrateOptions& overrides, const ClipFrames& frames = {});

}  // namespace skjump
