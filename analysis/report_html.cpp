#include "analysis/report_html.h"

#include <cmath>
#include <sstream>

#include "analysis/quality.h"
#include "analysis/uncertainty_output.h"
#include "core/html_escape.h"
#include "core/string_printf.h"

namespace skjump {
namespace {

std::string Number(const Json& value, int decimals) {
  if (!value.is_number()) return "&ndash;";
  const double x = value.get<double>();
  if (!std::isfinite(x)) return "&ndash;";
  char text[40];
  std::snprintf(text, sizeof text, "%.*f", decimals, x);
  return text;
}

int DecimalsFor(const std::string& key) {
  if (key == "CGx" || key == "CGy" || key == "DCGy" || key == "DCG_min" || key == "DCG_0m") return 3;
  if (key == "Vx" || key == "Vy" || key == "V" || key == "dVx" || key == "dVy" || key == "F2_F1" || key == "Vmax") return 2;
  if (key == "t" || key == "T1" || key == "Ts_t") return 4;
  return 1;
}

const char* kPostureKeys[] = {"epsilon", "theta", "tau", "kappa", "gamma", "alpha", "beta", "knee", "hip",
                              "sigma", "thigh", "shank", "foot", "kappa_dot", "tau_dot", "CGx", "CGy", "Vx", "Vy", "V"};
const char* kDistanceKeys[] = {"epsilon", "theta", "alpha", "gamma", "tau", "kappa", "beta", "Vx", "Vy", "dVx", "dVy", "DCGy",
                               "kappa_dot", "tau_dot"};

std::string KeyValueTable(const Json& object, const std::vector<std::string>& keys) {
  std::string html = "<table class=\"kv\">";
  for (const auto& key : keys) {
    if (!object.is_object() || !object.contains(key)) continue;
    const Json& value = object.at(key);
    html += "<tr><th>" + EscapeHtml(key) + "</th><td>" +
            (value.is_string() ? EscapeHtml(value.get<std::string>()) : value.is_boolean() ? std::string(value.get<bool>() ? "yes" : "no") : Number(value, DecimalsFor(key))) +
            "</td></tr>";
  }
  return html + "</table>";
}

std::string ByDistanceTable(const Json& rows) {
  if (!rows.is_array() || rows.empty()) return "<p>No by-distance values (the ankle did not pass the marks).</p>";
  std::string html = "<table class=\"grid\"><tr><th>distance (m)</th>";
  for (const char* key : kDistanceKeys) html += std::string("<th>") + key + "</th>";
  html += "</tr>";
  for (const Json& row : rows) {
    html += "<tr><td>" + Number(row.value("distance", Json()), 0) + "</td>";
    for (const char* key : kDistanceKeys) html += "<td>" + Number(row.value(key, Json()), DecimalsFor(key)) + "</td>";
    html += "</tr>";
  }
  return html + "</table>";
}

// A Vega-Lite layered line chart of several fields against one x field.
Json LineChart(const std::string& title, const std::string& x, const std::string& x_title, const std::vector<std::string>& fields,
               const std::string& y_title, const std::string& data_name) {
  return {{"$schema", "https://vega.github.io/schema/vega-lite/v6.json"},
          {"title", title},
          {"width", 360},
          {"height", 200},
          {"data", {{"name", data_name}}},
          {"transform", {{{"fold", fields}, {"as", {"quantity", "value"}}}, {{"filter", "isValid(datum.value)"}}}},
          {"mark", {{"type", "line"}, {"point", false}}},
          {"encoding",
           {{"x", {{"field", x}, {"type", "quantitative"}, {"title", x_title}}},
            {"y", {{"field", "value"}, {"type", "quantitative"}, {"title", y_title}, {"scale", {{"zero", false}}}}},
            {"color", {{"field", "quantity"}, {"type", "nominal"}, {"title", nullptr}}}}}};
}

Json ForceChart(const Json& photocells) {
  Json force = LineChart("Force on the plate (Fig. 8, 15)", "t", "t (s, 0 at the 0 m photocell)", {"F"}, "F (N/kg)", "force");
  Json layers = Json::array();
  Json line = force;
  line.erase("$schema");
  line.erase("title");
  line.erase("width");
  line.erase("height");
  line.erase("data");
  layers.push_back(line);
  if (photocells.is_array() && !photocells.empty())
    layers.push_back({{"data", {{"values", photocells}}},
                      {"mark", {{"type", "rule"}, {"strokeDash", {4, 3}}, {"color", "#888"}}},
                      {"encoding", {{"x", {{"field", "t"}, {"type", "quantitative"}}}, {"tooltip", {{"field", "name"}}}}}});
  return {{"$schema", force["$schema"]}, {"title", force["title"]}, {"width", 360}, {"height", 200},
          {"data", {{"name", "force"}}}, {"layer", layers}};
}

Json StickChart() {
  return {{"$schema", "https://vega.github.io/schema/vega-lite/v6.json"},
          {"title", "Early flight, every 1 m (Fig. 21)"},
          {"width", 860},
          {"height", 200},
          {"data", {{"name", "sticks"}}},
          {"mark", {{"type", "rule"}, {"strokeWidth", 2}}},
          {"encoding",
           {{"x", {{"field", "x"}, {"type", "quantitative"}, {"title", "X (m)"}, {"scale", {{"zero", false}}}}},
            {"y", {{"field", "y"}, {"type", "quantitative"}, {"title", "Y (m)"}, {"scale", {{"zero", false}}}}},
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

std::string RenderTrialReport(const TrialReportInput& input) {
  const Json& results = input.results;
  const Json trial = results.value("trial", Json::object());
  const Json athlete = trial.value("athlete", Json::object());
  const std::string athlete_name = athlete.value("name", "unnamed");

  ReportPage page("skjump report: " + athlete_name, "Take-off report: " + athlete_name);
  page.AddDataset("frames", input.series.value("frames", Json::array()));
  page.AddDataset("force", input.series.value("force_curve", Json::array()));
  page.AddDataset("sticks", input.series.value("sticks", Json::array()));

  std::ostringstream html;
  html << "<p class=\"note\">skjump " << EscapeHtml(results.value("software_version", "")) << " &middot; trial "
       << EscapeHtml(trial.value("file", "")) << "</p>\n";
  html << QualityBox(results.value("quality", Json::array()));
  html << "<h2>Athlete and trial</h2>\n"
       << KeyValueTable(athlete, {"name", "height", "body_mass", "total_mass"})
       << KeyValueTable(trial, {"round", "distance", "speed"}) << "\n";
  html << "<h2>Take-off posture at the 0 m edge</h2>\n";
  const Json posture = results.value("takeoff_posture", Json());
  if (posture.is_object()) {
    std::vector<std::string> keys = {"t"};
    for (const char* key : kPostureKeys) keys.push_back(key);
    html << KeyValueTable(posture, keys);
    html << IntervalTableHtml(results);  // analysis/uncertainty_output.h
  } else {
    html << "<p class=\"flag\">" << EscapeHtml(results.value("takeoff_posture_error", std::string("The take-off posture could not be computed."))) << "</p>";
  }
  if (results.contains("photocell_0m") && results.at("photocell_0m").is_object())
    html << KeyValueTable(results.at("photocell_0m"), {"t", "knee_0m", "hip_0m"});
  if (const std::string method = KinematicsMethodText(results.value("kinematics", Json()), EscapeHtml); !method.empty())
    html << "<p class=\"note\">" << method << "</p>\n";
  html << "\n<h2>From 0 to 5 m after the edge</h2>\n" << ByDistanceTable(results.value("by_distance", Json::array()));
  html << KeyValueTable(results, {"delta_kappa", "delta_tau"}) << "\n";
  if (results.contains("force") && results.at("force").is_object()) {
    html << "<h2>Force plate</h2>\n"
         << KeyValueTable(results.at("force"), {"Fmax1", "Fmax2", "F2_F1", "Vmax", "DCG_min", "T1", "DCG_0m", "Ts_s", "Ts_t",
                                                "F_mean_6_0", "Fz_peak", "I_6_0"});
  }
  html << "<h2>Plots</h2>\n<div class=\"plots\">";
  page.AddHtml(html.str());
  html.str("");

  page.AddChart("plot-joint-angles", LineChart("Hip and knee angles (Fig. 15d)", "t", "t (s)", {"hip", "knee"}, "angle (deg)", "frames"));
  page.AddChart("plot-posture", LineChart("Posture vs distance (Figs. 18-19)", "distance", "ankle X (m)",
                                          {"epsilon", "theta", "alpha", "gamma", "tau", "kappa"}, "angle (deg)", "frames"));
  page.AddChart("plot-vx", LineChart("Horizontal CoG velocity (Fig. 22)", "distance", "ankle X (m)", {"Vx"}, "Vx (m/s)", "frames"));
  page.AddChart("plot-vy", LineChart("Vertical CoG velocity (Fig. 22)", "distance", "ankle X (m)", {"Vy"}, "Vy (m/s)", "frames"));
  page.AddChart("plot-beta", LineChart("Flight-path angle (Fig. 23)", "distance", "ankle X (m)", {"beta"}, "beta (deg)", "frames"));
  page.AddChart("plot-dcgy", LineChart("CoG drop since take-off (Fig. 24)", "distance", "ankle X (m)", {"DCGy"}, "DCGy (m)", "frames"));
  const bool has_force = input.series.contains("force_curve") && !input.series.at("force_curve").empty();
  if (has_force) {
    page.AddChart("plot-force", ForceChart(input.series.value("photocells", Json::array())));
    page.AddChart("plot-cog-normal", LineChart("CoG normal velocity and displacement (Fig. 15)", "t", "t (s)", {"v", "DCG"},
                                               "m/s, m", "force"));
  }
  if (input.series.contains("sticks") && !input.series.at("sticks").empty()) page.AddChart("plot-sticks", StickChart());

  html << "</div>\n";
  html << "<h2>Calibration and synchronisation</h2>\n";
  if (results.contains("calibration") && results.at("calibration").is_object())
    html << KeyValueTable(results.at("calibration"), {"points", "rms_px", "max_px", "rms_mm", "max_mm"});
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
  if (results.contains("sync") && results.at("sync").is_object()) {
    const Json& sync = results.at("sync");
    const bool flagged = sync.value("flagged", false);
    html << KeyValueTable(sync, {"offset_ms", "offset_frames"}) << "<p class=\"" << (flagged ? "flag" : "ok") << "\">"
         << (flagged ? "Video and force clocks disagree by more than one frame: check the trigger latency."
                     : "Video and force clocks agree within one frame.")
         << "</p>";
  } else if (results.value("video_only", false)) {
    html << "<p class=\"note\">No force recording (video only): times are on the video's clock (t = 0 at take-off).</p>";
  } else {
    html << "<p class=\"flag\">Sync not checked: " << EscapeHtml(results.value("sync_error", std::string("no video take-off instant")))
         << "</p>";
  }
  if (!input.overlay_video_base64.empty()) html << "<h2>Annotated video</h2>\n";
  page.AddHtml(html.str());
  if (!input.overlay_video_base64.empty()) page.AddVideo("overlay", input.overlay_video_base64, 640);
  return page.Render();
}

}  // namespace skjump
