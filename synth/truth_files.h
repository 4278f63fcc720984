#pragma once
// The truth files of a synthetic trial (PREAMBLE "Shared formats"):
//   truth/frames.csv   per video frame: frame,t, <name>_u,_v,_x,_y,_visible for the seven
//                      landmarks, CGx,CGy,Vx,Vy,V, the angles of docs/kinematic_quantities.md, kappa_dot,tau_dot
//   truth/takeoff.json the posture at the ankle's X = 0 crossing and at the 0 m photocell, the
//                      by-distance values at 0..5 m, the force metrics (method and physical),
//                      the photocell times and the sync offset
//   seeds.csv          the truth pixels of every landmark in one early frame where all seven are
//                      visible (landmark file format), to start a tracker
// Everything is evaluated from the analytic motion (not from frames): the by-distance and
// take-off instants are found by root finding on the ankle's X.
#include <array>
#include <functional>
#include <string>

#include "calib/camera_model.h"
#include "core/json_file.h"
#include "synth/force_recording.h"
#include "synth/force_truth.h"
#include "synth/motion_model.h"
#include "synth/truth_posture.h"

namespace skjump {

struct VideoTiming {
  double frame0_time = 0;  // trial clock of frame 0 (trigger photocell + latency)
  double fps = 240;
  int frames = 0;
  double latency = 0;
  double FrameTime(int n) const { return frame0_time + n / fps; }
  double FrameOf(double t) const { return (t - frame0_time) * fps; }
};

// Whether each landmark of a pose is visible in the video (in the image, not behind the barrier).
using VisibilityFunction = std::function<std::array<bool, 7>(const BodyPose&)>;

struct TruthCamera {
  CameraModel camera;
  double plane_offset = 0;  // m, athlete's landmarks this much nearer the camera (TowardsCamera)
  // Camera shake of frame n (px, added to every projected pixel of that frame); empty = none.
  std::function<Eigen::Vector2d(int)> shake;
  Eigen::Vector2d Pixel(const Eigen::Vector2d& world, int frame) const;
};

// All section-7 quantities of the motion at time t, with the angle rates.
struct TruthSample {
  double t = 0;
  BodyPose pose;
  Eigen::Vector2d cog = Eigen::Vector2d::Zero(), velocity = Eigen::Vector2d::Zero();
  TruthPosture posture;
  double kappa_dot = 0, tau_dot = 0;
};
TruthSample SampleTruth(const SynthMotion& motion, double t);

std::string TruthFramesCsv(const SynthMotion& motion, const VideoTiming& video, const TruthCamera& camera,
                           const VisibilityFunction& visible);

// The first frame in which all seven landmarks are visible (-1 if none) and its seed file text.
int FirstFullyVisibleFrame(const SynthMotion& motion, const VideoTiming& video, const VisibilityFunction& visible);
std::string SeedsCsv(const SynthMotion& motion, const VideoTiming& video, const TruthCamera& camera, int frame);

struct TakeoffTruthInputs {
  const SynthMotion* motion = nullptr;
  const ForceRecording* recording = nullptr;
  VideoTiming video;
  ForceMethodSettings method;
  double trigger_photocell = 12;
  Json generator;  // options and choices of the generator, stored under "synthetic"
};
Json TakeoffTruthJson(const TakeoffTruthInputs& inputs);

}  // namespace skjump
