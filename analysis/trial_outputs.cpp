// WriteTrialOutputs: every file of docs/file_formats.md for one analysed trial.
#include <algorithm>
#include <cmath>

#include <opencv2/imgcodecs.hpp>

#include "analysis/uncertainty_output.h"
#include "analysis/analyze_trial.h"
#include "analysis/overlay_video.h"
#include "analysis/report_html.h"
#include "analysis/trial_label.h"
#include "analysis/calibration_error.h"
#include "calib/debug_image.h"
#include "core/export_table.h"
#include "core/output_files.h"
#include "kinematics/kinematics_output.h"
#include "sync/force_report.h"
#include "vision/landmark_file.h"

namespace fs = std::filesystem;

namespace skjump {
namespace {

Json NumberOrNull(double value) { return std::isfinite(value) ? Json(value) : Json(nullptr); }

// Per-frame and per-sample series of the report's plots.
Json ReportSeries(const TrialAnalysis& analysis) {
  const KinematicsTable& table = analysis.kinematics.frames;
  Json frames = Json::array();
  const char* fields[] = {"hip", "knee", "epsilon", "theta", "alpha", "gamma", "tau", "kappa", "Vx", "Vy", "beta"};
  double cgy_takeoff = NAN;
  if (analysis.kinematics.takeoff && analysis.kinematics.takeoff->values.count("CGy"))
    cgy_takeoff = analysis.kinematics.takeoff->values.at("CGy");
  for (size_t i = 0; i < table.rows(); ++i) {
    Json row = {{"t", table.t[i]}};
    if (table.Has("ankle_x")) row["distance"] = NumberOrNull(table.Column("ankle_x")[i]);
    for (const char* field : fields)
      if (table.Has(field)) row[field] = NumberOrNull(table.Column(field)[i]);
    if (table.Has("CGy")) row["DCGy"] = NumberOrNull(table.Column("CGy")[i] - cgy_takeoff);
    frames.push_back(row);
  }
  Json series = {{"frames", frames}};
  if (analysis.force) {
    const ForceCurve& curve = analysis.force->curve;
    Json force = Json::array();
    for (size_t i = 0; i < curve.t.size(); i += 4)
      force.push_back({{"t", curve.t[i]}, {"F", NumberOrNull(curve.Fa_filtered[i] / analysis.force->mass)},
                       {"v", NumberOrNull(curve.v[i])}, {"DCG", NumberOrNull(curve.DCG[i])}});
    series["force_curve"] = force;
    Json cells = Json::array();
    for (const auto& cell : analysis.force->photocells) cells.push_back({{"name", cell.name}, {"t", cell.t}});
    series["photocells"] = cells;
  }
  // Stick figures at every metre of the early flight (Fig. 21).
  Json sticks = Json::array();
  const std::pair<const char*, const char*> segments[] = {{"ski_tail", "ski_tip"}, {"ankle", "toe"}, {"ankle", "knee"},
                                                          {"knee", "hip"}, {"hip", "shoulder"}};
  const char* names[] = {"skis", "foot", "shank", "thigh", "trunk"};
  for (const DistanceSample& row : analysis.kinematics.by_distance) {
    if (!row.sample) continue;
    const auto& v = row.sample->values;
    for (size_t s = 0; s < 5; ++s) {
      const std::string a = segments[s].first, b = segments[s].second;
      if (!v.count(a + "_x") || !v.count(b + "_x")) continue;
      sticks.push_back({{"distance", row.distance}, {"segment", names[s]}, {"x", v.at(a + "_x")}, {"y", v.at(a + "_y")},
                        {"x2", v.at(b + "_x")}, {"y2", v.at(b + "_y")}});
    }
  }
  series["sticks"] = sticks;
  return series;
}

}  // namespace

Json WriteTrialOutputs(TrialAnalysis& analysis, const AnalyzeOptions& options, const fs::path& dir, const AnalyzeProgress& progress) {
  const KinematicsResult& k = analysis.kinematics;
  auto write = [&dir](const std::string& name, const std::string& text) { WriteFileAtomically(dir / name, text, true); };
  const CsvStyle style = options.csv_style;
  const std::string label = TrialLabel(analysis.trial, options.label);
  write("kinematics.csv", KinematicsCsvText(k, style));
  std::vector<ExportTable> sheets;
  const UncertaintyResult* intervals = analysis.uncertainty ? &*analysis.uncertainty : nullptr;  // _lo, _hi, _se columns
  if (k.takeoff) {
    sheets.push_back(TakeoffPostureTable(k, label));
    AddIntervalColumns(sheets.back(), intervals, "takeoff_posture");
  }
  sheets.push_back(ByDistanceTable(k, label));
  AddIntervalColumns(sheets.back(), intervals, "by_distance");
  write("by_distance.csv", ExportCsvText(sheets.back(), style));
  write("kinematics.json", DumpJson(KinematicsJson(k)));
  if (k.takeoff) write("takeoff_posture.csv", ExportCsvText(sheets.front(), style));
  write("landmarks.csv", ConvertCsvText(LandmarkFileText(analysis.pixels, &analysis.calibration.calibration), style));
  write("calib.json", DumpJson(analysis.calibration.ToJson()));
  if (analysis.force) {
    Json force = ForceAnalysisToJson(*analysis.force, *analysis.recording, analysis.force_options);
    if (analysis.sync) force["sync"] = SyncCheckToJson(*analysis.sync, false);
    write("force.json", DumpJson(force));
    write("force_curve.csv", ConvertCsvText(ForceCurveCsv(*analysis.force), style));
    sheets.push_back(ForceMetricsTable(*analysis.force, label));
    write("force_metrics.csv", ExportCsvText(sheets.back(), style));
  }
  WriteXlsxWorkbook(sheets, dir / "trial.xlsx");  // dir is the staging folder: committed with the rest
  std::string overlay_base64;
  int overlay_frames = 0;
  if (options.overlay) {
    StageTimer timer(analysis.times, "overlay");
    if (progress) progress("overlay", "drawing and encoding overlay.mp4");
    OverlayVideoOptions overlay;
    overlay.slow_motion = options.overlay_slow_motion;
    overlay.crop = options.overlay_crop;
    overlay.title = analysis.trial.athlete.name + "   " + label;
    overlay.layout_file = dir / "overlay_layout.json";
    overlay.source = options.video;
    overlay_frames = WriteOverlayVideo(*analysis.trial.video, analysis.trial.fps, analysis.pixels, k, analysis.calibration.calibration,
                                       analysis.force, overlay, dir / "overlay.mp4");
  }
  if (options.overlay && options.report) overlay_base64 = Base64OfFile(dir / "overlay.mp4");
  // The calibration image with the origin and axes drawn, so that a wrong origin shows.
  std::string calibration_base64;
  if (!analysis.calibration.image.empty()) {
    std::vector<uchar> png;
    cv::imencode(".png", DrawCalibrationDebugImage(analysis.calibration.image, analysis.calibration), png);
    write("calibration.png", std::string(png.begin(), png.end()));
    if (options.report) calibration_base64 = Base64OfFile(dir / "calibration.png");
  }
  // The predicted calibration error with the athlete's path (calib/error_map.h).
  std::string error_base64;
  if (const auto error = CalibrationErrorOf(analysis)) {
    write("calib_error.png", CalibrationErrorPng(analysis, *error));
    if (options.report) error_base64 = Base64OfFile(dir / "calib_error.png");
  }
  // The checksums in the results read every input once: build the document once, then add the
  // report's own stage time.
  Json results = ResultsDocument(analysis);
  results["trial"]["label"] = label;  // the export rows' name of this jump; compare labels jumps by it
  // The plots' series, also for `skjump compare` (with overlay.mp4's frames on the trial clock).
  Json series = ReportSeries(analysis);
  if (overlay_frames > 0)
    series["video"] = {{"file", "overlay.mp4"}, {"frame0_time", analysis.frame0_time}, {"fps", analysis.trial.fps},
                       {"playback_fps", analysis.trial.fps / std::max(1, options.overlay_slow_motion)}, {"frames", overlay_frames}};
  write("plot_data.json", DumpJson(series));
  if (options.report) {
    {
      StageTimer timer(analysis.times, "report");
      if (progress) progress("report", "writing report.html");
      write("report.html", RenderTrialReport({results, series, overlay_base64, calibration_base64, error_base64}));
    }
    results["stage_seconds"]["report"] = analysis.times.back().seconds;
    results["stage_cpu_seconds"]["report"] = analysis.times.back().cpu_seconds;
  }
  write("results.json", DumpJson(results));
  return results;
}

}  // namespace skjump
