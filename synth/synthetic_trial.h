#pragma once
// A whole synthetic trial (`skjump synth`): the motion, the force recording, the camera, the
// truth files and the rendered video and calibration image, written as one results folder
// (OutputDirectory: nothing is left behind on error, an existing folder is replaced only with
// force). Deterministic for a seed.
#include <cstdint>
#include <filesystem>
#include <functional>
#include <memory>
#include <optional>
#include <set>
#include <string>

#include "calib/camera_model.h"
#include "core/athlete.h"
#include "core/inrun_profile.h"
#include "core/json_file.h"
#include "synth/force_recording.h"
#include "synth/motion_model.h"
#include "synth/posture_presets.h"
#include "synth/render_camera.h"
#include "synth/scene_style.h"
#include "synth/truth_files.h"

namespace skjump {

struct SynthOptions {
  uint64_t seed = 1;
  std::string posture = "hip_large";
  // Video and camera (the renderer's RenderOptions).
  double fps = 240;
  int width = 1280, height = 720;  // px: 77.6 px per metre in the study's view (render_camera.h)
  double k1 = 0;             // radial distortion
  double noise = 2.0;        // grey levels, sensor noise
  bool blur = true;          // motion blur over the exposure
  double exposure = 1.0 / 1000;  // s, shutter time (with blur)
  std::string codec;         // video codec: "" or "mjpeg" (default), "h264" (libx264 at crf)
  int crf = 28;              // x264 constant rate factor of "h264" (higher = lower bitrate)
  // The video's file format: "mp4" (the container of `codec`), or a camera file written from the
  // grey frames (vision/camera_file_writer.h): mraw12 (video.mraw + video.cih), cine (12-bit
  // packed), tiff16 or png (video/img_%05d.*). MRAW and CINE carry fps and the trigger frame in
  // their header, so trial.json then states neither.
  std::string format = "mp4";
  // The scene's looks (--scene; synth/scene_style.h): clutter, light, shake, camera distance and
  // roll, athlete colours, marker style (drawn when `markers`). Default: the plain scene.
  SceneStyle scene;
  bool barrier = true;       // the 20 cm side barrier hides the feet on the in-run
  bool markers = true;       // joint markers at the seven landmarks
  double plane_offset = 0;   // m, athlete's landmarks nearer the camera than the calibration frame
  // The in-run side the camera stands on: right (the jump to the image's right) or left
  // (render_camera.h); the truth's world frame is the same.
  CameraSide camera_side = CameraSide::kRight;
  // calib_clip.mp4, the frame carried through the field (render_calibration_clip.h). Off by default: it
  // adds about 40 % to a trial's generation (640x480: 2.4 s vs 1.7 s CPU; 1280x720: 9.3 s vs 6.5 s).
  bool calib_clip = false;
  // Force plate and photocells.
  double force_rate = 2000;       // Hz
  double force_noise = 4.0;       // N, load-cell noise sigma
  bool vibration = true;
  double trigger_latency = 0;     // s, video frame 0 = trigger photocell + latency
  std::optional<double> trigger_photocell;  // m; default: the hill's camera trigger (12 m)
  // Athlete.
  double athlete_height = 1.75, body_mass = 61.6;
  std::string equipment;  // equipment file; default data/equipment/thesis_table6.json
  // Take-off (defaults from the posture preset).
  std::optional<double> speed, vmax, f2_f1;
  std::string hill = "hakuba_k90_takeoff";
  // A season's individual (synth/season.h): its posture replaces --posture's preset, its name
  // and trial fields (id, round, session) go into trial.json.
  std::optional<PosturePreset> individual;
  std::string athlete_name = "synthetic athlete";
  Json trial_fields = Json::object();
};

// Takes the scene's drawn noise, exposure, codec, frame rate, size and marker style into
// `options`, except for the options the user gave (CLI names: "--noise", "--exposure", "--blur",
// "--codec", "--crf", "--fps", "--width", "--height", "--markers", "--camera-side"); then the scene records the
// values finally used. `--markers on` keeps a drawn style other than none (else disc).
void ApplySceneStyle(SynthOptions& options, const std::set<std::string>& given);

// Throws UsageError naming the option for anything out of range (before any work is done).
void ValidateSynthOptions(const SynthOptions& options);

// The trial without the rendered files.
struct SyntheticTrialData {
  SynthOptions options;
  Athlete athlete;
  std::unique_ptr<InrunProfile> hill;
  std::unique_ptr<BodyGeometry> body;
  std::unique_ptr<SynthMotion> motion;
  CameraModel camera;
  ForceRecording force;
  VideoTiming video;
  double trigger_photocell = 12;
  Json generator;  // the options and the generator's derived choices (crouch knee, ...)
};
SyntheticTrialData PrepareSyntheticTrial(const SynthOptions& options);

struct SynthReport {
  std::filesystem::path out;
  int frames = 0;
  std::string codec;
  double seconds = 0;        // whole generation
  double render_seconds = 0; // of which video rendering and encoding
};

// Progress messages (one line each) for stderr.
using SynthProgress = std::function<void(const std::string& message)>;

// Generates and writes the trial folder `out` (refuses an existing non-empty folder unless
// `force`). InputError/UsageError for bad options or an unwritable folder, before anything is
// written.
SynthReport WriteSyntheticTrial(const SynthOptions& options, const std::filesystem::path& out, bool force,
                                const SynthProgress& progress = {});

}  // namespace skjump
