#include "synth/synthetic_trial.h"

#include <chrono>
#include <cmath>
#include <random>

#include "core/csv.h"
#include "core/data_path.h"
#include "core/error.h"
#include "core/output_files.h"
#include "kinematics/segment_model.h"
#include "synth/implied_areas.h"
#include "synth/render_calibration.h"
#include "synth/render_calibration_clip.h"
#include "synth/render_camera.h"
#include "synth/render_video.h"
#include "vision/camera_file_writer.h"

#include <opencv2/imgproc.hpp>

namespace skjump {
namespace fs = std::filesystem;
namespace {

void Require(bool ok, const std::string& option, const std::string& range) {
  if (!ok) throw UsageError(option + " must be " + range);
}

RenderOptions RenderOptionsFor(const SynthOptions& o) {
  RenderOptions r;
  r.width = o.width;
  r.height = o.height;
  r.fps = o.fps;
  r.noise_sigma = o.noise;
  r.exposure_s = o.blur ? o.exposure : 0.0;
  r.style = o.scene;
  r.style.markers = o.markers ? o.scene.markers : MarkerStyle::kNone;
  if (o.codec == "h264") r.fourcc = "h264";
  r.crf = o.crf;
  r.barrier = o.barrier;
  r.markers = o.markers;
  r.plane_offset = o.plane_offset;
  r.seed = o.seed;
  return r;
}

Json OptionsJson(const SynthOptions& o) {
  Json j = {{"seed", o.seed},          {"posture", o.individual ? o.individual->name : o.posture},    {"fps", o.fps},
            {"width", o.width},        {"height", o.height},       {"k1", o.k1},
            {"noise", o.noise},        {"blur", o.blur},           {"barrier", o.barrier},
            {"markers", o.markers},    {"calib_clip", o.calib_clip}, {"plane_offset", o.plane_offset}, {"force_rate", o.force_rate},
            {"force_noise", o.force_noise}, {"vibration", o.vibration}, {"trigger_latency", o.trigger_latency},
            {"athlete_height", o.athlete_height}, {"body_mass", o.body_mass}, {"hill", o.hill},
            {"camera_side", CameraSideName(o.camera_side)}};
  return j;
}

// The trial's video as a camera file (docs/camera_files.md).
VideoReport RenderCameraFile(const FrameRenderer& renderer, const PoseFunction& pose, const std::vector<double>& times,
                             const SynthOptions& options, const fs::path& stem, const RenderProgress& progress) {
  CameraFileSpec spec;
  spec.format = options.format;
  spec.fps = options.fps;
  spec.start_frame = static_cast<int>(std::lround(options.trigger_latency * options.fps));
  return WriteGreyCameraFile([&](int n) { return renderer.RenderFrame(pose, times[n], n); }, static_cast<int>(times.size()), spec,
                             stem, progress);
}

}  // namespace

void ApplySceneStyle(SynthOptions& o, const std::set<std::string>& given) {
  SceneStyle& s = o.scene;
  auto take = [&](const char* option) { return given.count(option) == 0; };
  if (take("--noise")) o.noise = s.noise;
  if (take("--exposure")) o.exposure = s.exposure_s;
  if (take("--blur") && take("--exposure")) o.blur = s.exposure_s > 0;
  if (take("--codec")) o.codec = s.codec;
  if (take("--crf") && s.crf > 0) o.crf = s.crf;
  if (take("--fps")) o.fps = s.fps;
  if (take("--width")) o.width = s.width;
  if (take("--height")) o.height = s.height;
  if (take("--camera-side")) o.camera_side = s.side;
  s.side = o.camera_side;
  if (take("--markers")) {
    o.markers = s.markers != MarkerStyle::kNone;
  } else if (o.markers && s.markers == MarkerStyle::kNone) {
    s.markers = MarkerStyle::kDisc;
  }
  if (!o.markers) s.markers = MarkerStyle::kNone;
  s.noise = o.noise;
  s.exposure_s = o.blur ? o.exposure : 0.0;
  s.codec = o.codec == "mjpeg" ? "" : o.codec;
  s.crf = s.codec.empty() ? 0 : o.crf;
  s.fps = o.fps;
  s.width = o.width;
  s.height = o.height;
}

void ValidateSynthOptions(const SynthOptions& o) {
  if (!o.individual) PosturePresetByName(o.posture);  // UsageError for an unknown name
  Require(std::isfinite(o.fps) && o.fps >= 1 && o.fps <= 10000, "--fps", "between 1 and 10000 frames per second");
  Require(o.width >= 64 && o.width <= 8192 && o.height >= 64 && o.height <= 8192, "--width/--height",
          "between 64 and 8192 pixels");
  Require(std::isfinite(o.k1) && std::abs(o.k1) <= 0.5, "--k1", "between -0.5 and 0.5");
  Require(std::isfinite(o.noise) && o.noise >= 0 && o.noise <= 50, "--noise", "between 0 and 50 grey levels");
  Require(std::isfinite(o.exposure) && o.exposure > 0 && o.exposure <= 0.01, "--exposure",
          "between 0 and 0.01 s (e.g. 0.001 for 1/1000 s)");
  Require(o.codec.empty() || o.codec == "mjpeg" || o.codec == "h264", "--codec", "mjpeg or h264");
  Require(o.format == "mp4" || IsCameraFileFormat(o.format), "--format", "mp4, mraw12, cine, tiff16 or png (also mraw8, mraw10, mraw16, cine16)");
  if (CameraFileHoldsTiming(o.format))
    Require(std::abs(o.trigger_latency * o.fps - std::round(o.trigger_latency * o.fps)) < 1e-6, "--trigger-latency",
            "a whole number of frames with --format " + o.format + " (its header stores the trigger as a frame number)");
  Require(o.crf >= 0 && o.crf <= 51, "--crf", "between 0 and 51");
  Require(std::isfinite(o.plane_offset) && std::abs(o.plane_offset) <= 1, "--plane-offset", "between -1 and 1 m");
  Require(std::isfinite(o.force_rate) && o.force_rate >= 500 && o.force_rate <= 20000, "--force-rate",
          "between 500 and 20000 Hz");
  Require(std::isfinite(o.force_noise) && o.force_noise >= 0 && o.force_noise <= 200, "--force-noise",
          "between 0 and 200 N");
  Require(std::isfinite(o.trigger_latency) && std::abs(o.trigger_latency) <= 0.2, "--trigger-latency",
          "between -0.2 and 0.2 s");
  Require(std::isfinite(o.athlete_height) && o.athlete_height >= 1.4 && o.athlete_height <= 2.1, "--athlete-height",
          "between 1.4 and 2.1 m");
  Require(std::isfinite(o.body_mass) && o.body_mass >= 35 && o.body_mass <= 110, "--body-mass",
          "between 35 and 110 kg (body without equipment)");
  if (o.speed) Require(std::isfinite(*o.speed) && *o.speed >= 18 && *o.speed <= 30, "--speed", "between 18 and 30 m/s");
  if (o.vmax) Require(std::isfinite(*o.vmax) && *o.vmax >= 1.5 && *o.vmax <= 3.0, "--vmax", "between 1.5 and 3.0 m/s");
  if (o.f2_f1) Require(std::isfinite(*o.f2_f1) && *o.f2_f1 >= 1.0 && *o.f2_f1 <= 1.6, "--f2-f1", "between 1.0 and 1.6");
  if (o.trigger_photocell)
    Require(std::isfinite(*o.trigger_photocell) && *o.trigger_photocell > 0, "--trigger-photocell",
            "the s (m) of one of the hill's photocells before the edge");
}

SyntheticTrialData PrepareSyntheticTrial(const SynthOptions& options) {
  ValidateSynthOptions(options);
  SyntheticTrialData data;
  data.options = options;
  // Athlete of thesis Table 6 unless told otherwise.
  const std::filesystem::path equipment_file =
      options.equipment.empty() ? DataDirectory() / "equipment" / "thesis_table6.json" : std::filesystem::path(options.equipment);
  Json athlete_json = {{"name", options.athlete_name}, {"height", options.athlete_height}, {"body_mass", options.body_mass}};
  athlete_json["equipment"] = ReadJsonFile(equipment_file);
  data.athlete = ParseAthlete(athlete_json, equipment_file.parent_path(), equipment_file.string());
  data.hill = std::make_unique<InrunProfile>(InrunProfile::Load(ResolveDataFile(options.hill, "hills")));
  data.body = std::make_unique<BodyGeometry>(BodyGeometry::ForAthlete(AnthropometricTable::Winter1990(), data.athlete));
  data.athlete.total_mass = data.body->model.total_mass;

  SynthMotionSettings settings;
  settings.preset = options.individual ? *options.individual : PosturePresetByName(options.posture);
  if (options.speed) settings.preset.edge_speed = *options.speed;
  if (options.vmax) settings.preset.vmax = *options.vmax;
  if (options.f2_f1) settings.preset.f2_f1 = *options.f2_f1;
  const ImpliedAreas aero =
      ImpliedAreas::Load(DataDirectory() / "aero" / "thesis_implied_areas.json", settings.preset.aero_model);
  data.motion = std::make_unique<SynthMotion>(*data.hill, *data.body, aero, settings);

  ForceRecordingSettings force;
  force.sample_rate = options.force_rate;
  force.load_cell_noise = options.force_noise;
  force.vibration = options.vibration;
  force.trigger_photocell = options.trigger_photocell.value_or(data.hill->trigger_photocell());
  force.seed = options.seed;
  std::mt19937_64 rng(options.seed * 0xD1B54A32D192ED03ULL + 5);
  force.pre_trigger = 0.2 + std::uniform_real_distribution<double>(-0.02, 0.02)(rng);
  data.trigger_photocell = force.trigger_photocell;
  data.force = RecordForce(*data.motion, force);

  data.camera = SceneCamera(options.width, options.height, options.k1, options.scene.distance_m, options.scene.zoom,
                            options.scene.roll_deg, options.camera_side);
  data.video.fps = options.fps;
  data.video.latency = options.trigger_latency;
  data.video.frame0_time = data.force.trigger_time + options.trigger_latency;
  data.video.frames = static_cast<int>(std::floor((data.motion->t_end() - data.video.frame0_time) * options.fps)) + 1;
  if (data.video.frame0_time < data.motion->t_begin() || data.video.frames < 2)
    throw UsageError("--trigger-latency/--trigger-photocell put the video outside the synthetic motion");

  const SynthMotion& m = *data.motion;
  Json preset_notes = Json::array();
  for (const auto& note : settings.preset.notes) preset_notes.push_back(note);
  data.generator = OptionsJson(options);
  data.generator["preset"] = {{"name", settings.preset.name},
                              {"description", settings.preset.description},
                              {"aero_model", settings.preset.aero_model},
                              {"notes", preset_notes}};
  data.generator["edge_speed"] = settings.preset.edge_speed;
  data.generator["requested_vmax"] = settings.preset.vmax;
  data.generator["requested_f2_f1"] = settings.preset.f2_f1;
  data.generator["tangential_acceleration"] = settings.tangential_acceleration;
  data.generator["crouch_knee"] = m.CrouchKnee();
  data.generator["hold_height"] = m.HoldHeight();
  data.generator["takeoff_height"] = m.NormalHeight(0);
  data.generator["load_arrival"] = m.LoadArrival();
  data.generator["recorder_pre_trigger"] = force.pre_trigger;
  data.generator["knot_times"] = m.KnotTimes();
  data.generator["motion_window"] = {m.t_begin(), m.t_end()};
  data.generator["mass"] = m.mass();
  if (options.scene.name != "plain") data.generator["scene"] = SceneStyleJson(options.scene);
  return data;
}

SynthReport WriteSyntheticTrial(const SynthOptions& options, const std::filesystem::path& out, bool force,
                                const SynthProgress& progress) {
  const auto start = std::chrono::steady_clock::now();
  auto say = [&](const std::string& text) {
    if (progress) progress(text);
  };
  ValidateSynthOptions(options);
  // Refuses before any work: an existing folder, a missing or unwritable parent.
  std::unique_ptr<OutputDirectory> staged;
  try {
    staged = std::make_unique<OutputDirectory>(out, force);
  } catch (const std::filesystem::filesystem_error& e) {
    throw InputError(out.string(), "", std::string("cannot be created: ") + e.code().message(),
                     "choose a writable --out");
  }
  OutputDirectory& dir = *staged;
  say("motion and force plate");
  const SyntheticTrialData data = PrepareSyntheticTrial(options);
  const SynthMotion& motion = *data.motion;
  RenderOptions render = RenderOptionsFor(options);
  render.clip_frames = data.video.frames;
  TruthCamera truth_camera{data.camera, options.plane_offset, {}};

  say("calibration image");
  const FrameRenderer renderer(data.camera, *data.hill, render);
  if (options.scene.shake_px > 0) truth_camera.shake = [&renderer](int n) { return renderer.ShakeOffset(n); };
  const CalibrationTargetOptions target;
  const CalibrationTargetLayout layout =
      RenderCalibrationImage(data.camera, *data.hill, target, render, dir.File("calib.png"));
  std::optional<CalibClipTruth> clip;
  if (options.calib_clip) {
    say("calibration clip");
    // Filmed by the trial's camera: a camera file of the same format (calib_clip.mraw, ...) with --format.
    CalibClipOptions clip_options;
    clip_options.format = options.format;
    clip = RenderCalibrationClip(data.camera, *data.hill, target, render,
                                 DefaultCalibClipPoses(data.camera, *data.hill, target, render, layout), clip_options,
                                 dir.File(options.format == "mp4" ? "calib_clip.mp4" : "calib_clip"));
    dir.Write("truth/calib_clip.json", DumpJson(clip->ToJson(data.camera, target)));
  }

  say("truth files");
  const VisibilityFunction visible = [&renderer](const BodyPose& pose) { return renderer.VisibleLandmarks(pose); };
  dir.Write("truth/frames.csv", TruthFramesCsv(motion, data.video, truth_camera, visible));
  const int seed_frame = FirstFullyVisibleFrame(motion, data.video, visible);
  if (seed_frame < 0) throw UsageError("the athlete is never fully visible in this video; check --width/--height/--k1");
  dir.Write("seeds.csv", SeedsCsv(motion, data.video, truth_camera, seed_frame));
  TakeoffTruthInputs inputs;
  inputs.motion = &motion;
  inputs.recording = &data.force;
  inputs.video = data.video;
  inputs.trigger_photocell = data.trigger_photocell;
  inputs.generator = data.generator;
  inputs.generator["seed_frame"] = seed_frame;
  dir.Write("truth/takeoff.json", DumpJson(TakeoffTruthJson(inputs)));
  dir.Write("truth/camera.json", DumpJson(data.camera.ToJson()));
  dir.Write("force.csv", data.force.CsvText());

  const fs::path video_file = options.format == "mp4" ? fs::path("video.mp4") : CameraFileVideoPath("video", options.format);
  Json trial = {
      {"video", video_file.string()},
      {"fps", options.fps},
      {"trigger_latency", options.trigger_latency},
      {"calibration",
       {{"image", "calib.png"},
        {"origin_px", {layout.origin_px.x(), layout.origin_px.y()}},
        {"rotation_deg", 0.0},
        {"tag_size", layout.tag_size},
        {"frame_size", layout.frame_size},
        {"plane_offset", options.plane_offset}}},
      {"force",
       {{"file", "force.csv"},
        {"sample_rate", options.force_rate},
        {"protocol", "experiment_2"},
        {"trigger_photocell", data.trigger_photocell}}},
      {"athlete", AthleteToJson(data.athlete)},
      {"hill", options.hill},
      {"seeds", "seeds.csv"},
      {"truth", {{"frames", "truth/frames.csv"}, {"takeoff", "truth/takeoff.json"}, {"camera", "truth/camera.json"},
                 {"frame_tag_centres_m", {{layout.corners_world[0].x(), layout.corners_world[0].y()},
                                          {layout.corners_world[1].x(), layout.corners_world[1].y()},
                                          {layout.corners_world[2].x(), layout.corners_world[2].y()},
                                          {layout.corners_world[3].x(), layout.corners_world[3].y()}}}}},
      {"camera_side", CameraSideName(options.camera_side)},
      {"synthetic", {{"seed", options.seed}, {"posture", options.individual ? options.individual->name : options.posture}}}};
  if (options.scene.name != "plain") {
    trial["truth"]["scene"] = "truth/scene.json";
    dir.Write("truth/scene.json", DumpJson(SceneStyleJson(options.scene)));
  }
  if (clip) trial["truth"]["calib_clip"] = "truth/calib_clip.json";
  if (CameraFileHoldsTiming(options.format)) trial.erase("fps"), trial.erase("trigger_latency");  // from the camera header
  for (const auto& [key, value] : options.trial_fields.items()) trial[key] = value;
  dir.Write("trial.json", DumpJson(trial));

  say("video (" + std::to_string(data.video.frames) + " frames)");
  std::vector<double> times(data.video.frames);
  for (int n = 0; n < data.video.frames; ++n) times[n] = data.video.FrameTime(n);
  const PoseFunction pose = [&motion](double t) { return motion.Pose(t); };
  const RenderProgress frames_done = [&](int done, int total) {
    if (done % 60 == 0 || done == total) say("  " + std::to_string(done) + "/" + std::to_string(total) + " frames");
  };
  const VideoReport video = options.format == "mp4" ? RenderVideo(renderer, pose, times, dir.File("video.mp4"), frames_done)
                                                    : RenderCameraFile(renderer, pose, times, options, dir.File("video"), frames_done);
  dir.Commit();

  SynthReport report;
  report.out = out;
  report.frames = video.frames;
  report.codec = video.codec;
  report.render_seconds = video.total_seconds;
  report.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return report;
}

}  // namespace skjump
