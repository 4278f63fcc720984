// skjump overlay: the annotated video of a trial alone. The analysis it needs is rerun, or, with
// --results DIR, rebuilt from an analysis folder (its landmarks as they are: no tracking again).
#include <cmath>
#include <cstdio>
#include <iostream>

#include "analysis/analyze_trial.h"
#include "analysis/overlay_video.h"
#include "apps/commands.h"
#include "core/error.h"
#include "core/output_files.h"

namespace fs = std::filesystem;

namespace skjump::apps {

void AddOverlayCommand(CLI::App& app) {
  auto* cmd = app.add_subcommand("overlay", "Write the annotated video of a trial (stick figure, angles, CoG, force inset)");
  struct Options {
    std::string trial, out, crop, results, layout;
    int slow_motion = 1;
    bool force = false, allow_gaps = false;
    double contrast = 1, brightness = 0;
  };
  auto o = std::make_shared<Options>();
  cmd->add_option("trial", o->trial, "trial.json (with --results: default DIR/trial.json or the trial named in DIR/results.json)");
  cmd->add_option("--results", o->results, "Reuse the landmarks, calibration and kinematics of this analysis folder (skjump analyze --out DIR)");
  cmd->add_option("--out", o->out, "Output video (H.264 .mp4)")->required();
  cmd->add_option("--slow-motion", o->slow_motion, "Played K times slower (every frame kept)")->capture_default_str();
  cmd->add_option("--crop", o->crop, "Crop to WxH pixels around the athlete");
  cmd->add_option("--layout", o->layout, "Also write the layout record: every frame's text boxes and strings (JSON)");
  cmd->add_flag("--force", o->force, "Replace an existing output");
  cmd->add_flag("--allow-gaps", o->allow_gaps, "An image-sequence video with missing numbers: repeat the image before each gap");
  cmd->add_option("--contrast", o->contrast, "Display contrast of the video under the drawing (gain about mid grey, 1 = as read)")
      ->capture_default_str();
  cmd->add_option("--brightness", o->brightness, "Display brightness (grey levels added, -255 to 255)")->capture_default_str();
  cmd->callback([o] {
    if (o->slow_motion < 1) throw UsageError("--slow-motion must be 1 or more");
    OverlayVideoOptions overlay;
    overlay.slow_motion = o->slow_motion;
    if (!(o->contrast > 0 && o->contrast <= 20)) throw UsageError("--contrast must be between 0 and 20 (1 = unchanged)");
    if (std::abs(o->brightness) > 255) throw UsageError("--brightness must be between -255 and 255 grey levels");
    overlay.contrast = o->contrast, overlay.brightness = o->brightness;
    overlay.source.allow_gaps = o->allow_gaps;
    if (!o->crop.empty()) {
      int w = 0, h = 0;
      if (std::sscanf(o->crop.c_str(), "%dx%d", &w, &h) != 2 || w < 16 || h < 16) throw UsageError("--crop must be WxH, e.g. 320x240");
      overlay.crop = cv::Size(w, h);
    }
    CheckWritable(o->out, o->force);
    if (!o->layout.empty()) CheckWritable(o->layout, o->force);
    overlay.layout_file = o->layout;
    if (o->trial.empty() && o->results.empty()) throw UsageError("give the trial (TRIAL.json) or an analysis folder (--results DIR)");
    const Trial trial = LoadTrial(o->trial.empty() ? TrialOfResults(o->results) : fs::path(o->trial));
    AnalyzeOptions analyze;
    analyze.video.allow_gaps = o->allow_gaps;
    const AnalyzeProgress progress = [](const std::string& stage, const std::string& message) {
      std::cerr << "overlay: " << stage << ": " << message << "\n";
    };
    const TrialAnalysis analysis =
        o->results.empty() ? AnalyzeTrial(trial, analyze, progress) : AnalysisFromResults(trial, o->results, progress);
    overlay.title = trial.athlete.name;
    // Encode next to the output, then move it into place: no half-written video on failure.
    StagedFile video(o->out, o->force);
    const int frames = WriteOverlayVideo(*trial.video, analysis.trial.fps, analysis.pixels, analysis.kinematics,
                                         analysis.calibration.calibration, analysis.force, overlay, video.temporary());
    video.Commit();
    std::printf("wrote %s (%d frames)\n", o->out.c_str(), frames);
  });
}

}  // namespace skjump::apps
