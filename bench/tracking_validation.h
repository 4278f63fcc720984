#pragma once
// The tracking validation harness (bench/validate_tracking.cpp, scripts/validate.sh): randomised
// synthetic scenes (`skjump synth --scene random`), each tracked from its seeds.csv by the
// library tracker (vision/landmark_tracker.h) as `skjump track` does, compared with
// truth/frames.csv. Issue 15 "How it is checked".
#include <array>
#include <filesystem>
#include <functional>
#include <string>
#include <vector>

#include "core/json_file.h"

namespace skjump::validation {

// Per landmark over one scene.
struct LandmarkErrors {
  std::string name;
  double rms = 0, p95 = 0, max = 0;  // px, over visible frames with a tracked point
  int visible = 0;                   // frames where the truth says visible
  int tracked_visible = 0;           // of those, frames with a tracked point
  int tracked = 0;                   // frames with a tracked point (visible or not)
  int unflagged_over_3px = 0;        // tracked frames > 3 px off with q >= 0.5 (visible or not)
  int worst_frame = -1;              // frame of `max`
};

struct SceneResult {
  uint64_t seed = 0;
  bool markers = false;
  std::string dir;                   // the trial folder
  Json scene;                        // truth/scene.json
  std::vector<LandmarkErrors> landmarks;
  double rms = 0, p95 = 0, max = 0;  // px, all landmarks pooled
  double unflagged_share = 0;        // unflagged > 3 px / tracked point-frames
  double lost_share = 0;             // visible point-frames without a tracked point / visible point-frames
  int worst_frame = -1;              // frame of the largest error
  std::string worst_landmark;
  double synth_seconds = 0, track_seconds = 0;
  std::string error;                 // non-empty: synth or track failed (counted as a failed scene)
};

struct HarnessOptions {
  int scenes = 30;
  uint64_t first_seed = 1000;
  std::vector<uint64_t> seeds;       // when given: these seeds instead of first_seed + 0..scenes-1
  std::string scene = "random";      // --scene of the generated trials
  bool with_markers = true, without_markers = true;
  int jobs = 1;
  std::filesystem::path out = "validation";
  // Overrides of the drawn values (0 = drawn), e.g. small scenes for the CI subset.
  int width = 0, height = 0;
  double fps = 0;
  // Caps on the drawn values (0 = none): a drawn size or rate above them is replaced by the cap
  // (width x height scaled to the cap's width, the aspect ratio kept), to bound the run time.
  int max_width = 0;
  double max_fps = 0;
  bool keep_videos = true;
};

using HarnessProgress = std::function<void(const std::string& line)>;

// Generates, tracks and measures one scene (its folder under options.out/scenes).
SceneResult RunScene(const HarnessOptions& options, uint64_t seed, bool markers);
// All scenes (options.jobs threads), in seed order.
std::vector<SceneResult> RunHarness(const HarnessOptions& options, const HarnessProgress& progress);

// Goals of issue 15 and the per-family tables.
struct GoalResult {
  std::string goal;
  bool pass = false;
  std::string measured;
};
std::vector<GoalResult> EvaluateGoals(const std::vector<SceneResult>& results);
// The markdown report: goals, per-family median/95th/worst of the scene RMS, worst scenes.
std::string MarkdownReport(const std::vector<SceneResult>& results, const HarnessOptions& options);
Json ResultsJson(const std::vector<SceneResult>& results, const HarnessOptions& options);
// The results of a validation.json (ResultsJson), e.g. to join runs over several seed ranges.
std::vector<SceneResult> ResultsFromJson(const Json& json);
// The frame of the largest error with truth (green circles) and tracked points (red crosses),
// written as PNG; false when the scene has no such frame.
bool WriteWorstPicture(const SceneResult& result, const std::filesystem::path& png);

}  // namespace skjump::validation
