// skjump analyze: one command from a recorded trial to the take-off posture, the annotated video
// and the report (SPEC 11). A thin wrapper over analysis/analyze_trial.h.
#include <chrono>
#include <cstdio>
#include <iostream>

#include "analysis/analyze_trial.h"
#include "analysis/quality.h"
#include "analysis/report_html.h"
#include "apps/commands.h"
#include "core/error.h"
#include "core/output_files.h"
#include "core/trial.h"
#include "study/database.h"
#include "study/results_store.h"

namespace fs = std::filesystem;

namespace skjump::apps {
namespace {

struct AnalyzeCommandOptions {
  std::string trial, out, db;
  // A new recording without a hand-written trial.json.
  std::string video, calib_image, force_csv, athlete, origin;
  double fps = 240, latency = 0;
  std::string cutoff = "auto";
  int slow_motion = 1;
  std::string crop;
  bool no_split = false, no_overlay = false, no_report = false, json = false, force = false, quiet = false;
};

// trial.json for a recording given by its files (written into the results as trial.json).
Json TrialFromFiles(const AnalyzeCommandOptions& o) {
  if (o.video.empty() || o.calib_image.empty() || o.athlete.empty())
    throw UsageError("without TRIAL.json give --video, --calib-image and --athlete (and --force-csv when there is a force recording)");
  auto absolute = [](const std::string& path) { return fs::absolute(path).lexically_normal().string(); };
  Json trial = {{"video", absolute(o.video)}, {"fps", o.fps}, {"trigger_latency", o.latency},
                {"calibration", {{"image", absolute(o.calib_image)}}}, {"athlete", absolute(o.athlete)},
                {"hill", "hakuba_k90_takeoff"}};
  if (!o.origin.empty()) {
    double u = 0, v = 0;
    if (std::sscanf(o.origin.c_str(), "%lf,%lf", &u, &v) != 2) throw UsageError("--origin must be U,V in pixels, e.g. 412.5,300");
    trial["calibration"]["origin_px"] = {u, v};
  }
  if (!o.force_csv.empty()) trial["force"] = {{"file", absolute(o.force_csv)}};
  return trial;
}

// Every warning of every stage (analysis/quality.h), printed last so that it stays on the screen.
void PrintQuality(const Json& quality) {
  std::printf("%s\n", QualityHeadline(quality).c_str());
  for (const Json& item : quality)
    std::printf("  %-7s %-26s %s\n", item.at("severity").get<std::string>().c_str(), item.at("code").get<std::string>().c_str(),
                item.at("message").get<std::string>().c_str());
}

void PrintSummary(const Json& results, const TrialAnalysis& analysis) {
  std::printf("\nTake-off posture at the edge (%s)\n", analysis.landmark_source.c_str());
  const Json& posture = results["takeoff_posture"];
  if (posture.is_object()) {
    for (const char* key : {"epsilon", "theta", "tau", "kappa", "gamma", "alpha", "knee", "hip", "Vx", "Vy", "beta"})
      if (posture.contains(key) && posture[key].is_number()) std::printf("  %-8s %9.2f\n", key, posture[key].get<double>());
  } else {
    std::printf("  not computed: %s\n", results.value("takeoff_posture_error", std::string()).c_str());
  }
  if (results["force"].is_object()) {
    std::printf("Force plate\n");
    // Only a lab's own export is worth stating (skjump writes plain comma-separated files).
    const std::string dialect = results["force"].value("file_dialect", std::string("comma-separated"));
    if (dialect != "comma-separated") std::printf("  Force file: %s\n", dialect.c_str());
    for (const char* key : {"Fmax1", "Fmax2", "F2_F1", "Vmax", "DCG_min", "T1", "DCG_0m", "I_6_0"})
      if (results["force"].contains(key) && results["force"][key].is_number())
        std::printf("  %-8s %9.3f\n", key, results["force"][key].get<double>());
  }
  if (!results["force"].is_object()) std::printf("Force plate: %s\n", results.value("force_error", std::string("none")).c_str());
  if (!results["sync"].is_object()) std::printf("Sync check: not done: %s\n", results.value("sync_error", std::string()).c_str());
  if (results["sync"].is_object())
    std::printf("Sync check (trigger %s): video vs 0 m photocell %+.2f ms (%+.2f frames)%s\n", results["sync"]["trigger_photocell"].get<std::string>().c_str(),
                results["sync"]["offset_ms"].get<double>(), results["sync"]["offset_frames"].get<double>(), results["sync"]["flagged"].get<bool>() ? "  FLAGGED" : "  ok");
  std::printf("%s\n", KinematicsMethodText(results["kinematics"]).c_str());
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
  options.kinematics.split_at_takeoff = !o.no_split;
  options.overlay = !o.no_overlay;
  options.report = !o.no_report;
  options.overlay_slow_motion = o.slow_motion;
  if (!o.crop.empty()) {
    int w = 0, h = 0;
    if (std::sscanf(o.crop.c_str(), "%dx%d", &w, &h) != 2 || w < 16 || h < 16) throw UsageError("--crop must be WxH in pixels, e.g. 320x240");
    options.overlay_crop = cv::Size(w, h);
  }

  OutputDirectory out(o.out, o.force);  // refuses an existing folder before any work
  Trial trial;
  if (!o.trial.empty()) {
    trial = LoadTrial(o.trial);
  } else {
    const Json json = TrialFromFiles(o);
    out.Write("trial.json", DumpJson(json));
    trial = LoadTrial(out.staging() / "trial.json");
  }
  const auto start = std::chrono::steady_clock::now();
  const AnalyzeProgress progress = [&o](const std::string& stage, const std::string& message) {
    if (!o.quiet) std::cerr << "analyze: " << stage << ": " << message << "\n";
  };
  TrialAnalysis analysis = AnalyzeTrial(trial, options, progress);
  const Json results = WriteTrialOutputs(analysis, options, out.staging(), progress);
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
  std::printf("Results in %s (%.1f s): results.json, kinematics.csv, by_distance.csv%s%s%s%s\n", o.out.c_str(), seconds,
              analysis.kinematics.takeoff ? ", takeoff_posture.csv" : "", analysis.force ? ", force.json" : "", options.overlay ? ", overlay.mp4" : "",
              options.report ? ", report.html" : "");
  if (options.report) std::printf("Report: %s\n", (fs::absolute(o.out) / "report.html").lexically_normal().c_str());
  PrintQuality(results.at("quality"));
}

}  // namespace

void AddAnalyzeCommand(CLI::App& app) {
  auto* cmd = app.add_subcommand("analyze", "The whole pipeline of a trial: calibration, landmarks, kinematics, force, sync, overlay, report");
  auto o = std::make_shared<AnalyzeCommandOptions>();
  cmd->add_option("trial", o->trial, "trial.json (or give --video, --calib-image, --athlete [, --force-csv] for a new recording)");
  cmd->add_option("--out", o->out, "Results folder (created; replaced only with --force)")->required();
  cmd->add_option("--db", o->db, "Also store the results in this study database (SQLite)");
  cmd->add_option("--video", o->video, "New recording: the video");
  cmd->add_option("--calib-image", o->calib_image, "New recording: image or clip of the 2 m calibration frame");
  cmd->add_option("--force-csv", o->force_csv, "New recording: the force-plate recording (t,Fa,pc12,pc10,pc6,pc0)");
  cmd->add_option("--athlete", o->athlete, "New recording: athlete file");
  cmd->add_option("--origin", o->origin, "New recording: U,V pixel of the take-off edge in the calibration image");
  cmd->add_option("--fps", o->fps, "New recording: camera frame rate")->capture_default_str();
  cmd->add_option("--latency", o->latency, "New recording: trigger latency (s)")->capture_default_str();
  cmd->add_option("--cutoff", o->cutoff, "Low-pass cutoff of the coordinates: 'auto' (Winter's residual analysis per coordinate), "
                  "'auto-pooled', a frequency in Hz (the study: 6) or 'none'")->capture_default_str();
  cmd->add_flag("--no-split", o->no_split, "Filter across the take-off (the study's method) instead of the in-run and the flight apart");
  cmd->add_option("--slow-motion", o->slow_motion, "Overlay video played K times slower")->capture_default_str();
  cmd->add_option("--crop", o->crop, "Overlay video cropped to WxH around the athlete");
  cmd->add_flag("--no-overlay", o->no_overlay, "Skip overlay.mp4");
  cmd->add_flag("--no-report", o->no_report, "Skip report.html");
  cmd->add_flag("--json", o->json, "Print results.json instead of the summary");
  cmd->add_flag("--quiet", o->quiet, "No progress messages");
  cmd->add_flag("--force", o->force, "Replace an existing results folder");
  cmd->callback([o] { Run(*o); });
}

}  // namespace skjump::apps
