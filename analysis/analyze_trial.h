#pragma once
// The whole pipeline of one trial (`skjump analyze`): calibration, landmarks (from the trial's
// landmark file, a DeepLabCut export, or tracked from seed points), kinematics, force metrics
// and the video/force sync check when a force recording is given. Pure orchestration of the
// modules below; AnalyzeTrial reads the trial's inputs and returns values, WriteTrialOutputs
// writes the result folder.
#include <chrono>
#include <filesystem>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "core/export_table.h"
#include "analysis/camera_header.h"
#include "analysis/stage_timer.h"
#include "analysis/uncertainty.h"
#include "calib/calibrate.h"
#include "core/json_file.h"
#include "core/trial.h"
#include "kinematics/kinematics.h"
#include "sync/analog_recording.h"
#include "sync/force_analysis.h"
#include "sync/video_sync.h"
#include "vision/landmark_tracker.h"
#include "vision/seed_sensitivity.h"

namespace skjump {

// The analysis's kinematics: Winter's residual analysis picks each coordinate's cutoff, and the
// in-run and the flight are filtered apart (split at the take-off). On tracked landmarks the
// study's fixed 6 Hz across the take-off moves the posture by up to 3.5 deg (knee) at the abrupt
// take-off (README, "Filtering"); `--cutoff 6 --no-split` is the study's method.
inline KinematicsOptions AnalysisKinematicsDefaults() {
  KinematicsOptions kinematics;
  kinematics.cutoff_mode = CutoffMode::kAuto;
  kinematics.split_at_takeoff = true;
  return kinematics;
}

struct AnalyzeOptions {
  CalibrateOptions calibrate;
  KinematicsOptions kinematics = AnalysisKinematicsDefaults();
  ForceOptions force;           // defaults; the trial's "force" object overrides them
  TrackerOptions tracker;
  bool overlay = true;        // write overlay.mp4
  bool report = true;         // write report.html
  int overlay_slow_motion = 1;  // overlay's container rate = fps / this
  std::optional<cv::Size> overlay_crop;  // crop around the athlete (px of the input video)
  CsvStyle csv_style = CsvStyle::kPlain;   // every CSV written (--csv-dialect)
  std::string label;                       // the trial's name in the export rows (TrialLabel's default when empty)
  CameraFileOptions video;      // --allow-gaps: bridge a gap in an image sequence (reported)
  UncertaintyOptions uncertainty;  // the 95 % intervals (analysis/uncertainty.h); enabled = false: none
};

// One line of progress, e.g. "tracking 40 %".
using AnalyzeProgress = std::function<void(const std::string& stage, const std::string& message)>;


struct TrialAnalysis {
  Trial trial;
  // Where the results name the trial file when it is not trial.path: analyze's own trial.json of
  // a new recording, read from the staging folder while it runs.
  std::optional<std::filesystem::path> trial_file;
  CalibrationResult calibration;
  std::string landmark_source;  // "landmarks file", "DeepLabCut", "tracked from seeds"
  LandmarkSeries pixels;        // the landmarks in the video's pixels
  std::optional<TrackResult> tracking;
  // How far each tracked landmark moves when the seeds move by 2 px (vision/seed_sensitivity.h).
  std::optional<SeedSensitivity> seed_sensitivity;
  int video_frames = 0;
  int video_width = 0, video_height = 0;
  KinematicsResult kinematics;
  std::optional<AnalogRecording> recording;
  std::optional<ForceAnalysis> force;
  ForceOptions force_options;   // the options the force was analysed with (the trial's)
  std::string trigger_photocell;  // the camera's trigger cell, e.g. "pc12"
  std::optional<SyncCheck> sync;
  std::string sync_problem;     // why there is no sync check though there is a force file
  double frame0_time = 0;       // s, trial time of video frame 0
  // What the camera file's header gave the trial (fps, trigger latency), for MRAW/CINE/image sequences.
  std::optional<CameraHeaderUse> camera_header;
  std::optional<UncertaintyResult> uncertainty;  // the intervals (analyze --uncertainty N)
  std::vector<StageTime> times;
};

// Runs every stage. Throws InputError naming the file for bad inputs (a missing file, a
// landmark file for another video, a calibration for another image size, ...).
TrialAnalysis AnalyzeTrial(const Trial& trial, const AnalyzeOptions& options, const AnalyzeProgress& progress = {});

// A calibration made earlier (calib.json of `skjump calibrate` or of an analysis): the mapping,
// and its report's warnings, which concern every trial analysed with it (the quality section).
CalibrationResult LoadCalibrationFile(const std::filesystem::path& path);

// The stages after the landmarks (analysis.pixels and .calibration set): the force from the
// trial's recording, the kinematics on the trial's clock (`landmark_file` named in messages) and
// the sync check. Part of AnalyzeTrial; AnalysisFromResults runs it on a results folder.
void ForceKinematicsAndSync(TrialAnalysis& analysis, const AnalyzeOptions& options, const std::string& landmark_file,
                            const AnalyzeProgress& progress = {});

// The analysis of a results folder that WriteTrialOutputs wrote (`skjump overlay --results`):
// the calibration of DIR/calib.json and the landmarks of DIR/landmarks.csv as they are (no
// calibration or tracking again), the kinematics recomputed from them with the filter recorded
// in DIR/kinematics.json, the force from the trial's recording. `trial` is the analysed trial.
// Throws InputError naming the folder or the file of it that is missing or unreadable.
TrialAnalysis AnalysisFromResults(const Trial& trial, const std::filesystem::path& dir, const AnalyzeProgress& progress = {});

// The trial a results folder was analysed from: DIR/trial.json when analyze wrote one (a new
// recording given by its files), else the trial file named in DIR/results.json. InputError when
// neither exists.
std::filesystem::path TrialOfResults(const std::filesystem::path& dir);

// results.json (the documented names as keys; schema in data/schema/results.schema.json).
Json ResultsDocument(const TrialAnalysis& analysis);

// Writes every output of docs/file_formats.md into `dir` (a staging folder: the caller commits it):
// results.json, kinematics.csv, by_distance.csv, takeoff_posture.csv, kinematics.json,
// landmarks.csv, calib.json, force.json, force_curve.csv and force_metrics.csv (with a force
// file), trial.xlsx (posture, by_distance, force_metrics sheets), overlay.mp4 (and
// overlay_layout.json), plot_data.json (the report's plot series and the overlay's frame times,
// for `skjump compare`), report.html. Stage times are appended to `analysis.times`. Returns
// results.json's document.
Json WriteTrialOutputs(TrialAnalysis& analysis, const AnalyzeOptions& options, const std::filesystem::path& dir,
                       const AnalyzeProgress& progress = {});

}  // namespace skjump
