#pragma once
// trial.json: one recorded (or synthetic) jump and everything needed to analyse it (docs/file_formats.md §1).
// Paths inside are relative to the trial file and are returned resolved.
//
// {
//   "video": "video.mp4", "fps": 240, "trigger_latency": 0.0,
//   "calibration": {"image": "calib.png", "origin_px": [u, v], "rotation_deg": 0,
//                   "tag_size": 0.5, "frame_size": 2.0, "points": "points.csv", "file": "calib.json",
//                   "plane_offset": 0.0},
//   "force": {"file": "force.csv", "sample_rate": 2000, "protocol": "experiment_2",
//             "columns": {"Fa": "Fa", ...}, "factors": {"Fa": 1.0}},
//   "athlete": {...} or "athlete.json",
//   "hill": "hakuba_k90_takeoff",
//   "landmarks": "landmarks.csv", "seeds": "seeds.csv" (or "auto": found on the joint markers),
//   "markers": "auto" | "on" | "off"
// }
#include <filesystem>
#include <map>
#include <optional>
#include <string>

#include <Eigen/Core>

#include "core/athlete.h"
#include "core/json_file.h"

namespace skjump {

struct CalibrationSource {
  std::optional<std::filesystem::path> image;   // still image or clip of the 2 m frame
  std::optional<std::filesystem::path> points;  // u,v,x,y control points (clicked corners, posts)
  std::optional<std::filesystem::path> file;    // an existing calib.json
  std::optional<std::filesystem::path> intrinsics;  // OpenCV camera matrix + distortion
  std::optional<Eigen::Vector2d> origin_px;     // pixel of the take-off edge in the image
  double rotation_deg = 0;   // frame tilt; 0 = bottom edge horizontal
  double tag_size = 0.5;     // m, black-border edge of each AprilTag
  double frame_size = 2.0;   // m, side of the square frame (tag centre to tag centre)
  double plane_offset = 0;   // m, athlete's landmark plane nearer the camera than the frame
};

struct ForceSource {
  std::filesystem::path file;
  double sample_rate = 0;  // Hz; 0 = take it from the file's t column
  std::string protocol = "experiment_2";
  std::map<std::string, std::string> columns;  // channel name (t, Fa, pc12, ...) -> file column
  std::map<std::string, double> factors;       // channel name -> factor to SI (e.g. N per V)
};

struct Trial {
  std::filesystem::path path;  // the trial.json itself
  std::filesystem::path dir;   // its folder
  std::optional<std::filesystem::path> video;
  double fps = 240;
  double trigger_latency = 0;  // s, video frame 0 = trigger photocell time + latency
  CalibrationSource calibration;
  std::optional<ForceSource> force;
  Athlete athlete;
  std::filesystem::path hill;  // in-run geometry file
  std::optional<std::filesystem::path> landmarks;
  std::optional<std::filesystem::path> seeds;
  bool auto_seeds = false;  // "seeds": "auto": from the joint markers on the frame where all are seen
  Json raw;  // the file as read, for fields read by other modules
};

// Reads and validates a trial file: every named file must exist, numbers in range
// (fps 1-100000, |latency| < 1 s). Throws InputError naming trial.json and the field.
Trial LoadTrial(const std::filesystem::path& path);

// Writes a trial as JSON with paths relative to `dir`.
Json TrialToJson(const Trial& trial, const std::filesystem::path& dir);

}  // namespace skjump
