// skjump demo: a synthetic trial with known truth, then the whole analysis of it.
#include <cstdio>
#include <iostream>

#include "analysis/analyze_trial.h"
#include "apps/commands.h"
#include "core/error.h"
#include "core/output_files.h"
#include "synth/synthetic_trial.h"

namespace fs = std::filesystem;

namespace skjump::apps {

void AddDemoCommand(CLI::App& app) {
  auto* cmd = app.add_subcommand("demo", "Generate a synthetic trial (skjump synth) and analyse it (skjump analyze)");
  struct Options {
    std::string out = "demo", posture = "hip_large";
    uint64_t seed = 1;
    bool force = false;
  };
  auto o = std::make_shared<Options>();
  cmd->add_option("--out", o->out, "Demo folder: trial/ (synthetic inputs and truth) and results/")->capture_default_str();
  cmd->add_option("--posture", o->posture, "hip_large, hip_small or mh")->capture_default_str();
  cmd->add_option("--seed", o->seed, "Random seed of the synthetic trial")->capture_default_str();
  cmd->add_flag("--force", o->force, "Replace an existing demo folder");
  cmd->callback([o] {
    OutputDirectory out(o->out, o->force);
    const auto progress = [](const std::string& stage, const std::string& message) {
      std::cerr << "demo: " << stage << ": " << message << "\n";
    };
    SynthOptions synth;
    synth.seed = o->seed;
    synth.posture = o->posture;
    const fs::path trial_dir = out.staging() / "trial";
    WriteSyntheticTrial(synth, trial_dir, false, [&](const std::string& message) { progress("synth", message); });

    // The trial's paths are relative to its file, so the analysis reads the staged copy.
    const Trial trial = LoadTrial(trial_dir / "trial.json");
    AnalyzeOptions options;
    TrialAnalysis analysis = AnalyzeTrial(trial, options, progress);
    const fs::path results_dir = out.staging() / "results";
    fs::create_directories(results_dir);
    WriteTrialOutputs(analysis, options, results_dir, progress);
    out.Commit();

    const fs::path final_dir = fs::absolute(o->out).lexically_normal();
    std::printf("Synthetic trial with its truth: %s\n", (final_dir / "trial").c_str());
    std::printf("Analysis results:               %s\n", (final_dir / "results").c_str());
    if (analysis.kinematics.takeoff)
      std::printf("Compare results/takeoff_posture.csv with trial/truth/takeoff.json.\n");
    else
      std::printf("No take-off posture: %s\n", analysis.kinematics.takeoff_problem.c_str());
    std::printf("Report: %s\n", (final_dir / "results" / "report.html").c_str());
  });
}

}  // namespace skjump::apps
