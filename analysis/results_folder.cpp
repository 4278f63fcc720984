// AnalysisFromResults: an analysis rebuilt from the files WriteTrialOutputs wrote, for
// `skjump overlay --results DIR` (no calibration, decoding or tracking again).
#include "analysis/analyze_trial.h"
#include "core/error.h"
#include "core/landmarks.h"

namespace fs = std::filesystem;

namespace skjump {
namespace {

fs::path RequireFile(const fs::path& dir, const char* name, const char* what) {
  const fs::path path = dir / name;
  if (!fs::is_regular_file(path))
    throw InputError(path.string(), "", std::string("is missing: the results folder has no ") + what,
                     "give the folder that 'skjump analyze --out DIR' wrote");
  return path;
}

void RequireFolder(const fs::path& dir) {
  if (!fs::is_directory(dir))
    throw InputError(dir.string(), "", "is not a folder", "give the results folder that 'skjump analyze --out DIR' wrote");
}

// The filter the analysis used, as kinematics.json records it (analyze's --cutoff and --no-split).
KinematicsOptions RecordedKinematicsOptions(const fs::path& file) {
  const Json document = ReadJsonFile(file);
  KinematicsOptions options = AnalysisKinematicsDefaults();
  if (!document.contains("filter") || !document.at("filter").is_object())
    throw InputError(file.string(), "field 'filter'", "is missing", "analyse the trial again with 'skjump analyze'");
  const Json& filter = document.at("filter");
  const std::string mode = filter.value("mode", "auto");
  if (mode == "fixed") {
    options.cutoff_mode = CutoffMode::kFixed;
    options.cutoff_hz = filter.at("cutoff").get<double>();
  } else if (mode == "auto-pooled") {
    options.cutoff_mode = CutoffMode::kAutoPooled;
  } else if (mode == "none") {
    options.cutoff_mode = CutoffMode::kNone;
  } else if (mode != "auto") {
    throw InputError(file.string(), "field 'filter.mode'", "is '" + mode + "'", "analyse the trial again with 'skjump analyze'");
  }
  options.order = filter.value("order", options.order);
  options.max_gap = filter.value("max_gap", options.max_gap);
  // A split is recorded with its frame. Null: --no-split, or no take-off to split at, where the
  // split filter is the unsplit one.
  options.split_at_takeoff = filter.contains("split_at_takeoff_frame") && !filter.at("split_at_takeoff_frame").is_null();
  return options;
}

}  // namespace

fs::path TrialOfResults(const fs::path& dir) {
  RequireFolder(dir);
  if (fs::is_regular_file(dir / "trial.json")) return dir / "trial.json";
  const Json results = ReadJsonFile(RequireFile(dir, "results.json", "results.json (to find the trial)"));
  const std::string file = results.value("trial", Json::object()).value("file", "");
  if (file.empty() || !fs::is_regular_file(file))
    throw InputError((dir / "results.json").string(), "field 'trial.file'",
                     "names the trial '" + file + "', which is not found from here",
                     "give the trial file: skjump overlay TRIAL.json --results DIR");
  return file;
}

TrialAnalysis AnalysisFromResults(const Trial& trial, const fs::path& dir, const AnalyzeProgress& progress) {
  RequireFolder(dir);
  const fs::path calib = RequireFile(dir, "calib.json", "calibration (calib.json)");
  const fs::path landmarks = RequireFile(dir, "landmarks.csv", "landmarks (landmarks.csv)");
  const fs::path kinematics = RequireFile(dir, "kinematics.json", "kinematics record (kinematics.json)");
  if (!trial.video) throw InputError(trial.path.string(), "field 'video'", "is missing", "name the trial's video file");

  TrialAnalysis analysis;
  analysis.trial = trial;
  if (IsCameraFilePath(*trial.video)) {  // the header's fps and trigger, as the analysis took them
    CameraFileOptions header_only;
    header_only.allow_gaps = true;  // only the metadata is read here; the gap was accepted by the analysis
    VideoReader video(*trial.video, TrialVideoFpsOverride(trial), VideoReader::Pixels::kGray, 0, header_only);
    analysis.camera_header = ApplyCameraHeader(analysis.trial, video.info(), video.issues());
  }
  {
    StageTimer timer(analysis.times, "results");
    if (progress) progress("results", "reading " + dir.string());
    analysis.calibration = LoadCalibrationFile(calib);
    analysis.pixels = ReadLandmarkCsv(landmarks.string(), LandmarkUnit::kPixels);
    analysis.landmark_source = "results folder";
    analysis.video_width = analysis.calibration.calibration.width();
    analysis.video_height = analysis.calibration.calibration.height();
    // A folder of another trial: its calibration is for another camera setting.
    const auto size = VideoFrameSize(*trial.video);
    if (size && (size->x() != analysis.video_width || size->y() != analysis.video_height))
      throw InputError(calib.string(), "",
                       "is for " + std::to_string(analysis.video_width) + "x" + std::to_string(analysis.video_height) +
                           " pixel images but the trial's video " + trial.video->string() + " is " + std::to_string(size->x()) +
                           "x" + std::to_string(size->y()),
                       "give the results folder of this trial");
    if (progress)
      progress("results", "landmarks from " + landmarks.string() + " (" + std::to_string(analysis.pixels.rows()) +
                              " frames, not tracked again)");
  }
  AnalyzeOptions options;
  options.kinematics = RecordedKinematicsOptions(kinematics);
  ForceKinematicsAndSync(analysis, options, landmarks.string(), progress);
  return analysis;
}

}  // namespace skjump
