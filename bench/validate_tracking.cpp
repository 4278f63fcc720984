// The tracking validation harness (issue 15 "How it is checked"): N randomised scenes with and
// without markers, each generated (`skjump synth --scene random --seed S`), tracked from its
// seeds.csv with the library tracker and compared with truth/frames.csv. Prints a markdown table
// (goals pass/fail, per variant family median/95th/worst, per landmark, the worst scene) and
// writes OUT/validation.json, OUT/validation.md and OUT/worst_markers.png / worst_markerless.png
// (the frame with the largest error, truth and tracked points drawn).
//
//   validate_tracking [--scenes 30] [--first-seed 1000 | --seeds S1 S2 ...] [--jobs 1] [--out validation]
//                     [--markers both|on|off] [--scene random] [--width W --height H --fps F]
//                     [--max-width W] [--max-fps F]
//                     [--assert-rms-markers PX] [--assert-rms-markerless PX] [--assert-lost SHARE]
//                     [--assert-unflagged SHARE]
//   validate_tracking --from-json A/validation.json B/validation.json --out DIR   (join runs)
// The --assert-* options make it a test: exit 1 when a scene's RMS (or lost-while-visible share,
// or unflagged > 3 px share) exceeds the bound (bench/CMakeLists.txt's validate.ci_subset).
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <algorithm>
#include <set>

#include <CLI/CLI.hpp>

#include "bench/tracking_validation.h"
#include "core/json_file.h"
#include "core/output_files.h"

using namespace skjump;
using namespace skjump::validation;

namespace {

struct Bounds {
  double rms_markers = 0, rms_markerless = 0, lost = 0, unflagged = 0;
};

int CheckBounds(const std::vector<SceneResult>& results, const Bounds& b) {
  int failures = 0;
  for (const auto& r : results) {
    auto fail = [&](const std::string& what) {
      std::fprintf(stderr, "validate: FAIL seed %llu %s: %s\n", static_cast<unsigned long long>(r.seed),
                   r.markers ? "markers" : "markerless", what.c_str());
      ++failures;
    };
    if (!r.error.empty()) {
      fail(r.error);
      continue;
    }
    const double rms_bound = r.markers ? b.rms_markers : b.rms_markerless;
    if (rms_bound > 0 && !(r.rms <= rms_bound)) fail("RMS " + std::to_string(r.rms) + " px > " + std::to_string(rms_bound));
    if (b.lost > 0 && r.lost_share > b.lost) fail("lost while visible " + std::to_string(r.lost_share) + " > " + std::to_string(b.lost));
    if (b.unflagged > 0 && r.unflagged_share > b.unflagged)
      fail("unflagged > 3 px " + std::to_string(r.unflagged_share) + " > " + std::to_string(b.unflagged));
  }
  return failures;
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"Tracking validation on randomised synthetic scenes (issue 15)"};
  HarnessOptions o;
  std::string markers = "both", out = "validation";
  Bounds bounds;
  app.add_option("--scenes", o.scenes, "Number of scenes (each with and without markers)")->capture_default_str();
  app.add_option("--first-seed", o.first_seed, "Seed of the first scene (then +1 each)")->capture_default_str();
  app.add_option("--seeds", o.seeds, "These seeds instead of --first-seed and --scenes (a fixed subset)");
  app.add_option("--scene", o.scene, "--scene of skjump synth (random or a named variant)")->capture_default_str();
  app.add_option("--markers", markers, "both, on or off")->capture_default_str();
  app.add_option("--jobs", o.jobs, "Scenes generated and tracked in parallel")->capture_default_str();
  app.add_option("--out", out, "Output folder (scenes/, validation.json, validation.md, worst_*.png)")->capture_default_str();
  app.add_option("--width", o.width, "Override the drawn image width (px)");
  app.add_option("--height", o.height, "Override the drawn image height (px)");
  app.add_option("--fps", o.fps, "Override the drawn frame rate");
  app.add_option("--max-width", o.max_width, "Cap on the drawn image width (px; aspect ratio kept)");
  app.add_option("--max-fps", o.max_fps, "Cap on the drawn frame rate");
  app.add_flag("!--keep-videos", o.keep_videos, "Delete each scene's video.mp4 after measuring");
  std::vector<std::string> from_json;
  app.add_option("--from-json", from_json,
                 "Do not run: report on the results of earlier runs' validation.json files (joined, e.g. seed ranges)");
  app.add_option("--assert-rms-markers", bounds.rms_markers, "Fail when a marked scene's RMS exceeds this (px)");
  app.add_option("--assert-rms-markerless", bounds.rms_markerless, "Fail when a markerless scene's RMS exceeds this (px)");
  app.add_option("--assert-lost", bounds.lost, "Fail when a scene's lost-while-visible share exceeds this (0..1)");
  app.add_option("--assert-unflagged", bounds.unflagged, "Fail when a scene's unflagged > 3 px share exceeds this (0..1)");
  CLI11_PARSE(app, argc, argv);
  if (markers != "both" && markers != "on" && markers != "off") {
    std::cerr << "validate: --markers must be both, on or off\n";
    return 2;
  }
  o.with_markers = markers != "off";
  o.without_markers = markers != "on";
  o.out = out;
  if (!o.seeds.empty()) {
    o.scenes = static_cast<int>(o.seeds.size());
    o.first_seed = *std::min_element(o.seeds.begin(), o.seeds.end());
  }
  std::filesystem::create_directories(o.out);
  std::vector<SceneResult> results;
  if (!from_json.empty()) {
    std::set<uint64_t> seeds;
    for (const auto& file : from_json) {
      const auto part = ResultsFromJson(ReadJsonFile(file));
      results.insert(results.end(), part.begin(), part.end());
    }
    for (const auto& r : results) seeds.insert(r.seed);
    o.scenes = static_cast<int>(seeds.size());
    if (!seeds.empty()) o.first_seed = *seeds.begin();
  } else {
    std::cerr << "validate: " << o.scenes << " scenes x " << (markers == "both" ? 2 : 1) << " into " << out << " ("
              << o.jobs << " jobs)\n";
    results = RunHarness(o, [](const std::string& line) { std::cerr << "validate: " << line << "\n"; });
  }
  for (bool with : {true, false}) {
    const SceneResult* worst = nullptr;
    for (const auto& r : results)
      if (r.markers == with && r.error.empty() && (!worst || r.rms > worst->rms)) worst = &r;
    if (worst) WriteWorstPicture(*worst, o.out / (with ? "worst_markers.png" : "worst_markerless.png"));
  }
  const std::string report = MarkdownReport(results, o);
  WriteFileAtomically(o.out / "validation.md", report, true);
  WriteFileAtomically(o.out / "validation.json", DumpJson(ResultsJson(results, o)), true);
  std::cout << report;
  return CheckBounds(results, bounds) ? 1 : 0;
}
