#include "analysis/analyze_trial.h"

#include <cmath>
#include <fstream>

#include "analysis/quality.h"
#include "analysis/trial_force_options.h"
#include "vision/clip_frames.h"
#include "vision/image_sequence_source.h"
#include "core/csv.h"
#include "core/data_path.h"
#include "core/error.h"
#include "core/inrun_profile.h"
#include "kinematics/kinematics_output.h"
#include "calib/field_calibration.h"
#include "calib/world_landmarks.h"
#include "core/sha256.h"
#include "sync/force_report.h"
#include "vision/landmark_file.h"
#include "vision/landmark_import.h"
#include "vision/seed_frame_search.h"
#include "vision/seed_points.h"
#include "vision/video_reader.h"

namespace fs = std::filesystem;

namespace skjump {
namespace {

bool IsDeepLabCutCsv(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  std::string first;
  std::getline(in, first);
  const std::vector<std::string> lines = SplitCsvText(first);  // without a byte-order mark
  return !lines.empty() && lines[0].rfind("scorer", 0) == 0;
}

// A landmark file made for this video: every frame in the clip, every point inside the image.
void CheckLandmarksFitVideo(const LandmarkSeries& pixels, int frames, const PlaneCalibration& calibration, const std::string& source) {
  if (pixels.rows() == 0) throw InputError(source, "", "holds no frames", "digitise or track the landmarks first");
  if (pixels.frames.front() < 0 || pixels.frames.back() >= frames)
    throw InputError(source, "frame " + std::to_string(pixels.frames.back()),
                     "is beyond the video's " + std::to_string(frames) + " frames: the landmarks are for another video",
                     "use the landmark file of this trial's video");
  CheckLandmarksInsideImage(pixels, calibration, source);
}

// "markers": "auto" | "on" | "off" of the trial, else `fallback`.
MarkerMode MarkerModeOfTrial(const Trial& trial, MarkerMode fallback) {
  if (!trial.raw.contains("markers")) return fallback;
  const Json& value = trial.raw.at("markers");
  if (value == "auto") return MarkerMode::kAuto;
  if (value == "on") return MarkerMode::kOn;
  if (value == "off") return MarkerMode::kOff;
  throw InputError(trial.path.string(), "field 'markers'", "must be \"auto\", \"on\" or \"off\"", "the joint markers on the suit");
}

// "seeds": "auto": the joint markers of the frame where all seven are seen and named.
// The markers are named with the jump going where the calibration's world X points.
SeedPoints AutoSeedPoints(const FrameSource& source, int frames, const std::string& trial_file, JumpDirection direction,
                          const AnalyzeProgress& progress) {
  if (progress) progress("seeds", "looking for the frame where the seven joint markers are seen");
  SeedSearchOptions search_options;
  search_options.jump_side = direction == JumpDirection::kLeft ? JumpSide::kLeft : JumpSide::kRight;
  const SeedFrameSearch search = FindSeedFrame(source, frames, search_options);
  if (!search.seeds)
    throw InputError(trial_file, "field 'seeds'", "is \"auto\", but " + search.problem,
                     "name a seeds file (e.g. clicked with skjump digitize), or film with joint markers on the suit");
  if (progress) progress("seeds", "the joint markers on frame " + std::to_string(search.seeds->frame) + " (" +
                                      std::to_string(search.frames_examined) + " frames examined)");
  return {search.seeds->frame, search.seeds->names, search.seeds->points};
}

LandmarkSeries TrialLandmarks(const Trial& trial, VideoReader& video, int frames, TrialAnalysis& analysis,
                              const AnalyzeOptions& options, const AnalyzeProgress& progress) {
  const std::string trial_file = trial.path.string();
  if (trial.landmarks) {
    const fs::path& path = *trial.landmarks;
    LandmarkSeries pixels;
    if (IsDeepLabCutCsv(path)) {
      std::map<std::string, std::string> names;
      if (trial.raw.contains("landmark_names")) names = trial.raw.at("landmark_names").get<std::map<std::string, std::string>>();
      pixels = ReadDeepLabCutCsv(path.string(), names).series;
      analysis.landmark_source = "DeepLabCut";
    } else {
      pixels = ReadLandmarkCsv(path.string(), LandmarkUnit::kPixels);
      analysis.landmark_source = "landmarks file";
    }
    CheckLandmarksFitVideo(pixels, frames, analysis.calibration.calibration, path.string());
    return pixels;
  }
  if (!trial.seeds && !trial.auto_seeds)
    throw InputError(trial_file, "field 'landmarks'", "the trial names neither a landmark file nor seed points",
                     "add \"landmarks\": \"landmarks.csv\" (digitised), \"seeds\": \"seeds.csv\" (one frame, to track from) "
                     "or \"seeds\": \"auto\" (a video with joint markers)");
  const FrameSource source = [&video](int n) -> const cv::Mat& { return video.Frame(n); };
  const JumpDirection direction = ImageJumpDirection(analysis.calibration.calibration);
  const SeedPoints seeds = trial.auto_seeds ? AutoSeedPoints(source, frames, trial_file, direction, progress)
                                            : ReadSeedPoints(*trial.seeds, -1, analysis.video_width, analysis.video_height, frames);
  int reported = -1;
  const auto on_progress = [&](int done, int total) {
    const int percent = total ? 100 * done / total : 100;
    if (progress && percent / 20 != reported) {
      reported = percent / 20;
      progress("track", std::to_string(percent) + " % (" + std::to_string(done) + "/" + std::to_string(total) + " frames)");
    }
  };
  TrackerOptions tracker = options.tracker;
  tracker.markers = MarkerModeOfTrial(trial, tracker.markers);
  analysis.tracking = TrackLandmarks(source, frames, seeds.frame, seeds.names, seeds.points, tracker, on_progress);
  analysis.landmark_source = "tracked from seeds";
  if (progress) progress("track", "seed sensitivity: the seeds moved by 2 px, re-tracked around the seed frame");
  analysis.seed_sensitivity =
      MeasureSeedSensitivity(source, frames, seeds.frame, seeds.names, seeds.points, tracker, *analysis.tracking);
  return analysis.tracking->series;
}

// An input file and its checksum. `staged_dir` -> `final_dir`: a file in the staging folder of
// the results (analyze's own trial.json and seeds) is named at its final place.
Json InputEntry(const std::optional<fs::path>& path, const fs::path& staged_dir = {}, const fs::path& final_dir = {}) {
  if (!path) return nullptr;
  fs::path shown = *path;
  const fs::path inside = path->lexically_relative(staged_dir);
  if (!final_dir.empty() && !inside.empty() && *inside.begin() != "..") shown = final_dir / inside;
  return {{"path", shown.string()}, {"sha256", Sha256OfFile(*path)}};
}

// The video's entry: an image sequence (a folder or pattern) is checksummed as the SHA-256 of its
// images' SHA-256 digests in number order, one per line.
Json VideoInputEntry(const std::optional<fs::path>& path) {
  std::error_code ec;
  if (!path || fs::is_regular_file(*path, ec)) return InputEntry(path);
  std::string digests;
  for (const fs::path& image : SequenceImages(*path)) digests += Sha256OfFile(image) + "\n";
  return {{"path", path->string()}, {"sha256", Sha256Hex(digests)}};
}

Json Sample(const EventSample& sample) {
  Json json = {{"t", sample.t}, {"frame", sample.frame}};
  for (const auto& [name, value] : sample.values) json[name] = std::isfinite(value) ? Json(value) : Json(nullptr);
  return json;
}

Json NumberOrNull(double value) { return std::isfinite(value) ? Json(value) : Json(nullptr); }

}  // namespace

TrialAnalysis AnalyzeTrial(const Trial& trial, const AnalyzeOptions& options, const AnalyzeProgress& progress) {
  TrialAnalysis analysis;
  analysis.trial = trial;
  const std::string trial_file = trial.path.string();
  if (!trial.video) throw InputError(trial_file, "field 'video'", "is missing", "name the trial's video file");

  {
    StageTimer timer(analysis.times, "calibration");
    if (progress) progress("calibrate", "calibrating the athlete's plane");
    if (trial.calibration.file) {
      analysis.calibration = LoadCalibrationFile(*trial.calibration.file);
    } else {
      // A clip of the frame carried through the field: the joint field calibration (calib/field_calibration.h).
      // A camera file (vision/clip_frames.h) is read through its VideoReader.
      const std::optional<CameraClip> camera_clip =
          trial.calibration.image ? OpenCameraClip(*trial.calibration.image, options.video) : std::nullopt;
      analysis.calibration = camera_clip || (trial.calibration.image && IsCalibrationClip(*trial.calibration.image))
                                 ? CalibrateClipOfTrial(trial, options.calibrate, camera_clip ? camera_clip->frames : ClipFrames{})
                                 : CalibrateFromTrial(trial, options.calibrate);
    }
  }

  VideoReader video(*trial.video, TrialVideoFpsOverride(trial), VideoReader::Pixels::kGray, size_t(3) << 30, options.video);
  analysis.camera_header = ApplyCameraHeader(analysis.trial, video.info(), video.issues());
  {
    StageTimer timer(analysis.times, "decode");
    if (progress) progress("video", "decoding " + trial.video->filename().string());
    analysis.video_frames = video.CountFrames();
    analysis.video_width = video.info().width;
    analysis.video_height = video.info().height;
    // Named after the calibration: it is the calibration that belongs to another camera setting.
    const PlaneCalibration& calibration = analysis.calibration.calibration;
    if (calibration.width() != analysis.video_width || calibration.height() != analysis.video_height) {
      const fs::path source = trial.calibration.file ? *trial.calibration.file
                              : trial.calibration.image ? *trial.calibration.image : trial.path;
      throw InputError(source.string(), "",
                       "is a calibration for " + std::to_string(calibration.width()) + "x" + std::to_string(calibration.height()) +
                           " pixel images but the video " + trial.video->string() + " is " + std::to_string(analysis.video_width) +
                           "x" + std::to_string(analysis.video_height),
                       "calibrate with an image taken with the video's camera setting");
    }
    if (video.truncated())
      throw InputError(trial.video->string(), "", "is truncated (" + std::to_string(analysis.video_frames) + " readable frames)",
                       "copy the recording again from the camera");
  }
  {
    StageTimer timer(analysis.times, "landmarks");
    analysis.pixels = TrialLandmarks(trial, video, analysis.video_frames, analysis, options, progress);
  }

  ForceKinematicsAndSync(analysis, options, trial.landmarks ? trial.landmarks->string() : trial.video->string(), progress);
  if (options.uncertainty.enabled) {
    StageTimer timer(analysis.times, "uncertainty");
    if (progress)
      progress("uncertainty", std::to_string(options.uncertainty.draws) + " Monte Carlo draws over the kinematics and force (" +
                                  std::to_string(options.uncertainty.threads) + " threads)");
    UncertaintyOptions uncertainty = options.uncertainty;
    // How carefully the seeds were placed (px RMS), when the trial says: scales the seed source.
    if (trial.raw.contains("seed_error_px")) {
      const Json& value = trial.raw.at("seed_error_px");
      if (!value.is_number() || !(value.get<double>() >= 0))
        throw InputError(trial_file, "field 'seed_error_px'", "must be a number of pixels, 0 or more",
                         "the RMS error of the seed points as placed (2 px by default)");
      uncertainty.seed_error_px = value.get<double>();
    }
    analysis.uncertainty = PropagateUncertainty(analysis, uncertainty);
  }
  return analysis;
}

CalibrationResult LoadCalibrationFile(const fs::path& path) {
  const Json json = ReadJsonFile(path);
  CalibrationResult result;
  result.calibration = PlaneCalibration::FromJson(json, path.string());
  const Json report = json.value("report", Json::object());
  if (report.is_object() && report.contains("warnings") && report.at("warnings").is_array())
    for (const Json& warning : report.at("warnings"))
      if (warning.is_string()) result.report.warnings.push_back(warning.get<std::string>());
  if (report.is_object() && report.contains("error_field")) result.report.extra["error_field"] = report.at("error_field");
  return result;
}

void ForceKinematicsAndSync(TrialAnalysis& analysis, const AnalyzeOptions& options, const std::string& landmark_file,
                            const AnalyzeProgress& progress) {
  const Trial& trial = analysis.trial;
  double trigger_time = 0;
  if (trial.force) {
    StageTimer timer(analysis.times, "force");
    if (progress) progress("force", "force plate and photocells");
    analysis.recording = ReadAnalogRecording(trial.force->file.string(), ImportSettingsOf(trial));
    const InrunProfile hill = InrunProfile::Load(trial.hill);
    analysis.force_options = ForceOptionsOfTrial(trial, options.force);
    analysis.force = AnalyzeForce(*analysis.recording, trial.athlete, hill, analysis.force_options);
    analysis.trigger_photocell = TriggerPhotocellName(trial, hill);
    trigger_time = analysis.force->PhotocellTimeOf(analysis.trigger_photocell);
    if (!std::isfinite(trigger_time))
      throw InputError(trial.force->file.string(), "column '" + analysis.trigger_photocell + "'",
                       "the camera's trigger photocell is not in the recording",
                       "map the trigger photocell's column in trial.json (force.columns), or set force.trigger_photocell");
    analysis.frame0_time = trigger_time + trial.trigger_latency;
  }

  {
    StageTimer timer(analysis.times, "kinematics");
    if (progress) progress("kinematics", "filtering, centre of gravity, angles, events");
    const LandmarkSeries world = WorldLandmarks(analysis.pixels, analysis.calibration.calibration);
    KinematicsOptions kinematics = options.kinematics;
    kinematics.source = landmark_file;
    if (analysis.force) {
      kinematics.t0 = analysis.frame0_time;
      kinematics.photocell_time = 0.0;  // the trial clock's origin is the 0 m photocell
      analysis.kinematics = ComputeKinematics(world, trial.fps, trial.athlete, kinematics);
    } else {
      // Without a force recording, t = 0 is the video's take-off instant (docs/frames_and_time.md §6).
      kinematics.t0 = 0;
      analysis.kinematics = ComputeKinematics(world, trial.fps, trial.athlete, kinematics);
      if (analysis.kinematics.takeoff) {
        kinematics.t0 = -analysis.kinematics.takeoff->frame / trial.fps;
        analysis.frame0_time = kinematics.t0;
        analysis.kinematics = ComputeKinematics(world, trial.fps, trial.athlete, kinematics);
      }
    }
  }
  if (analysis.force && analysis.kinematics.takeoff)
    analysis.sync = CheckTakeoffSync(trigger_time, analysis.kinematics.takeoff->frame, trial.fps, trial.trigger_latency);
  else if (analysis.force)
    analysis.sync_problem = "no video take-off instant to compare with the 0 m photocell (" + analysis.kinematics.takeoff_problem + ")";
}

Json ResultsDocument(const TrialAnalysis& analysis) {
  const Trial& trial = analysis.trial;
  const KinematicsResult& k = analysis.kinematics;
  Json athlete = {{"name", trial.athlete.name}, {"height", trial.athlete.height},
                  {"body_mass", trial.athlete.body_mass}, {"total_mass", trial.athlete.total_mass},
                  {"equipment_mass", trial.athlete.EquipmentMass()},
                  {"equipment_declared_empty", trial.athlete.equipment_declared_empty}};
  Json trial_json = {{"id", trial.raw.value("id", fs::absolute(trial.path).lexically_normal().string())},
                     {"file", analysis.trial_file.value_or(trial.path).string()},
                     {"athlete", athlete}};
  for (const char* field : {"session", "round", "distance", "speed"})
    if (trial.raw.contains(field)) trial_json[field] = trial.raw.at(field);

  const fs::path final_dir = analysis.trial_file ? analysis.trial_file->parent_path() : fs::path();
  Json inputs = {{"trial", InputEntry(trial.path, trial.dir, final_dir)}, {"video", VideoInputEntry(trial.video)},
                 {"calibration", InputEntry(trial.calibration.file ? trial.calibration.file : trial.calibration.image)},
                 {"landmarks", InputEntry(trial.landmarks ? trial.landmarks : trial.seeds, trial.dir, final_dir)},
                 {"force", trial.force ? InputEntry(trial.force->file) : Json(nullptr)}};

  Json results = {{"software_version", SoftwareVersion()}, {"trial", trial_json}, {"inputs", inputs},
                  {"landmark_source", analysis.landmark_source}, {"frames", analysis.video_frames},
                  {"fps", trial.fps}, {"frame0_time", analysis.frame0_time}};
  if (k.takeoff) {
    results["takeoff_posture"] = Sample(*k.takeoff);
    results["takeoff_posture"]["extrapolated_frames"] = k.takeoff->extrapolated_frames;
  } else {
    results["takeoff_posture"] = nullptr;
    results["takeoff_posture_error"] =
        k.takeoff_problem.empty() ? "the take-off posture cannot be computed: the ankle never reaches the edge (X = 0) in the video"
                                  : k.takeoff_problem;
  }
  if (k.photocell_0m)
    results["photocell_0m"] = {{"t", k.photocell_0m->t}, {"frame", k.photocell_0m->frame},
                               {"knee_0m", k.photocell_0m->knee_0m}, {"hip_0m", k.photocell_0m->hip_0m}};
  else
    results["photocell_0m"] = nullptr;
  Json by_distance = Json::array();
  for (const DistanceSample& row : k.by_distance) {
    if (!row.sample) continue;
    Json sample = Sample(*row.sample);
    sample["distance"] = row.distance;
    by_distance.push_back(sample);
  }
  results["by_distance"] = by_distance;
  results["delta_kappa"] = NumberOrNull(k.delta_kappa);
  results["delta_tau"] = NumberOrNull(k.delta_tau);
  // How the posture was obtained: the filter, the completed landmarks and the gaps.
  const Json kinematics = KinematicsJson(k);
  results["kinematics"] = {{"filter", kinematics.at("filter")}, {"completed", kinematics.at("completed")},
                           {"gaps", kinematics.at("gaps")}};

  if (analysis.force) {
    Json force = ForceAnalysisToJson(*analysis.force, *analysis.recording, analysis.force_options);
    // The force curve on the normalised take-off time, for the study's overlays (Fig. 9).
    Json pct = Json::array(), rel = Json::array();
    const ForceCurve& curve = analysis.force->curve;
    for (size_t i = 0; i < curve.t.size(); i += 4)
      if (std::isfinite(curve.takeoff_pct[i]) && curve.takeoff_pct[i] >= 0 && curve.takeoff_pct[i] <= 100) {
        pct.push_back(curve.takeoff_pct[i]);
        rel.push_back(curve.F_rel[i]);
      }
    force["curve"] = {{"normalised_time_pct", pct}, {"relative_force", rel}};
    results["force"] = force;
  } else {
    results["force"] = nullptr;
  }
  results["video_header"] = analysis.camera_header ? CameraHeaderJson(*analysis.camera_header) : Json(nullptr);
  results["video_only"] = !analysis.force.has_value();
  results["time_base"] = analysis.force ? "t = 0 at the 0 m photocell (force recorder's clock)"
                                        : "t = 0 at the video's take-off instant (no force recording)";
  if (analysis.sync) {
    results["sync"] = {{"trigger_photocell", analysis.trigger_photocell},
                       {"offset_ms", analysis.sync->disagreement_ms}, {"offset_frames", analysis.sync->disagreement_frames},
                       {"tolerance_frames", analysis.sync->tolerance_frames},
                       {"flagged", analysis.sync->flagged}, {"latency_estimate", analysis.sync->latency_estimate},
                       {"trigger_time", analysis.sync->clock.trigger_time}, {"latency", analysis.sync->clock.latency}};
  } else {
    results["sync"] = nullptr;
    results["sync_error"] = analysis.force ? analysis.sync_problem : "no force recording in the trial (video only): nothing to check the video's clock against";
  }
  if (!analysis.force) results["force_error"] = "no force recording in the trial (video only)";

  const CalibrationReport& report = analysis.calibration.report;
  results["calibration"] = {{"points", report.control_points}, {"rms_px", report.rms_px}, {"max_px", report.max_px},
                            {"rms_mm", report.rms_mm}, {"max_mm", report.max_mm}, {"report", report.ToJson()}};
  if (analysis.tracking) {
    Json points = Json::array();
    for (const auto& p : analysis.tracking->points)
      points.push_back({{"name", p.name}, {"frames_tracked", p.frames_tracked}, {"frames_flagged", p.frames_flagged},
                        {"frames_lost", p.frames_lost}, {"mean_quality", p.mean_quality}, {"seed_problem", p.seed_problem}});
    results["tracking"] = {{"marked", analysis.tracking->marked}, {"points", points}, {"warnings", analysis.tracking->warnings}};
    if (analysis.seed_sensitivity) results["tracking"]["seed_sensitivity"] = SeedSensitivityJson(*analysis.seed_sensitivity);
  }
  results["uncertainty"] = analysis.uncertainty ? UncertaintyJson(*analysis.uncertainty) : Json(nullptr);
  results["quality"] = QualityJson(QualityOf(analysis));
  Json times = Json::object();
  Json cpu = Json::object();
  for (const auto& stage : analysis.times) times[stage.stage] = stage.seconds, cpu[stage.stage] = stage.cpu_seconds;
  results["stage_seconds"] = times;
  results["stage_cpu_seconds"] = cpu;
  return results;
}

}  // namespace skjump
