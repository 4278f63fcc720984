#pragma once
// `skjump analyze --video V --calib-image C --athlete A ...`: a new recording given by its files
// and options instead of a hand-written trial.json. Everything trial.json can say is an option;
// the options are checked (files exist, values in range) before anything is written, the seeds
// are chosen (ChooseSeeds), and the trial.json written into the results folder says exactly what
// was used. Errors name the option and the fix, never a temporary file.
#include <filesystem>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include <CLI/CLI.hpp>

#include "core/error.h"
#include "core/json_file.h"
#include "vision/seed_points.h"

namespace skjump::apps {

struct NewRecordingOptions {
  std::string video, calib_image, force_csv, athlete;
  // The world origin: the take-off edge's pixel (--origin, or clicked with --pick-origin), or where
  // the frame stands relative to the edge (--frame-position of tag --frame-position-tag).
  std::string origin, frame_position;
  std::optional<int> frame_position_tag;
  bool pick_origin = false;
  // Unset: a camera file's header gives them (docs/camera_files.md); any other video 240 fps, 0 s.
  std::optional<double> fps, latency;
  // Landmarks: a landmark file (digitised or DeepLabCut), or seeds to track from.
  std::string landmarks, seeds, markers = "auto";
  bool digitize = false;  // the seeds clicked in a window (vision/seed_digitizer.h)
  std::vector<std::string> landmark_names;  // DeepLabCut BODYPART=LANDMARK
  // Calibration.
  std::string distortion = "auto", points, intrinsics;
  std::optional<double> plane_offset, rotation, tag_size, frame_size;
  // The force file's dialect and the camera's trigger.
  std::vector<std::string> columns, units, factors;
  double sample_rate = 0;
  std::string trigger, protocol;
  std::string hill, label;
  bool given() const { return !video.empty() || !calib_image.empty() || !athlete.empty() || !force_csv.empty(); }
};

// Declares the options on analyze's command.
void AddNewRecordingOptions(CLI::App& cmd, NewRecordingOptions& o);

// Every option's file and value, before any work or output: UsageError naming the option.
void CheckNewRecording(const NewRecordingOptions& o);

// The frame rate to read --video at: --fps, else 0 for a camera file (its header's rate), else 240.
double NewRecordingFps(const NewRecordingOptions& o);

// --pick-origin: the take-off edge clicked on the calibration image, stored in `o.origin`
// (nothing without --pick-origin). Call after CheckNewRecording, before NewRecordingTrial.
void PickOriginIfAsked(NewRecordingOptions& o);

// The seed points and how they were found.
struct ChosenSeeds {
  std::optional<std::filesystem::path> file;  // a seeds file given with --seeds
  std::optional<SeedPoints> points;           // found here (written as seeds.csv in the results)
  Json source;                                // trial.json's "seeds_source": method, frame, detail
};

// Called with a line of progress.
using SeedProgress = std::function<void(const std::string&)>;

// The one place where a new recording's seeds are chosen: nothing with --landmarks; --seeds FILE;
// --digitize (clicked in a window); else, with joint markers (--markers auto|on), the frame where all seven are seen. Without
// markers, or when no frame shows them: UsageError naming the three ways (--seeds, joint
// markers, --digitize).
std::optional<ChosenSeeds> ChooseSeeds(const NewRecordingOptions& o, const SeedProgress& progress);

// trial.json of the new recording: absolute paths, every option given, the seeds ("seeds.csv"
// beside it when found here) and how they were found. `trial_file` is its final place (its id
// unless --label).
Json NewRecordingTrial(const NewRecordingOptions& o, const std::optional<ChosenSeeds>& seeds,
                       const std::filesystem::path& trial_file);

// An InputError about `trial_file` (the staged trial.json) as a UsageError naming the option
// that set the field; any other error is rethrown as it is.
[[noreturn]] void RethrowNamingOption(const InputError& error, const std::filesystem::path& trial_file);

}  // namespace skjump::apps
