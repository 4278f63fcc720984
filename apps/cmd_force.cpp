// skjump force: the force-plate and photocell analysis of one jump (docs/force_metrics.md, docs/synchronisation.md):
// photocell instants, in-run speeds, the metrics of both experiments of the study, and the
// check of the video's clock against the 0 m photocell.
#include <cmath>
#include <cstdio>
#include <iostream>
#include <memory>
#include <optional>

#include "analysis/trial_label.h"
#include "apps/commands.h"
#include "apps/option_parsing.h"
#include "core/athlete.h"
#include "core/data_path.h"
#include "core/error.h"
#include "core/export_table.h"
#include "core/inrun_profile.h"
#include "core/json_file.h"
#include "core/output_files.h"
#include "core/trial.h"
#include "sync/analog_recording.h"
#include "sync/force_analysis.h"
#include "sync/force_report.h"
#include "sync/video_sync.h"

namespace skjump::apps {
namespace {

struct ForceCommandOptions {
  std::string force_file, trial, athlete, hill, protocol = "both";
  bool json = false, force = false;
  std::string out, curve, metrics, csv_dialect = "plain", label;
  double cutoff_exp1 = 50, cutoff_exp2 = 20;
  int order = 2;
  bool dual_pass = false;
  std::string edge = "cut";
  double min_pulse = 0.002, hysteresis = 0.2;
  std::vector<std::string> columns, units, factors, crossings;
  std::optional<double> sample_rate;
  bool fill_gaps = false;
  std::optional<double> takeoff_frame, fps, latency;
  bool estimate_latency = false;
  std::string trigger;
};

std::string Fixed(double value, int decimals) {
  if (!std::isfinite(value)) return "n/a";
  char buffer[48];
  std::snprintf(buffer, sizeof buffer, "%.*f", decimals, value);
  return buffer;
}

void PrintTable(const ForceAnalysis& a, const AnalogRecording& r, const std::optional<SyncCheck>& sync, bool estimated) {
  std::printf("%s: %zu samples at %g Hz (%.3f s); mass %.2f kg (total with equipment)\n", r.source.c_str(), r.size(),
              r.sample_rate, r.t.back() - r.t.front(), a.mass);
  std::printf("file dialect: %s\n", r.dialect.Describe().c_str());
  std::printf("photocells (s, t = 0 at pc0; pc0 at %.5f s on the recorder):", a.recorder_time_of_pc0);
  for (const auto& cell : a.photocells) std::printf("  %s %s", cell.name.c_str(), Fixed(cell.t, 5).c_str());
  std::printf("\nin-run speeds (m/s):");
  for (const auto& speed : a.speeds) std::printf("  %s %s", speed.name.c_str(), Fixed(speed.v, 3).c_str());
  std::printf("\n");
  if (a.exp1) {
    const auto& e = *a.exp1;
    std::printf("experiment 1 (Fa filtered at %g Hz, 6 m to 0 m photocell)\n", e.cutoff);
    std::printf("  %-10s %10s N/kg\n", "F_mean_6_0", Fixed(e.F_mean_6_0, 3).c_str());
    std::printf("  %-10s %10s N/kg   at t = %s s\n", "Fz_peak", Fixed(e.Fz_peak, 3).c_str(), Fixed(e.Fz_peak_t, 4).c_str());
    std::printf("  %-10s %10s N s/kg\n", "I_6_0", Fixed(e.I_6_0, 3).c_str());
  }
  if (a.exp2) {
    const auto& e = *a.exp2;
    std::printf("experiment 2 (Fa filtered at %g Hz)\n", e.cutoff);
    std::printf("  %-10s %10s N/kg   at s = %s m (curve %g-%g m)\n", "Fmax1", Fixed(e.Fmax1, 3).c_str(), Fixed(e.Fmax1_s, 2).c_str(),
                e.curve_from, e.curve_to);
    std::printf("  %-10s %10s N/kg   at s = %s m (straight %g-%g m)\n", "Fmax2", Fixed(e.Fmax2, 3).c_str(),
                Fixed(e.Fmax2_s, 2).c_str(), e.straight_from, e.straight_to);
    std::printf("  %-10s %10s\n", "F2_F1", Fixed(e.F2_F1, 3).c_str());
    std::printf("  %-10s %10s m/s    at t = %s s\n", "Vmax", Fixed(e.Vmax, 3).c_str(), Fixed(e.Vmax_t, 4).c_str());
    std::printf("  %-10s %10s m\n", "DCG_min", Fixed(e.DCG_min, 4).c_str());
    std::printf("  %-10s %10s s\n", "T1", Fixed(e.T1, 4).c_str());
    std::printf("  %-10s %10s m\n", "DCG_0m", Fixed(e.DCG_0m, 4).c_str());
    std::printf("  %-10s %10s m\n", "Ts_s", Fixed(e.Ts_s, 3).c_str());
    std::printf("  %-10s %10s s\n", "Ts_t", Fixed(e.Ts_t, 4).c_str());
    std::printf("  take-off time: 0 %% at %s s, 100 %% at %s s; centrifugal reference v^2/r = %s N/kg\n",
                Fixed(e.takeoff_start_t, 4).c_str(), Fixed(e.takeoff_end_t, 4).c_str(), Fixed(e.centrifugal_reference, 2).c_str());
  }
  if (sync) {
    const auto& s = *sync;
    std::printf("sync check (trigger at %s s, latency %s ms, %g fps):\n", Fixed(s.clock.trigger_time, 5).c_str(),
                Fixed(s.clock.latency * 1e3, 2).c_str(), s.clock.fps);
    for (const auto& c : s.crossings)
      std::printf("  %s: video frame %s is at %s s, the photocell at %s s: %+.2f ms (%+.2f frames)%s\n", c.crossing.photocell.c_str(),
                  Fixed(c.crossing.video_frame, 2).c_str(), Fixed(c.video_time, 5).c_str(), Fixed(c.crossing.photocell_time, 5).c_str(),
                  c.disagreement_ms, c.disagreement_frames,
                  std::abs(c.disagreement_frames) > s.tolerance_frames ? "  FLAGGED: more than one frame" : "");
    if (estimated)
      std::printf("  latency estimate: %.2f ms (+- %.2f ms over the crossings)\n", s.latency_estimate * 1e3,
                  s.latency_estimate_spread * 1e3);
  }
}

void Run(const ForceCommandOptions& o) {
  std::optional<Trial> trial;
  if (!o.trial.empty()) trial = LoadTrial(o.trial);
  if (trial && !o.athlete.empty()) throw UsageError("give either --trial or --athlete, not both");
  if (!trial && o.athlete.empty()) throw UsageError("the athlete's mass is needed: give --trial TRIAL.json or --athlete ATHLETE.json");

  // Inputs.
  AnalogImport import;
  std::string force_file = o.force_file;
  if (trial) {
    import = ImportSettingsOf(*trial);
    if (force_file.empty()) {
      if (!trial->force) throw UsageError(o.trial + " names no force file: give FORCE.csv");
      force_file = trial->force->file.string();
    }
  } else {
    import.settings_source = "command line";
  }
  if (force_file.empty()) throw UsageError("give the force recording FORCE.csv (or a trial that names one)");
  for (const auto& text : o.columns) {
    const auto [name, column] = SplitAssignment(text, "--column");
    import.columns[name] = column;
  }
  for (const auto& text : o.units) {
    const auto [name, unit] = SplitAssignment(text, "--unit");
    import.units[name] = unit;
  }
  for (const auto& text : o.factors) {
    const auto [name, value] = SplitAssignment(text, "--factor");
    import.factors[name] = ParseNumber(value, "--factor");
  }
  if (o.sample_rate && !(*o.sample_rate > 0)) throw UsageError("--sample-rate must be positive");
  if (o.fps && !(*o.fps > 0)) throw UsageError("--fps must be positive");
  if (!o.takeoff_frame && (!o.trigger.empty() || !o.crossings.empty()))
    throw UsageError("--trigger and --video-crossing need --video-takeoff-frame (the video clock they check)");
  if (o.sample_rate) import.declared_rate = *o.sample_rate;
  if (!o.columns.empty() || !o.units.empty() || !o.factors.empty() || o.sample_rate)
    import.settings_source = trial ? import.settings_source + " and the command line" : "command line";
  import.fill_gaps = o.fill_gaps;

  const Athlete athlete = trial ? trial->athlete : LoadAthlete(o.athlete);
  std::filesystem::path hill_path;
  if (!o.hill.empty()) hill_path = ResolveDataFile(o.hill, "hills");
  else if (trial) hill_path = trial->hill;
  else hill_path = ResolveDataFile("hakuba_k90_takeoff", "hills");
  const InrunProfile profile = InrunProfile::Load(hill_path);

  ForceOptions options;
  options.protocol = ParseForceProtocol(o.protocol);
  options.cutoff_exp1 = o.cutoff_exp1;
  options.cutoff_exp2 = o.cutoff_exp2;
  options.filter_order = o.order;
  options.dual_pass_correction = o.dual_pass;
  options.photocells.edge = ParsePhotocellEdge(o.edge);
  options.photocells.min_pulse_width = o.min_pulse;
  options.photocells.hysteresis = o.hysteresis;
  if (o.order < 1 || o.order > 8) throw UsageError("--order must be between 1 and 8");
  if (!(o.hysteresis > 0 && o.hysteresis < 0.5)) throw UsageError("--hysteresis must be between 0 and 0.5 (a fraction of the swing)");
  if (!(o.min_pulse >= 0 && o.min_pulse < 0.5)) throw UsageError("--min-pulse must be between 0 and 0.5 s");
  if (o.estimate_latency && !o.takeoff_frame) throw UsageError("--estimate-latency needs --video-takeoff-frame");

  // The analysis.
  const AnalogRecording recording = ReadAnalogRecording(force_file, import);
  const ForceAnalysis analysis = AnalyzeForce(recording, athlete, profile, options);
  Json json = ForceAnalysisToJson(analysis, recording, options);
  json["athlete"] = athlete.name;
  json["hill"] = profile.name();

  std::optional<SyncCheck> sync;
  if (o.takeoff_frame) {
    const double fps = o.fps ? *o.fps : (trial ? trial->fps : 240.0);
    const double latency = o.latency ? *o.latency : (trial ? trial->trigger_latency : 0.0);
    if (!(fps > 0)) throw UsageError("--fps must be positive");
    // The trigger cell: --trigger, else trial.json's force.trigger_photocell, else the hill's.
    const std::string trigger = !o.trigger.empty() ? o.trigger
                                : trial            ? TriggerPhotocellName(*trial, profile)
                                                   : PhotocellName(profile.trigger_photocell());
    const double trigger_time = analysis.PhotocellTimeOf(trigger);
    if (std::isnan(trigger_time))
      throw InputError(recording.source, "header", "has no trigger photocell '" + trigger + "' for the video clock",
                       "add its column, or name the trigger cell with --trigger pc<s>");
    std::vector<VideoCrossing> crossings = {{"pc0", 0.0, *o.takeoff_frame}};
    for (const auto& text : o.crossings) {
      const auto [name, frame] = SplitAssignment(text, "--video-crossing");
      const double t = analysis.PhotocellTimeOf(name);
      if (std::isnan(t)) throw UsageError("--video-crossing: no photocell '" + name + "' in the recording");
      crossings.push_back({name, t, ParseNumber(frame, "--video-crossing")});
    }
    sync = CheckSync(VideoClock{trigger_time, latency, fps}, crossings);
    json["sync"] = SyncCheckToJson(*sync, o.estimate_latency);
  }

  // Outputs: checked together first, so an error leaves nothing written.
  CheckOutputs({o.out, o.curve, o.metrics}, o.force);
  const CsvStyle style = ParseCsvStyle(o.csv_dialect);
  const std::string label =
      trial ? TrialLabel(*trial, o.label) : o.label.empty() ? std::filesystem::path(force_file).stem().string() : o.label;
  const std::string json_text = DumpJson(json);
  OutputFiles outputs(o.force);
  if (!o.out.empty()) outputs.Add(o.out, json_text);
  if (!o.curve.empty()) outputs.Add(o.curve, ConvertCsvText(ForceCurveCsv(analysis), style));
  if (!o.metrics.empty()) outputs.Add(o.metrics, ExportCsvText(ForceMetricsTable(analysis, label), style));
  outputs.Commit();

  for (const auto& warning : analysis.warnings) std::cerr << "skjump: warning: " << warning << "\n";
  if (sync && sync->flagged)
    std::cerr << "skjump: warning: the video clock disagrees with the 0 m photocell by " << Fixed(sync->disagreement_ms, 2)
              << " ms (" << Fixed(sync->disagreement_frames, 2) << " frames); check the trigger latency"
              << (o.estimate_latency ? "" : " (--estimate-latency)") << "\n";
  if (o.json) {
    std::cout << json_text;
  } else {
    PrintTable(analysis, recording, sync, o.estimate_latency);
    if (!o.out.empty()) std::printf("wrote %s\n", o.out.c_str());
    if (!o.curve.empty()) std::printf("wrote %s\n", o.curve.c_str());
  }
}

}  // namespace

void AddForceCommand(CLI::App& app) {
  auto* cmd = app.add_subcommand("force", "Force plate and photocells: in-run speeds, the study's force metrics, video sync check");
  auto o = std::make_shared<ForceCommandOptions>();
  cmd->add_option("force_csv", o->force_file, "The recording (t,Fa,pc12,pc10,pc6,pc0; s, N, V); default: the trial's force file");
  cmd->add_option("--trial", o->trial, "trial.json: athlete, hill, fps, latency and the force file's columns, units, factors, rate");
  cmd->add_option("--athlete", o->athlete, "Athlete file (total_mass with equipment normalises the forces), instead of --trial");
  cmd->add_option("--hill", o->hill, "In-run geometry (name in data/hills or a file); default the trial's, else hakuba_k90_takeoff");
  cmd->add_option("--protocol", o->protocol, "exp1 (6-0 m window, 50 Hz), exp2 (take-off study, 20 Hz) or both")->capture_default_str();
  cmd->add_flag("--json", o->json, "Print the results as one JSON document (the metrics' names as keys)");
  cmd->add_option("--out", o->out, "Write force.json here");
  cmd->add_option("--curve", o->curve, "Write the per-sample force_curve.csv here");
  cmd->add_option("--metrics", o->metrics, "Write force_metrics.csv here (one row: the trial's label and the metrics, units row)");
  cmd->add_option("--label", o->label, "Trial name in the --metrics row (default: the trial file's name and recording time, else the force file's name)");
  cmd->add_option("--csv-dialect", o->csv_dialect,
                  "CSV files written: plain (comma, decimal point) or excel-de (semicolon, decimal comma, CRLF, UTF-8 BOM)")
      ->capture_default_str();
  cmd->add_flag("--force", o->force, "Overwrite existing outputs");
  cmd->add_option("--cutoff-exp1", o->cutoff_exp1, "Low-pass cutoff for experiment 1 (Hz)")->capture_default_str();
  cmd->add_option("--cutoff-exp2", o->cutoff_exp2, "Low-pass cutoff for experiment 2 (Hz)")->capture_default_str();
  cmd->add_option("--order", o->order, "Butterworth order of each pass")->capture_default_str();
  cmd->add_flag("--dual-pass-correction", o->dual_pass, "Raise the per-pass cutoff so the two-pass -3 dB point is the cutoff");
  cmd->add_option("--edge", o->edge, "Photocell event: cut (beam interrupted), release, falling or rising")->capture_default_str();
  cmd->add_option("--min-pulse", o->min_pulse, "Photocell pulses and bounces shorter than this are ignored (s)")->capture_default_str();
  cmd->add_option("--hysteresis", o->hysteresis, "Photocell thresholds at 50 % +- this fraction of the swing")->capture_default_str();
  cmd->add_option("--column", o->columns, "Map a channel to a file column, NAME=COLUMN (e.g. Fa=Fz_sum); repeatable");
  cmd->add_option("--unit", o->units, "Unit of a channel's column, NAME=UNIT (Fa: N, kN, V, mV; pc: V, mV; t: s, ms)");
  cmd->add_option("--factor", o->factors, "Calibration factor, NAME=VALUE (N per V for a force in volts)");
  cmd->add_option("--sample-rate", o->sample_rate, "Declared rate (Hz): checked against t, or the time axis without a t column");
  cmd->add_flag("--fill-gaps", o->fill_gaps, "Interpolate across missing samples instead of refusing the file");
  cmd->add_option("--video-takeoff-frame", o->takeoff_frame, "Fractional video frame where the ankle's X = 0: checks the sync");
  cmd->add_option("--fps", o->fps, "Video frame rate (default: the trial's, else 240)");
  cmd->add_option("--latency", o->latency, "Trigger latency from the trigger photocell to video frame 0 (s; default the trial's, else 0)");
  cmd->add_flag("--estimate-latency", o->estimate_latency, "Estimate the latency from the take-off frame and the 0 m photocell");
  cmd->add_option("--trigger", o->trigger, "The photocell that triggers the camera, e.g. pc12 (default: the trial's force.trigger_photocell, else the hill file's)");
  cmd->add_option("--video-crossing", o->crossings, "More sync events, PHOTOCELL=FRAME: the frame where the ankle passes that cell");
  cmd->callback([o] { Run(*o); });
}

}  // namespace skjump::apps
