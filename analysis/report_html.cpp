#include "analysis/report_html.h"

#include <cmath>
#include <set>
#include <sstream>

#include "analysis/quality.h"
#include "analysis/report_parts.h"
#include "analysis/uncertainty_output.h"
#include "core/html_escape.h"
#include "core/quantities.h"
#include "core/string_printf.h"

namespace skjump {
namespace {

const std::vector<std::string> kPostureKeys = {"epsilon", "theta", "tau", "kappa", "gamma", "alpha", "beta", "knee", "hip",
                                               "sigma", "thigh", "shank", "foot", "kappa_dot", "tau_dot", "CGx", "CGy", "Vx", "Vy", "V"};
const std::vector<std::string> kDistanceKeys = {"epsilon", "theta", "alpha", "gamma", "tau", "kappa", "beta", "Vx", "Vy", "dVx", "dVy",
                                                "DCGy", "kappa_dot", "tau_dot"};
const std::vector<std::string> kForceKeys = {"Fmax1", "Fmax2", "F2_F1", "Vmax", "DCG_min", "T1", "DCG_0m", "Ts_s", "Ts_t",
                                             "F_mean_6_0", "Fz_peak", "I_6_0"};
const std::vector<std::string> kFrameKeys = {"hip", "knee", "epsilon", "theta", "alpha", "gamma", "tau", "kappa", "Vx", "Vy", "beta", "DCGy"};
const std::vector<std::string> kForceCurveKeys = {"F", "v", "DCG"};

// A two-column table of `object`'s keys (`prefix` qualifies keys that mean two things).
std::string ValueTable(const Json& object, const std::vector<std::string>& keys, std::set<std::string>& used,
                       const std::string& prefix = "") {
  std::vector<std::string> qualified;
  for (const std::string& key : keys) qualified.push_back(prefix + key);
  const QuantityColumn value{"value", [&object, &prefix](const std::string& key) {
                               return QuantityCell(object, key.substr(prefix.size()), key);
                             }};
  return QuantityTable(qualified, {value}, "", &used);
}

// The columns of the take-off posture table, one row per quantity (analysis/report_parts.h).
// Another column (a 95 % interval of each value) is one more QuantityColumn here.
std::vector<QuantityColumn> PostureColumns(const Json& posture) {
  return {{"at the take-off", [&posture](const std::string& key) { return QuantityCell(posture, key); }}};
}

// The by-distance values: one row per quantity, one column per distance past the edge.
std::string ByDistanceTable(const Json& rows, std::set<std::string>& used) {
  if (!rows.is_array() || rows.empty()) return "<p>No by-distance values (the ankle did not pass the marks).</p>";
  std::vector<QuantityColumn> columns;
  for (const Json& row : rows)
    columns.push_back({EscapeHtml(FormatQuantity("distance", row.value("distance", NAN))) + " m",
                       [&row](const std::string& key) { return QuantityCell(row, key); }});
  used.insert("distance");
  return QuantityTable(kDistanceKeys, columns, "by-distance", &used);
}

Json StickChart() {
  return {{"$schema", "https://vega.github.io/schema/vega-lite/v6.json"},
          {"title", "Stick figures each time the ankle passes 0, 1, ... 5 m (Fig. 21)"},
          {"width", 860},
          {"height", 200},
          {"data", {{"name", "sticks"}}},
          {"mark", {{"type", "rule"}, {"strokeWidth", 2}}},
          {"encoding",
           {{"x", {{"field", "x"}, {"type", "quantitative"}, {"title", "forward from the edge X (m)"}, {"scale", {{"zero", false}}}}},
            {"y", {{"field", "y"}, {"type", "quantitative"}, {"title", "height above the edge Y (m)"}, {"scale", {{"zero", false}}}}},
            {"x2", {{"field", "x2"}}},
            {"y2", {{"field", "y2"}}},
            {"color", {{"field", "segment"}, {"type", "nominal"}, {"title", nullptr}}},
            {"detail", {{"field", "distance"}}}}}};
}

// The quality section (analysis/quality.h) at the top of the page: one item per warning or note,
// each with its code, so that a reader (or a test) finds every warning of every stage in one place.
std::string QualityBox(const Json& quality) {
  std::string html = "<div id=\"quality\" class=\"quality\"><h2>" + EscapeHtml(QualityHeadline(quality)) + "</h2>";
  if (!quality.is_array() || quality.empty()) return html + "<p class=\"ok\">Every stage ran without a warning.</p></div>\n";
  html += "<ul>";
  for (const Json& item : quality) {
    const std::string severity = item.value("severity", "warning");
    html += "<li class=\"" + std::string(severity == "note" ? "q-note" : "q-warning") + "\" data-code=\"" +
            EscapeHtml(item.value("code", "")) + "\"><span class=\"q-code\">" + EscapeHtml(item.value("stage", "")) + " &middot; " +
            EscapeHtml(item.value("code", "")) + "</span> " + EscapeHtml(item.value("message", "")) + "</li>";
  }
  return html + "</ul></div>\n";
}

}  // namespace

std::string KinematicsMethodText(const Json& kinematics, std::string (*quote)(const std::string&)) {
  if (!kinematics.is_object()) return "";
  auto quoted = [quote](const std::string& text) { return quote ? quote(text) : text; };
  const Json& filter = kinematics.at("filter");
  std::string text = "Filter: Butterworth forward and backward, ";
  text += filter.contains("median_cutoff") ? StringPrintf("cutoff per coordinate by Winter's residual analysis (median %.1f Hz)",
                                                          filter.at("median_cutoff").get<double>())
          : filter.contains("cutoff")      ? StringPrintf("%.1f Hz", filter.at("cutoff").get<double>())
                                           : std::string("none");
  if (filter.value("split_at_takeoff_frame", Json()).is_number())
    text += StringPrintf("; the in-run and the flight filtered apart from frame %d", filter.at("split_at_takeoff_frame").get<int>());
  text += ".";
  if (const Json& completed = kinematics.at("completed"); completed.is_object())
    for (const auto& [name, c] : completed.items())
      if (c.value("frames", 0) > 0)
        text += StringPrintf(" %s completed in %d frames (%d-%d) from the %s.", quoted(name).c_str(), c.at("frames").get<int>(),
                             c.at("first").get<int>(), c.at("last").get<int>(),
                             quoted(c.at("method").get<std::string>()).c_str());
  return text;
}

const std::vector<std::string>& ReportPostureKeys() { return kPostureKeys; }

double ReportTimeZero(const Json& results) {
  const Json posture = results.value("takeoff_posture", Json());
  if (posture.is_object() && posture.value("t", Json()).is_number()) return posture.at("t").get<double>();
  return 0;
}

std::optional<VideoTimeline> ReportVideoTimeline(const Json& series, double t_zero) {
  const Json video = series.value("video", Json());
  if (!video.is_object()) return std::nullopt;
  VideoTimeline timeline{video.value("frame0_time", 0.0) - t_zero, video.value("fps", 0.0), video.value("playback_fps", 0.0),
                         video.value("frames", 0)};
  if (timeline.frames < 1 || !(timeline.fps > 0) || !(timeline.playback_fps > 0)) return std::nullopt;
  return timeline;
}

namespace {

// The time charts of one trial: kinematics per frame, the force plate per sample.
void AddTrialCharts(ReportPage& page, const Json& frames, const Json& force, const Json& marks) {
  const std::pair<double, double> range = TimeRange(frames);  // not a structured binding: captured below (clang 14)
  auto chart = [&](const std::string& title, std::vector<std::string> keys, const std::string& y_title) {
    return TimeChartSpec({title, "frames", std::move(keys), y_title, range.first, range.second}, marks);
  };
  page.AddTimeChart("plot-joint-angles", chart("Hip and knee joint angles (Fig. 15d)", {"hip", "knee"}, "angle (deg)"));
  page.AddTimeChart("plot-posture", chart("Posture angles (Figs. 18-19)", {"epsilon", "theta", "alpha", "gamma", "tau", "kappa"}, "angle (deg)"));
  page.AddTimeChart("plot-vx", chart("Horizontal CoG velocity (Fig. 22)", {"Vx"}, ""));
  page.AddTimeChart("plot-vy", chart("Vertical CoG velocity (Fig. 22)", {"Vy"}, ""));
  page.AddTimeChart("plot-beta", chart("Flight-path angle (Fig. 23)", {"beta"}, ""));
  page.AddTimeChart("plot-dcgy", chart("CoG drop since the take-off (Fig. 24)", {"DCGy"}, ""));
  if (force.empty()) return;
  const auto [f0, f1] = TimeRange(force);
  page.AddTimeChart("plot-force", TimeChartSpec({"Force on the plate (Figs. 8, 15)", "force", {"F"}, "", f0, f1}, marks));
  page.AddTimeChart("plot-cog-normal-v", TimeChartSpec({"CoG velocity normal to the in-run (Fig. 15)", "force", {"v"}, "", f0, f1}, marks));
  page.AddTimeChart("plot-cog-normal-d", TimeChartSpec({"CoG displacement normal to the in-run (Fig. 15)", "force", {"DCG"}, "", f0, f1}, marks));
}

std::string SyncSection(const Json& results, std::set<std::string>& used) {
  std::ostringstream html;
  if (results.contains("calibration") && results.at("calibration").is_object())
    html << ValueTable(results.at("calibration"), {"points", "rms_px", "max_px", "rms_mm", "max_mm"}, used);
  if (results.contains("sync") && results.at("sync").is_object()) {
    const Json& sync = results.at("sync");
    const bool flagged = sync.value("flagged", false);
    html << ValueTable(sync, {"offset_ms", "offset_frames"}, used) << "<p class=\"" << (flagged ? "flag" : "ok") << "\">"
         << (flagged ? "Video and force clocks disagree by more than one frame: check the trigger latency."
                     : "Video and force clocks agree within one frame.")
         << "</p>";
  } else if (results.value("video_only", false)) {
    html << "<p class=\"note\">No force recording (video only): times are on the video's clock.</p>";
  } else {
    html << "<p class=\"flag\">Sync not checked: " << EscapeHtml(results.value("sync_error", std::string("no video take-off instant")))
         << "</p>";
  }
  return html.str();
}

std::string CalibrationFigures(const TrialReportInput& input) {
  std::ostringstream html;
  if (!input.calibration_image_base64.empty())
    html << "<figure id=\"calibration-image\"><img alt=\"calibration image with the world origin and axes\" width=\"640\" "
            "src=\"data:image/png;base64,"
         << input.calibration_image_base64
         << "\"><figcaption>Calibration: origin and axes. The ring marks the world origin (the take-off edge), X (red) "
            "and Y (blue) are 1 m long; grey lines are the 1 m grid, green the frame's tags.</figcaption></figure>\n";
  if (!input.calibration_error_base64.empty())
    html << "<figure id=\"calibration-error\"><img alt=\"predicted calibration error over the picture\" width=\"640\" "
            "src=\"data:image/png;base64,"
         << input.calibration_error_base64
         << "\"><figcaption>Calibration: the predicted 1-sigma world position error over the picture (contours in mm), "
            "with the tracked hip and ankle paths and the error at X = -5, 0 and +5 m.</figcaption></figure>\n";
  return html.str();
}

}  // namespace

std::string RenderTrialReport(const TrialReportInput& input) {
  const Json& results = input.results;
  const Json trial = results.value("trial", Json::object());
  const Json athlete = trial.value("athlete", Json::object());
  const std::string athlete_name = athlete.value("name", "unnamed");
  const double t_zero = ReportTimeZero(results);
  std::set<std::string> used = {"time"};

  ReportPage page("skjump report: " + athlete_name, "Take-off report: " + athlete_name);
  const Json frames = ShownRows(input.series.value("frames", Json::array()), t_zero, kFrameKeys);
  const Json force = ShownRows(input.series.value("force_curve", Json::array()), t_zero, kForceCurveKeys);
  page.AddDataset("frames", frames);
  page.AddDataset("force", force);
  page.AddDataset("sticks", input.series.value("sticks", Json::array()));

  std::ostringstream html;
  html << "<p class=\"note\">skjump " << EscapeHtml(results.value("software_version", "")) << " &middot; trial "
       << EscapeHtml(trial.value("file", "")) << "</p>\n";
  html << QualityBox(results.value("quality", Json::array()));
  html << "<h2>Athlete and trial</h2>\n" << ValueTable(athlete, {"height", "body_mass", "total_mass"}, used)
       << ValueTable(trial, {"round", "distance", "speed"}, used, "trial.") << "\n";
  const std::optional<VideoTimeline> timeline = ReportVideoTimeline(input.series, t_zero);
  html << "<h2>Video and plots</h2>\n";
  if (t_zero == 0 && !results.value("takeoff_posture", Json()).is_object())
    html << "<p class=\"flag\">No take-off instant: times are from the 0 m photocell.</p>\n";
  page.AddHtml(html.str());
  html.str("");
  if (!input.overlay_video_base64.empty() && timeline) {
    page.AddHtml("<div class=\"videos\">");
    page.AddLinkedVideo("overlay", input.overlay_video_base64, *timeline, "Annotated video: " + EscapeHtml(athlete_name));
    page.AddHtml("</div>\n");
    page.AddPlayerControls();
  } else if (!input.overlay_video_base64.empty()) {
    page.AddVideo("overlay", input.overlay_video_base64, 960);
  }
  page.AddHtml("<div class=\"plots\">");
  AddTrialCharts(page, frames, force, TimeMarks(input.series.value("photocells", Json::array()), t_zero, true));
  for (const std::string& key : kFrameKeys) used.insert(key);
  if (!force.empty()) used.insert(kForceCurveKeys.begin(), kForceCurveKeys.end());
  page.AddHtml("</div>\n");

  html << "<h2>Take-off posture at the 0 m edge</h2>\n";
  const Json posture = results.value("takeoff_posture", Json());
  if (posture.is_object()) {
    html << "<p>At the take-off: " << EscapeHtml(FormatQuantityWithUnit("t", posture.value("t", NAN))) << " on the trial clock (video frame "
         << EscapeHtml(FormatQuantity("frame", posture.value("frame", NAN))) << ").</p>\n"
         << QuantityTable(kPostureKeys, PostureColumns(posture), "posture", &used);
    html << IntervalTableHtml(results);  // the 95 % intervals (analysis/uncertainty_output.h)
  } else {
    html << "<p class=\"flag\">" << EscapeHtml(results.value("takeoff_posture_error", std::string("The take-off posture could not be computed."))) << "</p>";
  }
  if (results.contains("photocell_0m") && results.at("photocell_0m").is_object())
    html << ValueTable(results.at("photocell_0m"), {"knee_0m", "hip_0m"}, used);
  if (const std::string method = KinematicsMethodText(results.value("kinematics", Json()), EscapeHtml); !method.empty())
    html << "<p class=\"note\">" << method << "</p>\n";
  html << "\n<h2>From 0 to 5 m after the edge</h2>\n" << ByDistanceTable(results.value("by_distance", Json::array()), used);
  html << ValueTable(results, {"delta_kappa", "delta_tau"}, used) << "\n";
  if (results.contains("force") && results.at("force").is_object())
    html << "<h2>Force plate</h2>\n" << ValueTable(results.at("force"), kForceKeys, used);
  page.AddHtml(html.str());
  html.str("");
  if (input.series.contains("sticks") && !input.series.at("sticks").empty()) {
    page.AddHtml("<h2>Early flight</h2>\n");
    page.AddChart("plot-sticks", StickChart());
  }
  html << "<h2>Calibration and synchronisation</h2>\n" << SyncSection(results, used) << CalibrationFigures(input);
  html << QuantityLegend(used);
  page.AddHtml(html.str());
  return page.Render();
}

}  // namespace skjump
