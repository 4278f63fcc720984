// skjump analyze: one command from a recorded trial to the take-off posture, the annotated video
// and the report (docs/file_formats.md). A thin wrapper over analysis/analyze_trial.h.
#include <chrono>
#include <cmath>
#include <cstdio>
#include <iostream>

#include "analysis/analyze_trial.h"
#include "analysis/quality.h"
#include "analysis/report_html.h"
#include "apps/commands.h"
#include "apps/new_recording.h"
#include "core/error.h"
#include "core/export_table.h"
#include "core/output_files.h"
#include "core/trial.h"
#include "study/database.h"
#include "study/results_store.h"
#include "sync/analog_recording.h"
#include "sync/force_report.h"
#include "vision/landmark_file.h"

namespace fs = std::filesystem;

namespace skjump::apps {
namespace {

struct AnalyzeCommandOptions {
  std::string trial, out, db;
  NewRecordingOptions recording;  // a new recording without a hand-written trial.json
  std::string cutoff = "auto";
  std::string uncertainty = "200";  // Monte Carlo draws of the 95 % intervals, or "off"
  uint64_t uncertainty_seed = 1;
  int slow_motion = 1;
  std::string crop, jump_direction, csv_dialect = "plain";
  bool no_split = false, no_overlay = false, no_report = false, json = false, force = false, quiet = false;
  bool allow_gaps = false;
};

// The trial of a new recording: its trial.json (from the options, seeds chosen) staged in the
// results folder and read back; errors name the options. `analysis_file` receives the place the
// results name it by (its final place).
Trial TrialFromFiles(const AnalyzeCommandOptions& o, const OutputDirectory& out, std::optional<fs::path>& analysis_file) {
  NewRecordingOptions r = o.recording;
  PickOriginIfAsked(r);  // after the results folder is known to be free: nothing clicked in vain
  analysis_file = fs::absolute(out.final_path() / "trial.json").lexically_normal();
  const fs::path staged = out.staging() / "trial.json";
  const auto load = [&](const std::optional<ChosenSeeds>& seeds) {
    out.Write("trial.json", DumpJson(NewRecordingTrial(r, seeds, *analysis_file)));
    try {
      Trial trial = LoadTrial(staged);
      // The force file with the options' columns, units and factors, read before the long work.
      if (trial.force) ReadAnalogRecording(trial.force->file.string(), ImportSettingsOf(trial));
      return trial;
    } catch (const InputError& e) {
      RethrowNamingOption(e, staged);
    }
  };
  load(std::nullopt);  // every field checked before the seed search
  const auto say = [&o](const std::string& message) {
    if (!o.quiet) std::cerr << "analyze: seeds: " << message << "\n";
  };
  const std::optional<ChosenSeeds> seeds = ChooseSeeds(r, say);
  if (seeds && seeds->points) {
    const SeedPoints& p = *seeds->points;
    LandmarkSeries row = LandmarkSeries::Empty(p.names, {p.frame}, LandmarkUnit::kPixels);
    for (size_t i = 0; i < p.names.size(); ++i) row.points[i][0] = p.points[i];
    out.Write("seeds.csv", LandmarkFileText(row, nullptr));
  }
  return load(seeds);
}

// --uncertainty N | off: N draws (checked by UncertaintyOptions::Check, its field named by the option).
void ParseUncertaintyOption(const std::string& text, uint64_t seed, UncertaintyOptions& options) {
  options.seed = seed;
  if (text == "off") {
    options.enabled = false;
    return;
  }
  size_t used = 0;
  int draws = 0;
  try {
    draws = std::stoi(text, &used);
  } catch (const std::exception&) {
    used = 0;
  }
  if (used == 0 || used != text.size())
    throw UsageError("--uncertainty '" + text + "' is not a number of draws: give N (e.g. 200, the default) or off");
  options.draws = draws;
  try {
    options.Check();
  } catch (const UsageError& e) {
    throw UsageError(std::string("--uncertainty ") + text + ": " + e.what());
  }
}

// Every warning of every stage (analysis/quality.h), printed last so that it stays on the screen.
void PrintQuality(const Json& quality) {
  std::printf("%s\n", QualityHeadline(quality).c_str());
  for (const Json& item : quality)
    std::printf("  %-7s %-26s %s\n", item.at("severity").get<std::string>().c_str(), item.at("code").get<std::string>().c_str(),
                item.at("message").get<std::string>().c_str());
}

// "  95 % [lo, hi], se x; 62 % from the calibration, 31 % from tracking" after a printed value.
void PrintInterval(const TrialAnalysis& analysis, const std::string& name) {
  const QuantityInterval* q = analysis.uncertainty ? analysis.uncertainty->Find(name) : nullptr;
  if (q && std::isfinite(q->se))
    std::printf("   95 %% [%.2f, %.2f], se %.2f; %s", q->lo, q->hi, q->se, LargestSourcesText(*q).c_str());
  std::printf("\n");
}

void PrintSummary(const Json& results, const TrialAnalysis& analysis) {
  std::printf("\nTake-off posture at the edge (%s)\n", analysis.landmark_source.c_str());
  const Json& posture = results["takeoff_posture"];
  if (posture.is_object()) {
    for (const char* key : {"epsilon", "theta", "tau", "kappa", "gamma", "alpha", "knee", "hip", "Vx", "Vy", "beta"})
      if (posture.contains(key) && posture[key].is_number()) {
        std::printf("  %-8s %9.2f", key, posture[key].get<double>());
        PrintInterval(analysis, std::string("takeoff_posture.") + key);
      }
  } else {
    std::printf("  not computed: %s\n", results.value("takeoff_posture_error", std::string()).c_str());
  }
  if (results["force"].is_object()) {
    std::printf("Force plate\n");
    // Only a lab's own export is worth stating (skjump writes plain comma-separated files).
    const std::string dialect = results["force"].value("file_dialect", std::string("comma-separated"));
    if (dialect != "comma-separated") std::printf("  Force file: %s\n", dialect.c_str());
    for (const char* key : {"Fmax1", "Fmax2", "F2_F1", "Vmax", "DCG_min", "T1", "DCG_0m", "I_6_0"})
      if (results["force"].contains(key) && results["force"][key].is_number()) {
        std::printf("  %-8s %9.3f", key, results["force"][key].get<double>());
        PrintInterval(analysis, std::string("force.") + key);
      }
  }
  if (!results["force"].is_object()) std::printf("Force plate: %s\n", results.value("force_error", std::string("none")).c_str());
  if (!results["sync"].is_object()) std::printf("Sync check: not done: %s\n", results.value("sync_error", std::string()).c_str());
  if (results["sync"].is_object())
    std::printf("Sync check (trigger %s): video vs 0 m photocell %+.2f ms (%+.2f frames)%s\n", results["sync"]["trigger_photocell"].get<std::string>().c_str(),
                results["sync"]["offset_ms"].get<double>(), results["sync"]["offset_frames"].get<double>(), results["sync"]["flagged"].get<bool>() ? "  FLAGGED" : "  ok");
  std::printf("%s\n", KinematicsMethodText(results["kinematics"]).c_str());
  if (analysis.camera_header) std::printf("%s\n", CameraHeaderLine(*analysis.camera_header).c_str());
  std::printf("Calibration: %d control points, RMS %.2f mm, max %.2f mm", results["calibration"]["points"].get<int>(),
              results["calibration"]["rms_mm"].get<double>(), results["calibration"]["max_mm"].get<double>());
  // The lens distortion fitted, and whether auto chose it (calib.json's report has the test).
  const Json distortion = results["calibration"]["report"].value("distortion", Json::object());
  if (distortion.contains("model"))
    std::printf("; lens distortion %s (--distortion %s)", distortion["model"].get<std::string>().c_str(),
                distortion.value("requested", std::string("?")).c_str());
  std::printf("\n");
  std::printf("Time per stage:");
  double wall = 0, cpu = 0;
  for (const auto& stage : analysis.times) {
    std::printf(" %s %.2f s (CPU %.2f s);", stage.stage.c_str(), stage.seconds, stage.cpu_seconds);
    wall += stage.seconds, cpu += stage.cpu_seconds;
  }
  std::printf(" total %.2f s (CPU %.2f s)", wall, cpu);
  std::printf("\n");
}

void Run(const AnalyzeCommandOptions& o) {
  if (o.out.empty()) throw UsageError("give the results folder with --out DIR");
  if (o.slow_motion < 1) throw UsageError("--slow-motion must be 1 or more");
  AnalyzeOptions options;
  ParseCutoffOption(o.cutoff, options.kinematics);
  ParseUncertaintyOption(o.uncertainty, o.uncertainty_seed, options.uncertainty);
  options.kinematics.split_at_takeoff = !o.no_split;
  options.overlay = !o.no_overlay;
  options.report = !o.no_report;
  options.overlay_slow_motion = o.slow_motion;
  options.csv_style = ParseCsvStyle(o.csv_dialect);
  options.label = o.recording.label;  // --label: also the trial's id of a new recording
  options.video.allow_gaps = o.allow_gaps;
  if (!o.jump_direction.empty()) options.calibrate.jump_direction = ParseJumpDirection(o.jump_direction, "--jump-direction");
  if (!o.crop.empty()) {
    int w = 0, h = 0;
    if (std::sscanf(o.crop.c_str(), "%dx%d", &w, &h) != 2 || w < 16 || h < 16) throw UsageError("--crop must be WxH in pixels, e.g. 320x240");
    options.overlay_crop = cv::Size(w, h);
  }

  if (!o.trial.empty() && o.recording.given()) throw UsageError("give either TRIAL.json or --video/--calib-image/--athlete, not both");
  if (!o.trial.empty() && (!o.recording.seeds.empty() || !o.recording.landmarks.empty()))  // not silently ignored
    throw UsageError("--seeds and --landmarks belong to a new recording (--video ...); with TRIAL.json set its \"seeds\" or \"landmarks\" field");
  if (o.trial.empty()) CheckNewRecording(o.recording);  // before anything is written
  const auto start = std::chrono::steady_clock::now();
  OutputDirectory out(o.out, o.force);  // refuses an existing folder before any work
  std::optional<fs::path> analysis_file;  // the new recording's trial.json in the results
  const Trial trial = o.trial.empty() ? TrialFromFiles(o, out, analysis_file) : LoadTrial(o.trial);
  const AnalyzeProgress progress = [&o](const std::string& stage, const std::string& message) {
    if (!o.quiet) std::cerr << "analyze: " << stage << ": " << message << "\n";
  };
  TrialAnalysis analysis;
  Json results;
  try {
    analysis = AnalyzeTrial(trial, options, progress);
    analysis.trial_file = analysis_file;
    results = WriteTrialOutputs(analysis, options, out.staging(), progress);
  } catch (const InputError& e) {
    if (!analysis_file) throw;
    RethrowNamingOption(e, trial.path);
  }
  if (!o.db.empty()) {
    if (!o.quiet) std::cerr << "analyze: storing the results in " << o.db << "\n";
    study::Database db(o.db, study::Database::Mode::kReadWrite);
    study::StoreResults(db, results, (fs::path(o.out) / "results.json").string(), [&o](size_t, size_t) {
      if (!o.quiet) std::cerr << "analyze: database: results written, committing\n";
    });
  }
  out.Commit();
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  if (o.json) {
    std::cout << DumpJson(results);
    return;
  }
  PrintSummary(results, analysis);
  std::printf("Results in %s (%.1f s): results.json, kinematics.csv, by_distance.csv, trial.xlsx%s%s%s%s\n", o.out.c_str(), seconds,
              analysis.kinematics.takeoff ? ", takeoff_posture.csv" : "", analysis.force ? ", force.json, force_metrics.csv" : "", options.overlay ? ", overlay.mp4" : "",
              options.report ? ", report.html" : "");
  if (options.report) std::printf("Report: %s\n", (fs::absolute(o.out) / "report.html").lexically_normal().c_str());
  PrintQuality(results.at("quality"));
}

}  // namespace

void AddAnalyzeCommand(CLI::App& app) {
  auto* cmd = app.add_subcommand("analyze", "The whole pipeline of a trial: calibration, landmarks, kinematics, force, sync, overlay, report");
  auto o = std::make_shared<AnalyzeCommandOptions>();
  cmd->add_option("trial", o->trial, "trial.json (or, for a new recording, --video, --calib-image, --athlete [, --force-csv] and the options below)");
  cmd->add_option("--out", o->out, "Results folder (created; replaced only with --force)")->required();
  cmd->add_option("--db", o->db, "Also store the results in this study database (SQLite)");
  AddNewRecordingOptions(*cmd, o->recording);
  cmd->add_option("--cutoff", o->cutoff, "Low-pass cutoff of the coordinates: 'auto' (Winter's residual analysis per coordinate), "
                  "'auto-pooled', a frequency in Hz (the study: 6) or 'none'")->capture_default_str();
  cmd->add_option("--uncertainty", o->uncertainty,
                  "95 % intervals on every take-off number: N Monte Carlo draws over the kinematics and force stages "
                  "(docs/uncertainty.md), or off")->capture_default_str();
  cmd->add_option("--uncertainty-seed", o->uncertainty_seed, "Seed of the draws (same seed, bit-identical intervals)")->capture_default_str();
  cmd->add_option("--jump-direction", o->jump_direction,
                  "Where the jump goes in the image (world X): auto (default: the take-off edge's side of the calibration frame, "
                  "or the trial's calibration.jump_direction), right or left (camera on the in-run's left side)");
  cmd->add_flag("--no-split", o->no_split, "Filter across the take-off (the study's method) instead of the in-run and the flight apart");
  cmd->add_option("--slow-motion", o->slow_motion, "Overlay video played K times slower")->capture_default_str();
  cmd->add_option("--crop", o->crop, "Overlay video cropped to WxH around the athlete");
  cmd->add_flag("--no-overlay", o->no_overlay, "Skip overlay.mp4");
  cmd->add_option("--csv-dialect", o->csv_dialect,
                  "CSV files written: plain (comma, decimal point) or excel-de (semicolon, decimal comma, CRLF, UTF-8 BOM)")
      ->capture_default_str();
  cmd->add_flag("--allow-gaps", o->allow_gaps,
                "An image-sequence video with missing frame numbers: repeat the image before each gap (reported) instead of refusing it");
  cmd->add_flag("--no-report", o->no_report, "Skip report.html");
  cmd->add_flag("--json", o->json, "Print results.json instead of the summary");
  cmd->add_flag("--quiet", o->quiet, "No progress messages");
  cmd->add_flag("--force", o->force, "Replace an existing results folder");
  cmd->callback([o] { Run(*o); });
}

}  // namespace skjump::apps
