// skjump synth: a synthetic trial with known truth (the virtual hill, synth/README.md).
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <limits>
#include <optional>
#include <set>

#include "apps/commands.h"
#include "core/error.h"
#include "core/json_file.h"
#include "synth/posture_presets.h"
#include "synth/season.h"
#include "synth/synthetic_trial.h"

namespace skjump::apps {
namespace {

bool OnOff(const std::string& value, const std::string& option) {
  if (value == "on") return true;
  if (value == "off") return false;
  throw UsageError(option + " must be on or off, not '" + value + "'");
}

struct Options {
  std::string out;
  bool force = false, json = false;
  SynthOptions synth;
  std::string blur = "on", barrier = "on", markers = "on", scene = "plain", camera_side = "right", calib_clip = "off";
  double speed = 0, vmax = 0, f2_f1 = 0, trigger_photocell = 0;
  int season = 0;
  SeasonOptions season_options;
  std::string relation = "on";
};


// --season N: N athletes x --jumps trials and season.json (synth/season.h).
void RunSeason(const Options& o, const SynthOptions& trial, bool posture_given) {
  if (posture_given) throw UsageError("--posture does not apply to --season (each athlete's posture is drawn)");
  SeasonOptions season = o.season_options;
  season.athletes = o.season;
  season.seed = trial.seed;
  season.trial = trial;
  if (o.relation != "on" && o.relation != "off") throw UsageError("--relation must be on or off, not '" + o.relation + "'");
  season.relation.on = o.relation == "on";
  const auto start = std::chrono::steady_clock::now();
  WriteSeason(season, o.out, o.force, [](const std::string& message) { std::cerr << "synth: " << message << "\n"; });
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  const Json summary = ReadJsonFile(std::filesystem::path(o.out) / "season.json");
  const Json& truth = summary["truth"];
  if (o.json) {
    std::cout << DumpJson({{"out", o.out}, {"season", (std::filesystem::path(o.out) / "season.json").string()},
                           {"trials", summary["jumps"].size()}, {"seconds", seconds},
                           {"epsilon_0m_vs_delta_tau", truth["epsilon_0m_vs_delta_tau"]},
                           {"epsilon_0m_vs_delta_kappa", truth["epsilon_0m_vs_delta_kappa"]}});
    return;
  }
  std::printf("season of %d athletes x %d jumps in %s (%.0f s): season.json and one trial folder per jump\n", season.athletes,
              season.jumps, o.out.c_str(), seconds);
  for (const char* line : {"epsilon_0m_vs_delta_tau", "epsilon_0m_vs_delta_kappa"})
    std::printf("  truth %-26s r %+.3f, slope %+.3f deg/deg (athlete means)\n", line, truth[line]["r"].get<double>(),
                truth[line]["slope"].get<double>());
}

}  // namespace

void AddSynthCommand(CLI::App& app) {
  auto* cmd = app.add_subcommand("synth", "Generate a synthetic trial with known truth (video, calibration image, "
                                          "force plate, truth files)");
  auto o = std::make_shared<Options>();
  SynthOptions& s = o->synth;
  cmd->add_option("--out", o->out, "Output folder (must not exist unless --force)")->required();
  cmd->add_flag("--force", o->force, "Replace an existing output folder");
  cmd->add_option("--seed", s.seed, "Random seed (noise, vibration, recorder start); same seed, same trial")
      ->capture_default_str();
  cmd->add_option("--scene", o->scene,
                  "Scene looks: plain (the original), cluttered, dark_suit, light_suit, flicker, cloud, shake, h264, "
                  "far, left, hard, or random (every aspect drawn from --seed; the options given override the draw)")
      ->capture_default_str();
  cmd->add_option("--posture", s.posture, "Take-off and flight posture: hip_large, hip_small or mh")
      ->capture_default_str();
  cmd->add_option("--fps", s.fps, "Video frame rate")->capture_default_str();
  cmd->add_option("--width", s.width, "Image width in pixels")->capture_default_str();
  cmd->add_option("--height", s.height, "Image height in pixels")->capture_default_str();
  cmd->add_option("--k1", s.k1, "Radial lens distortion k1 (normalised coordinates)")->capture_default_str();
  cmd->add_option("--noise", s.noise, "Video sensor noise sigma in grey levels")->capture_default_str();
  cmd->add_option("--blur", o->blur, "Motion blur over the exposure: on|off")->capture_default_str();
  cmd->add_option("--exposure", s.exposure, "Exposure (shutter) time in s, e.g. 0.004 to 0.0005")->capture_default_str();
  cmd->add_option("--codec", s.codec, "Video codec: mjpeg (default) or h264 (libx264 at --crf)");
  cmd->add_option("--format", s.format,
                  "Video file format: mp4 (the container of --codec), or a camera file from the grey frames: mraw12 "
                  "(video.mraw + video.cih, Photron), cine (12-bit packed, Phantom), tiff16 or png (video/img_%05d.*); "
                  "MRAW and CINE carry fps and the trigger frame in their header (docs/camera_files.md)")
      ->capture_default_str();
  cmd->add_option("--crf", s.crf, "x264 constant rate factor of --codec h264 (23 x264's default, 28-32 low bitrate)")
      ->capture_default_str();
  cmd->add_option("--barrier", o->barrier, "The 20 cm side barrier that hides the feet on the in-run: on|off")
      ->capture_default_str();
  cmd->add_option("--markers", o->markers,
                  "Joint markers at the seven landmarks: on|off, or a style: none, disc (bright disc in a dark ring, "
                  "on), white (white disc), rings (black-white rings), tape (bright band across the limb)")
      ->capture_default_str();
  cmd->add_option("--calib-clip", o->calib_clip,
                  "calib_clip.mp4 (+ truth/calib_clip.json): the calibration frame carried through the field and held still at 5 places, for calibrate CLIP: on|off (off: it adds about 40 % to the run); with a camera-file --format written in that format (calib_clip.mraw + .cih, calib_clip.cine, calib_clip/img_%05d.png)")
      ->capture_default_str();
  cmd->add_option("--plane-offset", s.plane_offset,
                  "Metres the athlete's landmarks are nearer the camera than the calibration frame")
      ->capture_default_str();
  cmd->add_option("--camera-side", o->camera_side,
                  "The in-run side the camera stands on: right (the jump goes to the image's right) or left")
      ->capture_default_str();
  cmd->add_option("--force-rate", s.force_rate, "Force and photocell sampling rate in Hz (e.g. 1000, 2000)")
      ->capture_default_str();
  cmd->add_option("--force-noise", s.force_noise, "Load-cell noise sigma in N")->capture_default_str();
  cmd->add_option("--trigger-latency", s.trigger_latency, "Video frame 0 = trigger photocell time + this (s)")
      ->capture_default_str();
  cmd->add_option("--trigger-photocell", o->trigger_photocell, "Photocell (m before the edge) that triggers the camera "
                                                               "(default: the hill's, 12 m)");
  cmd->add_option("--athlete-height", s.athlete_height, "Athlete height in m")->capture_default_str();
  cmd->add_option("--body-mass", s.body_mass, "Body mass in kg without equipment")->capture_default_str();
  cmd->add_option("--equipment", s.equipment, "Equipment file (default data/equipment/thesis_table6.json)");
  cmd->add_option("--speed", o->speed, "CoG speed along the track at the edge, m/s (default from --posture)");
  cmd->add_option("--vmax", o->vmax, "Maximum CoG velocity normal to the in-run, m/s (default from --posture)");
  cmd->add_option("--f2-f1", o->f2_f1, "Force style Fmax2/Fmax1, 1.0-1.6 (default from --posture)");
  cmd->add_option("--season", o->season,
                  "Write a season of N individual athletes (postures drawn from the study's groups) instead of one trial");
  SeasonOptions& so = o->season_options;
  cmd->add_option("--jumps", so.jumps, "Jumps per athlete of --season")->capture_default_str();
  cmd->add_option("--relation", o->relation,
                  "--season: delta_tau and delta_kappa follow epsilon_0m (on, the study's Fig. 20) or not (off)")
      ->capture_default_str();
  cmd->add_option("--relation-tau-slope", so.relation.tau_slope, "--season: delta_tau per deg of epsilon_0m")
      ->capture_default_str();
  cmd->add_option("--relation-tau-r", so.relation.tau_r, "--season: correlation of epsilon_0m and delta_tau")
      ->capture_default_str();
  cmd->add_option("--relation-kappa-slope", so.relation.kappa_slope, "--season: delta_kappa per deg of epsilon_0m")
      ->capture_default_str();
  cmd->add_option("--relation-kappa-r", so.relation.kappa_r, "--season: correlation of epsilon_0m and delta_kappa")
      ->capture_default_str();
  cmd->add_flag("--json", o->json, "Print the result as JSON");
  cmd->callback([o, cmd] {
    SynthOptions options = o->synth;
    options.blur = OnOff(o->blur, "--blur");
    options.barrier = OnOff(o->barrier, "--barrier");
    options.scene = SceneStyleFor(o->scene, options.seed);
    if (o->markers == "on" || o->markers == "off") {
      options.markers = OnOff(o->markers, "--markers");
    } else {
      options.scene.markers = MarkerStyleByName(o->markers);
      options.markers = options.scene.markers != MarkerStyle::kNone;
    }
    options.camera_side = ParseCameraSide(o->camera_side, "--camera-side");
    std::set<std::string> given;
    for (const char* name : {"--noise", "--exposure", "--blur", "--codec", "--crf", "--fps", "--width", "--height", "--markers",
                             "--camera-side"})
      if (cmd->count(name)) given.insert(name);
    ApplySceneStyle(options, given);
    options.calib_clip = OnOff(o->calib_clip, "--calib-clip");
    if (cmd->count("--speed")) options.speed = o->speed;
    if (cmd->count("--vmax")) options.vmax = o->vmax;
    if (cmd->count("--f2-f1")) options.f2_f1 = o->f2_f1;
    if (cmd->count("--trigger-photocell")) options.trigger_photocell = o->trigger_photocell;
    if (cmd->count("--season")) {
      RunSeason(*o, options, cmd->count("--posture") > 0);
      return;
    }
    for (const char* season_only : {"--jumps", "--relation", "--relation-tau-slope", "--relation-tau-r",
                                    "--relation-kappa-slope", "--relation-kappa-r"})
      if (cmd->count(season_only)) throw UsageError(std::string(season_only) + " needs --season N");
    const SynthReport report = WriteSyntheticTrial(options, o->out, o->force, [](const std::string& message) {
      std::cerr << "synth: " << message << "\n";
    });
    if (o->json) {
      std::cout << DumpJson({{"out", report.out.string()},
                             {"trial", (report.out / "trial.json").string()},
                             {"frames", report.frames},
                             {"codec", report.codec},
                             {"seconds", report.seconds},
                             {"render_seconds", report.render_seconds}});
      return;
    }
    std::printf("synthetic trial in %s (%d frames, %s) in %.1f s (video %.1f s)\n", report.out.string().c_str(),
                report.frames, report.codec.c_str(), report.seconds, report.render_seconds);
    std::printf("  trial.json, %s, calib.png,%s force.csv, seeds.csv, truth/frames.csv, truth/takeoff.json, "
                "truth/camera.json%s%s\n",
                ReadJsonFile(report.out / "trial.json").at("video").get<std::string>().c_str(), options.calib_clip ? (" " + ReadJsonFile(report.out / "truth/calib_clip.json").at("video").get<std::string>() + ",").c_str() : "",
                options.calib_clip ? ", truth/calib_clip.json" : "",
                options.scene.name == "plain" ? "" : ", truth/scene.json");
    if (options.scene.name != "plain")
      std::printf("  scene %s: %s\n", options.scene.name.c_str(), SceneStyleJson(options.scene)["family"].dump().c_str());
  });
}

}  // namespace skjump::apps
