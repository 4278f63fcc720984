#include "apps/new_recording.h"

#include <chrono>
#include <cmath>
#include <cstdio>

#include <opencv2/imgcodecs.hpp>

#include "apps/option_parsing.h"
#include "calib/calibrate.h"
#include "core/data_path.h"
#include "core/landmarks.h"
#include "core/string_printf.h"
#include "vision/image_window.h"
#include "vision/point_picker.h"
#include "vision/seed_digitizer.h"
#include "vision/seed_frame_search.h"
#include "vision/camera_file_source.h"
#include "vision/video_reader.h"

namespace fs = std::filesystem;

namespace skjump::apps {
namespace {

std::string Absolute(const std::string& path) { return fs::absolute(path).lexically_normal().string(); }

void RequireFile(const std::string& path, const std::string& option, const std::string& what) {
  if (!path.empty() && !fs::is_regular_file(path))
    throw UsageError(option + " " + path + ": no such file (" + what + "); check the path");
}

Eigen::Vector2d ParseOrigin(const std::string& text) {
  return ParseNumberPair(text, ',', "--origin must be U,V in pixels, e.g. 412.5,300 (the take-off edge in the calibration image)");
}

Eigen::Vector2d FramePosition(const std::string& text) {
  return ParseNumberPair(text, ',',
                         "--frame-position must be X,Y in metres, e.g. -3.5,0.2 (the frame tag's centre relative to the take-off edge)");
}

// The photocell (m before the edge) of --trigger pc12 or 12.
double TriggerMetres(const std::string& text) {
  const std::string number = text.rfind("pc", 0) == 0 ? text.substr(2) : text;
  const double metres = ParseNumber(number, "--trigger");
  if (metres < 0 || metres > 100) throw UsageError("--trigger names a photocell by its distance before the edge, e.g. pc12");
  return metres;
}

// "distortion" of trial.json. Part E of issue 14 makes "auto" calib's default; until calib
// parses "auto", leaving the field out is calib's default (the same behaviour).
std::optional<std::string> DistortionField(const std::string& option) {
  if (option != "auto") return option;
  try {
    ParseDistortionModel(option);
    return option;
  } catch (const UsageError&) {
    return std::nullopt;
  }
}

void CheckLandmarkOptions(const NewRecordingOptions& o) {
  RequireFile(o.seeds, "--seeds", "seed points: frame,<name>_u,<name>_v on one frame");
  RequireFile(o.landmarks, "--landmarks", "a landmark file or a DeepLabCut CSV");
  if (!o.seeds.empty() && !o.landmarks.empty())
    throw UsageError("give --seeds (points on one frame, to track from) or --landmarks (every frame, digitised), not both");
  if (!o.landmark_names.empty() && o.landmarks.empty())
    throw UsageError("--landmark-names maps the body parts of a DeepLabCut file: give the file with --landmarks");
  for (const std::string& text : o.landmark_names) {
    const auto [part, name] = SplitAssignment(text, "--landmark-names");
    if (!IsStandardLandmark(name))
      throw UsageError("--landmark-names " + text + ": '" + name + "' is not a landmark (shoulder, hip, knee, ankle, toe, ski_tip, ski_tail)");
  }
}

void CheckForceOptions(const NewRecordingOptions& o) {
  RequireFile(o.force_csv, "--force-csv", "the force-plate recording");
  const bool dialect = !o.columns.empty() || !o.units.empty() || !o.factors.empty() || o.sample_rate != 0 ||
                       !o.trigger.empty() || !o.protocol.empty();
  if (dialect && o.force_csv.empty())
    throw UsageError("--column, --unit, --factor, --sample-rate, --trigger and --protocol describe the force recording: give it with --force-csv");
  for (const auto& text : o.columns) SplitAssignment(text, "--column");
  for (const auto& text : o.units) SplitAssignment(text, "--unit");
  for (const auto& text : o.factors) ParseNumber(SplitAssignment(text, "--factor").second, "--factor");
  if (o.sample_rate < 0) throw UsageError("--sample-rate must be positive (Hz)");
  if (!o.trigger.empty()) TriggerMetres(o.trigger);
  if (!o.protocol.empty() && o.protocol != "experiment_1" && o.protocol != "experiment_2" && o.protocol != "both")
    throw UsageError("--protocol must be experiment_1, experiment_2 or both");
}

// One way to place the world origin: --origin, --pick-origin or --frame-position.
void CheckOriginOptions(const NewRecordingOptions& o) {
  const int ways = !o.origin.empty() + o.pick_origin + !o.frame_position.empty();
  if (ways > 1)
    throw UsageError("give one of --origin U,V, --pick-origin and --frame-position X,Y: each places the world origin (the take-off edge)");
  if (o.frame_position_tag && o.frame_position.empty()) throw UsageError("--frame-position-tag needs --frame-position X,Y");
  if (o.frame_position_tag && (*o.frame_position_tag < 0 || *o.frame_position_tag > 3))
    throw UsageError("--frame-position-tag must be a frame tag id, 0 (bottom-left) to 3 (top-left)");
  if (!o.frame_position.empty()) FramePosition(o.frame_position);
}

void CheckCalibrationOptions(const NewRecordingOptions& o, const Eigen::Vector2i& video_size) {
  RequireFile(o.calib_image, "--calib-image", "a still image or clip of the 2 m calibration frame");
  RequireFile(o.points, "--points", "control points u,v,x,y");
  RequireFile(o.intrinsics, "--intrinsics", "OpenCV camera matrix and distortion");
  if (o.plane_offset && !(std::abs(*o.plane_offset) < 5)) throw UsageError("--plane-offset must be in metres, |offset| < 5");
  for (const auto& [value, option] : {std::pair{o.tag_size, "--tag-size"}, std::pair{o.frame_size, "--frame-size"}})
    if (value && !(*value > 0 && *value < 20)) throw UsageError(std::string(option) + " must be a positive size in metres");
  // The calibration must be of the video's camera setting: checked here, before the seed search.
  const cv::Mat image = cv::imread(o.calib_image, cv::IMREAD_GRAYSCALE);
  const std::optional<Eigen::Vector2i> calib_size =
      image.empty() ? VideoFrameSize(o.calib_image) : std::optional<Eigen::Vector2i>(Eigen::Vector2i(image.cols, image.rows));
  if (!calib_size) throw UsageError("--calib-image " + o.calib_image + ": cannot be read as an image or a clip (e.g. .png, .jpg, .mp4)");
  if (*calib_size != video_size)
    throw UsageError("--calib-image " + o.calib_image + " is " + std::to_string(calib_size->x()) + "x" + std::to_string(calib_size->y()) +
                     " pixels but --video is " + std::to_string(video_size.x()) + "x" + std::to_string(video_size.y()) +
                     ": film the calibration frame with the camera setting of the jump");
  CheckOriginOptions(o);
  if (o.origin.empty()) return;
  const Eigen::Vector2d origin = ParseOrigin(o.origin);
  if (origin.x() < 0 || origin.y() < 0 || origin.x() > video_size.x() - 1 || origin.y() > video_size.y() - 1)
    throw UsageError("--origin " + o.origin + " is outside the " + std::to_string(video_size.x()) + "x" +
                     std::to_string(video_size.y()) + " pixel image: give the take-off edge's pixel (u right, v down) "
                     "in the calibration image");
}

// trial.json's "calibration" of the options.
Json CalibrationJson(const NewRecordingOptions& o) {
  Json calibration = {{"image", Absolute(o.calib_image)}};
  if (!o.origin.empty()) {
    const Eigen::Vector2d origin = ParseOrigin(o.origin);
    calibration["origin_px"] = {origin.x(), origin.y()};
  }
  if (o.pick_origin) calibration["origin_source"] = "clicked in a window (--pick-origin)";
  if (!o.frame_position.empty()) {
    const Eigen::Vector2d position = FramePosition(o.frame_position);
    calibration["frame_position"] = {position.x(), position.y()};
    calibration["frame_position_tag"] = o.frame_position_tag.value_or(0);
  }
  if (const auto distortion = DistortionField(o.distortion)) calibration["distortion"] = *distortion;
  if (!o.points.empty()) calibration["points"] = Absolute(o.points);
  if (!o.intrinsics.empty()) calibration["intrinsics"] = Absolute(o.intrinsics);
  if (o.plane_offset) calibration["plane_offset"] = *o.plane_offset;
  if (o.rotation) calibration["rotation_deg"] = *o.rotation;
  if (o.tag_size) calibration["tag_size"] = *o.tag_size;
  if (o.frame_size) calibration["frame_size"] = *o.frame_size;
  return calibration;
}

// trial.json's "force" of the options.
Json ForceJson(const NewRecordingOptions& o) {
  Json force = {{"file", Absolute(o.force_csv)}};
  for (const auto& text : o.columns) {
    const auto [name, column] = SplitAssignment(text, "--column");
    force["columns"][name] = column;
  }
  for (const auto& text : o.units) {
    const auto [name, unit] = SplitAssignment(text, "--unit");
    force["units"][name] = unit;
  }
  for (const auto& text : o.factors) {
    const auto [name, value] = SplitAssignment(text, "--factor");
    force["factors"][name] = ParseNumber(value, "--factor");
  }
  if (o.sample_rate > 0) force["sample_rate"] = o.sample_rate;
  if (!o.trigger.empty()) force["trigger_photocell"] = TriggerMetres(o.trigger);
  if (!o.protocol.empty()) force["protocol"] = o.protocol;
  return force;
}

}  // namespace

void AddNewRecordingOptions(CLI::App& cmd, NewRecordingOptions& o) {
  const std::string group = "New recording (instead of TRIAL.json)";
  auto add = [&](const std::string& name, auto& value, const std::string& help) {
    return cmd.add_option(name, value, help)->group(group);
  };
  add("--video", o.video, "The video");
  add("--calib-image", o.calib_image, "Image or clip of the 2 m calibration frame, same camera setting as the video");
  add("--athlete", o.athlete, "Athlete file (name, height, body_mass, total_mass, equipment)");
  add("--force-csv", o.force_csv, "The force-plate recording (t,Fa,pc12,pc10,pc6,pc0; other names with --column)");
  add("--origin", o.origin, "U,V pixel of the take-off edge in the calibration image");
  cmd.add_flag("--pick-origin", o.pick_origin, "Click the take-off edge on the calibration image in a window (zoom + -, Enter confirms)")
      ->group(group);
  add("--frame-position", o.frame_position, "X,Y (m): the frame tag's centre relative to the take-off edge, instead of --origin");
  add("--frame-position-tag", o.frame_position_tag, "The tag --frame-position places: 0 bottom-left (default), 1, 2, 3");
  add("--fps", o.fps, "Camera frame rate (frames/s; default: a camera file's header, else 240)");
  add("--latency", o.latency, "Trigger latency: video frame 0 = trigger photocell time + this (s; default: a camera file's trigger frame, else 0)");
  add("--seeds", o.seeds, "Seed points to track from: frame,<name>_u,<name>_v on one frame (default: found on the joint markers)");
  cmd.add_flag("--digitize", o.digitize, "Click the seven seed points in a window, on a frame chosen automatically (needs a display)")
      ->group(group);
  add("--landmarks", o.landmarks, "Landmarks of every frame instead of tracking: a landmark file or a DeepLabCut CSV");
  add("--landmark-names", o.landmark_names, "DeepLabCut body part to landmark, BODYPART=LANDMARK (repeatable or comma-separated)")
      ->delimiter(',');
  add("--markers", o.markers, "Joint markers on the suit: auto (detect), on, off (no automatic seeds)")
      ->check(CLI::IsMember({"auto", "on", "off"}))->capture_default_str();
  add("--distortion", o.distortion, "Radial lens distortion to fit: auto, none, k1 or k1k2")
      ->check(CLI::IsMember({"auto", "none", "k1", "k1k2"}))->capture_default_str();
  add("--points", o.points, "More control points u,v,x,y[,label][,system] (photocell posts, the edge)");
  add("--intrinsics", o.intrinsics, "Camera intrinsics (OpenCV calibrateCamera YAML/JSON)");
  add("--plane-offset", o.plane_offset, "The athlete's plane nearer the camera than the calibration frame (m)");
  add("--rotation", o.rotation, "Calibration frame tilt, counter-clockwise (deg; default 0)");
  add("--tag-size", o.tag_size, "AprilTag size, black border edge (m; default 0.5)");
  add("--frame-size", o.frame_size, "Calibration frame size, tag centre to tag centre (m; default 2.0)");
  add("--column", o.columns, "Force file column of a channel, NAME=COLUMN (e.g. Fa=Fz_sum); repeatable");
  add("--unit", o.units, "Unit of a channel's column, NAME=UNIT (Fa: N, kN, V, mV; pc: V, mV; t: s, ms); repeatable");
  add("--factor", o.factors, "Calibration factor of a channel, NAME=VALUE (N per V for a force in volts); repeatable");
  add("--sample-rate", o.sample_rate, "Declared force sampling rate (Hz): checked against t, or the time axis without t");
  add("--trigger", o.trigger, "The photocell that triggers the camera, e.g. pc12 (default: the hill file's)");
  add("--protocol", o.protocol, "Force metrics: experiment_1, experiment_2 (default) or both");
  add("--hill", o.hill, "In-run geometry: a name in data/hills or a file (default hakuba_k90_takeoff)");
  add("--label", o.label, "The trial's name in every row of takeoff_posture.csv, by_distance.csv, force_metrics.csv and trial.xlsx "
      "(default: the trial file's name and recording time) and, for a new recording, its id in results.json and the study database "
      "(default: the results' trial.json path)");
}

void CheckNewRecording(const NewRecordingOptions& o) {
  std::string missing;
  for (const auto& [value, option] : {std::pair{&o.video, "--video"}, {&o.calib_image, "--calib-image"}, {&o.athlete, "--athlete"}})
    if (value->empty()) missing += std::string(missing.empty() ? "" : ", ") + option;
  if (!missing.empty())
    throw UsageError("a new recording needs " + missing +
                     ": skjump analyze --video V --calib-image C --athlete A [--force-csv F] --out DIR (or give TRIAL.json)");
  if (!IsCameraFilePath(o.video)) RequireFile(o.video, "--video", "the recording");  // a folder or pattern is checked when opened
  RequireFile(o.athlete, "--athlete", "name, height, body_mass, total_mass, equipment");
  if (o.fps && !(*o.fps >= 1 && *o.fps <= 100000)) throw UsageError("--fps must be between 1 and 100000 frames/s");
  if (o.latency && !(std::abs(*o.latency) < 1)) throw UsageError("--latency must be in seconds, |latency| < 1");
  if (!o.hill.empty() && !fs::is_regular_file(o.hill)) {
    try {
      ResolveDataFile(o.hill, "hills");
    } catch (const InputError& e) {
      throw UsageError("--hill " + o.hill + ": " + e.problem() + " (see data/hills)");
    }
  }
  std::optional<Eigen::Vector2i> size;
  if (IsCameraFilePath(o.video)) {  // MRAW, CINE, an image sequence: the header says (InputError when broken)
    const CameraFileInfo info = OpenCameraFile(o.video)->info();
    size = Eigen::Vector2i(info.width, info.height);
  } else {
    size = VideoFrameSize(o.video);
  }
  if (!size) throw UsageError("--video " + o.video + ": cannot be read as a video; give the camera's recording (e.g. .mp4, .avi)");
  CheckCalibrationOptions(o, *size);
  CheckLandmarkOptions(o);
  CheckForceOptions(o);
  if (o.digitize && (!o.seeds.empty() || !o.landmarks.empty()))
    throw UsageError("--digitize clicks the seed points: give it without --seeds or --landmarks");
  if (o.digitize) RequireDisplay(kNoDisplayForDigitize);
  if (o.pick_origin) RequireDisplay(kNoDisplayForPick);
}

void PickOriginIfAsked(NewRecordingOptions& o) {
  if (!o.pick_origin) return;
  PickPointOptions pick;
  pick.image = o.calib_image;
  const Eigen::Vector2d origin = PickPoint(pick);
  o.origin = StringPrintf("%.3f,%.3f", origin.x(), origin.y());
}

double NewRecordingFps(const NewRecordingOptions& o) {
  if (o.fps) return *o.fps;
  return IsCameraFilePath(o.video) ? 0 : 240;
}

std::optional<ChosenSeeds> ChooseSeeds(const NewRecordingOptions& o, const SeedProgress& progress) {
  if (!o.landmarks.empty()) return std::nullopt;  // every frame is given: nothing to track
  if (!o.seeds.empty()) return ChosenSeeds{Absolute(o.seeds), std::nullopt, {{"method", "file"}, {"file", Absolute(o.seeds)}}};
  if (o.digitize) {
    SeedDigitizerOptions window;
    window.video = o.video;
    window.fps = NewRecordingFps(o);
    const SeedPoints clicked = DigitizeSeeds(window);
    return ChosenSeeds{std::nullopt, clicked, {{"method", "digitized"}, {"frame", clicked.frame}}};
  }
  const std::string three_ways =
      "give the seed points on one frame with --seeds FILE (e.g. clicked with skjump digitize), film with joint markers on "
      "the suit for automatic seeds, or click them in a window with --digitize";
  if (o.markers == "off") throw UsageError("no seed points to track from: with --markers off, " + three_ways);
  VideoReader video(o.video, NewRecordingFps(o), VideoReader::Pixels::kGray, size_t(1) << 30);
  if (progress) progress("looking for the frame where the seven joint markers are seen");
  const int frames = video.CountFrames();
  const FrameSource source = [&video](int n) -> const cv::Mat& { return video.Frame(n); };
  const auto start = std::chrono::steady_clock::now();
  const SeedFrameSearch search = FindSeedFrame(source, frames);
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  if (!search.seeds) throw UsageError("no seed points to track from: in --video " + o.video + ", " + search.problem + ". " + three_ways);
  const AutoSeeds& found = *search.seeds;
  const std::string detail = "the seven joint markers on frame " + std::to_string(found.frame) + " (" +
                             std::to_string(search.frames_examined) + " of " + std::to_string(frames) + " frames examined)";
  if (progress) progress(detail + StringPrintf(", %.1f s", seconds));
  return ChosenSeeds{std::nullopt, SeedPoints{found.frame, found.names, found.points},
                     {{"method", "auto"}, {"frame", found.frame}, {"detail", detail}}};
}

Json NewRecordingTrial(const NewRecordingOptions& o, const std::optional<ChosenSeeds>& seeds, const fs::path& trial_file) {
  Json trial = {{"id", o.label.empty() ? fs::absolute(trial_file).lexically_normal().string() : o.label},
                {"video", Absolute(o.video)},
                {"calibration", CalibrationJson(o)}, {"athlete", Absolute(o.athlete)},
                {"hill", o.hill.empty() ? "hakuba_k90_takeoff" : fs::is_regular_file(o.hill) ? Absolute(o.hill) : o.hill},
                {"markers", o.markers}};
  // Left out for a camera file unless given, so that its header states them (analysis/camera_header.h).
  if (const double fps = NewRecordingFps(o); fps > 0) trial["fps"] = fps;
  if (o.latency || !IsCameraFilePath(o.video)) trial["trigger_latency"] = o.latency.value_or(0.0);
  if (!o.force_csv.empty()) trial["force"] = ForceJson(o);
  if (!o.landmarks.empty()) trial["landmarks"] = Absolute(o.landmarks);
  for (const auto& text : o.landmark_names) {
    const auto [part, name] = SplitAssignment(text, "--landmark-names");
    trial["landmark_names"][part] = name;
  }
  if (seeds) {
    trial["seeds"] = seeds->file ? seeds->file->string() : "seeds.csv";  // found here: written beside trial.json
    trial["seeds_source"] = seeds->source;
  }
  return trial;
}

[[noreturn]] void RethrowNamingOption(const InputError& error, const fs::path& trial_file) {
  if (error.file() != trial_file.string()) throw error;
  // trial.json's fields and the options that set them, the more specific first.
  static const std::pair<const char*, const char*> kOptionOfField[] = {
      {"video", "--video"}, {"fps", "--fps"}, {"trigger_latency", "--latency"},
      {"calibration.points", "--points"}, {"calibration.intrinsics", "--intrinsics"},
      {"calibration.origin_px", "--origin"}, {"calibration.frame_position", "--frame-position"},
      {"calibration.distortion", "--distortion"},
      {"calibration.plane_offset", "--plane-offset"}, {"calibration.rotation_deg", "--rotation"},
      {"calibration.tag_size", "--tag-size"}, {"calibration.frame_size", "--frame-size"}, {"calibration", "--calib-image"},
      {"force.columns", "--column"}, {"force.units", "--unit"}, {"force.factors", "--factor"},
      {"force.sample_rate", "--sample-rate"}, {"force.trigger_photocell", "--trigger"}, {"force.protocol", "--protocol"},
      {"force", "--force-csv"}, {"athlete", "--athlete"}, {"hill", "--hill"}, {"landmark_names", "--landmark-names"},
      {"landmarks", "--landmarks"}, {"seeds", "--seeds"}, {"markers", "--markers"}, {"id", "--label"}};
  std::string field = error.where();
  if (field.rfind("field '", 0) == 0) field = field.substr(7, field.find('\'', 7) - 7);
  std::string option = "the options";
  for (const auto& [prefix, name] : kOptionOfField)
    if (field == prefix || field.rfind(std::string(prefix) + ".", 0) == 0) {
      option = name;
      break;
    }
  throw UsageError(option + ": " + error.problem() + (error.fix().empty() ? "" : " (" + error.fix() + ")"));
}

}  // namespace skjump::apps
