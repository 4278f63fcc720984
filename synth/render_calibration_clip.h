#pragma once
// calib_clip.mp4 of a synthetic trial: the 2 m AprilTag frame carried through the field of view
// and held still a moment at several places along the in-run and past the edge (some poses
// tilted, each a few cm off the athlete's plane), moving between them with motion blur. The
// "placed" pose is calib.png's (in the athlete's plane, bottom edge horizontal); its tag 0 centre
// is the world position a user would measure (--frame-position). The truth (each pose's still
// frames and frame -> world pose, the camera with its distortion) goes to truth/calib_clip.json.
// Either camera side: the frame faces the camera (FrameFacing), tilts are about its own axes.
#include <filesystem>
#include <vector>

#include <Eigen/Core>

#include "calib/camera_model.h"
#include "core/inrun_profile.h"
#include "core/json_file.h"
#include "synth/render_calibration.h"
#include "synth/render_video.h"

namespace skjump {

// One place of the frame: world = rotation * frame + origin, frame system as in
// calib/control_points.h (origin at tag 0's centre, x along the bottom edge, y up, z out of it).
struct CalibClipPose {
  Eigen::Matrix3d rotation = Eigen::Matrix3d::Identity();
  Eigen::Vector3d origin = Eigen::Vector3d::Zero();  // m, world
  double yaw_deg = 0, pitch_deg = 0;                 // tilt about the frame's vertical / horizontal axis
  Eigen::Matrix3d facing = Eigen::Matrix3d::Identity();  // untilted rotation: FrameFacing (the camera's side)
  bool placed = false;
  int first_frame = 0, last_frame = 0;               // still frames (inclusive)
};

struct CalibClipOptions {
  double fps = 30;           // frames per second of the clip
  double hold_s = 0.4;       // s, held still at each pose
  double move_s = 0.4;       // s, carried from one pose to the next
  double exposure_s = 1.0 / 250;  // s, shutter (motion blur while carried)
  // "mp4", or a camera file format (vision/camera_file_writer.h: mraw12, cine, png, ...) written in
  // grey at the clip's fps; `out` is then the stem (DIR/calib_clip -> calib_clip.mraw + .cih, ...).
  std::string format = "mp4";
};

struct CalibClipTruth {
  std::vector<CalibClipPose> poses;
  int frames = 0;
  double fps = 0;
  std::string codec;
  std::string video = "calib_clip.mp4";  // the file or pattern, relative to the trial folder
  // truth/calib_clip.json: video, fps, frames, camera, poses (frames, rotation, origin, tag centres).
  Json ToJson(const CameraModel& camera, const CalibrationTargetOptions& target) const;
};

// The default itinerary for this camera and hill: five poses from 6 m before the edge to 5.5 m
// after it, the placed one being calib.png's frame (`placed`). Frames are not yet assigned.
std::vector<CalibClipPose> DefaultCalibClipPoses(const CameraModel& camera, const InrunProfile& hill,
                                                 const CalibrationTargetOptions& target, const RenderOptions& render,
                                                 const CalibrationTargetLayout& placed);

// Renders the clip (frames assigned to the poses in order: hold, move, hold, ...) and writes
// `out` (atomically; a camera file from the stem `out`). `render` gives size, noise, seed and barrier; its fps and exposure are
// replaced by the clip's.
CalibClipTruth RenderCalibrationClip(const CameraModel& camera, const InrunProfile& hill, const CalibrationTargetOptions& target,
                                     const RenderOptions& render, std::vector<CalibClipPose> poses,
                                     const CalibClipOptions& clip, const std::filesystem::path& out);

}  // namespace skjump
