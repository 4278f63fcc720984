#include "analysis/report_html.h"

#include <cmath>
#include <cstdlib>
#include <fstream>
#include <sstream>

#include "core/error.h"

namespace fs = std::filesystem;

namespace skjump {
namespace {

std::string ReadText(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in)
    throw InputError(path.string(), "", "the report's plotting library is missing",
                     "run scripts/install-deps.sh (it installs vega, vega-lite and vega-embed into third_party/node_modules)");
  std::stringstream buffer;
  buffer << in.rdbuf();
  return buffer.str();
}

// JSON for a <script> block: "</" must not appear inside.
std::string ScriptSafe(const Json& value) {
  std::string text = value.dump();
  std::string out;
  out.reserve(text.size());
  for (size_t i = 0; i < text.size(); ++i) {
    if (text[i] == '<') {
      out += "\\u003c";
    } else {
      out += text[i];
    }
  }
  return out;
}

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

}  // namespace

fs::path JavaScriptLibraryDirectory() {
  if (const char* env = std::getenv("SKJUMP_JS"); env && *env) return env;
  return SKJUMP_JS_DIR;
}

std::string Base64OfFile(const fs::path& path) {
  static const char* kAlphabet = "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
  const std::string bytes = ReadText(path);
  std::string out;
  out.reserve((bytes.size() + 2) / 3 * 4);
  for (size_t i = 0; i < bytes.size(); i += 3) {
    const unsigned b0 = static_cast<unsigned char>(bytes[i]);
    const unsigned b1 = i + 1 < bytes.size() ? static_cast<unsigned char>(bytes[i + 1]) : 0;
    const unsigned b2 = i + 2 < bytes.size() ? static_cast<unsigned char>(bytes[i + 2]) : 0;
    const unsigned triple = (b0 << 16) | (b1 << 8) | b2;
    out += kAlphabet[(triple >> 18) & 63];
    out += kAlphabet[(triple >> 12) & 63];
    out += i + 1 < bytes.size() ? kAlphabet[(triple >> 6) & 63] : '=';
    out += i + 2 < bytes.size() ? kAlphabet[triple & 63] : '=';
  }
  return out;
}

std::string RenderTrialReport(const TrialReportInput& input) {
  const fs::path js = JavaScriptLibraryDirectory();
  const std::string vega = ReadText(js / "vega" / "build" / "vega.min.js");
  const std::string vega_lite = ReadText(js / "vega-lite" / "build" / "vega-lite.min.js");
  const std::string vega_embed = ReadText(js / "vega-embed" / "build" / "vega-embed.min.js");

  const Json& results = input.results;
  const Json trial = results.value("trial", Json::object());
  const Json athlete = trial.value("athlete", Json::object());
  const std::string athlete_name = athlete.value("name", "unnamed");

  Json charts = Json::array();
  auto add_chart = [&](const std::string& id, const Json& spec) { charts.push_back({{"id", id}, {"spec", spec}}); };
  add_chart("plot-joint-angles", LineChart("Hip and knee angles (Fig. 15d)", "t", "t (s)", {"hip", "knee"}, "angle (deg)", "frames"));
  add_chart("plot-posture", LineChart("Posture vs distance (Figs. 18-19)", "distance", "ankle X (m)",
                                      {"epsilon", "theta", "alpha", "gamma", "tau", "kappa"}, "angle (deg)", "frames"));
  add_chart("plot-vx", LineChart("Horizontal CoG velocity (Fig. 22)", "distance", "ankle X (m)", {"Vx"}, "Vx (m/s)", "frames"));
  add_chart("plot-vy", LineChart("Vertical CoG velocity (Fig. 22)", "distance", "ankle X (m)", {"Vy"}, "Vy (m/s)", "frames"));
  add_chart("plot-beta", LineChart("Flight-path angle (Fig. 23)", "distance", "ankle X (m)", {"beta"}, "beta (deg)", "frames"));
  add_chart("plot-dcgy", LineChart("CoG drop since take-off (Fig. 24)", "distance", "ankle X (m)", {"DCGy"}, "DCGy (m)", "frames"));
  const bool has_force = input.series.contains("force_curve") && !input.series.at("force_curve").empty();
  if (has_force) {
    add_chart("plot-force", ForceChart(input.series.value("photocells", Json::array())));
    add_chart("plot-cog-normal", LineChart("CoG normal velocity and displacement (Fig. 15)", "t", "t (s)", {"v", "DCG"},
                                           "m/s, m", "force"));
  }
  if (input.series.contains("sticks") && !input.series.at("sticks").empty()) add_chart("plot-sticks", StickChart());

  Json datasets = {{"frames", input.series.value("frames", Json::array())},
                   {"force", input.series.value("force_curve", Json::array())},
                   {"sticks", input.series.value("sticks", Json::array())}};

  std::ostringstream html;
  html << "<!DOCTYPE html>\n<html lang=\"en\"><head><meta charset=\"utf-8\">\n<title>skjump report: "
       << EscapeHtml(athlete_name) << "</title>\n<style>\n"
       << "body{font-family:sans-serif;margin:1.5em;color:#222;max-width:1000px}h1{font-size:1.5em}h2{font-size:1.15em;margin-top:1.6em;border-bottom:1px solid #ccc}"
          "table{border-collapse:collapse;font-size:0.9em}td,th{padding:2px 8px;border-bottom:1px solid #eee;text-align:right}"
          "th{text-align:left;font-weight:600}.kv{display:inline-table;margin-right:2em;vertical-align:top}.plots{display:flex;flex-wrap:wrap;gap:12px}"
          ".flag{color:#b00;font-weight:600}.ok{color:#070}.note{color:#666;font-size:0.85em}\n</style>\n"
       << "<script>" << vega << "</script>\n<script>" << vega_lite << "</script>\n<script>" << vega_embed << "</script>\n</head><body>\n";
  html << "<h1>Take-off report: " << EscapeHtml(athlete_name) << "</h1>\n";
  html << "<p class=\"note\">skjump " << EscapeHtml(results.value("software_version", "")) << " &middot; trial "
       << EscapeHtml(trial.value("file", "")) << "</p>\n";
  html << "<h2>Athlete and trial</h2>\n"
       << KeyValueTable(athlete, {"name", "height", "body_mass", "total_mass"})
       << KeyValueTable(trial, {"round", "distance", "speed"}) << "\n";
  html << "<h2>Take-off posture at the 0 m edge</h2>\n";
  const Json posture = results.value("takeoff_posture", Json());
  if (posture.is_object()) {
    std::vector<std::string> keys = {"t"};
    for (const char* key : kPostureKeys) keys.push_back(key);
    html << KeyValueTable(posture, keys);
  } else {
    html << "<p class=\"flag\">" << EscapeHtml(results.value("takeoff_posture_error", std::string("The take-off posture could not be computed."))) << "</p>";
  }
  if (results.contains("photocell_0m") && results.at("photocell_0m").is_object())
    html << KeyValueTable(results.at("photocell_0m"), {"t", "knee_0m", "hip_0m"});
  html << "\n<h2>From 0 to 5 m after the edge</h2>\n" << ByDistanceTable(results.value("by_distance", Json::array()));
  html << KeyValueTable(results, {"delta_kappa", "delta_tau"}) << "\n";
  if (results.contains("force") && results.at("force").is_object()) {
    html << "<h2>Force plate</h2>\n"
         << KeyValueTable(results.at("force"), {"Fmax1", "Fmax2", "F2_F1", "Vmax", "DCG_min", "T1", "DCG_0m", "Ts_s", "Ts_t",
                                                "F_mean_6_0", "Fz_peak", "I_6_0"});
  }
  html << "<h2>Plots</h2>\n<div class=\"plots\">";
  for (const Json& chart : charts) html << "<div id=\"" << chart["id"].get<std::string>() << "\" class=\"plot\"></div>";
  html << "</div>\n";
  html << "<h2>Calibration and synchronisation</h2>\n";
  if (results.contains("calibration") && results.at("calibration").is_object())
    html << KeyValueTable(results.at("calibration"), {"points", "rms_px", "max_px", "rms_mm", "max_mm"});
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
  if (!input.overlay_video_base64.empty())
    html << "<h2>Annotated video</h2>\n<video id=\"overlay\" controls muted playsinline width=\"640\" src=\"data:video/mp4;base64,"
         << input.overlay_video_base64 << "\"></video>\n";
  // The status line lets a headless browser test (and a curious user) see that every plot
  // rendered and that the video loaded.
  html << "<p id=\"skjump-status\" class=\"note\">rendering&hellip;</p>\n";
  html << "<script>\nconst skjumpData = " << ScriptSafe(datasets) << ";\nconst skjumpCharts = " << ScriptSafe(charts)
       << ";\nlet rendered = 0, failed = [], video = 'none';\n"
          "function showStatus() {\n"
          "  document.getElementById('skjump-status').textContent =\n"
          "    'charts rendered ' + rendered + '/' + skjumpCharts.length + '; video ' + video + (failed.length ? '; failed: ' + failed.join(', ') : '');\n"
          "}\n"
          "const player = document.getElementById('overlay');\n"
          "if (player) { video = 'loading'; player.addEventListener('loadeddata', () => { video = 'loaded ' + player.videoWidth + 'x' + player.videoHeight +\n"
          "                ' readyState ' + player.readyState + ' duration ' + player.duration.toFixed(3); showStatus(); });\n"
          "              player.addEventListener('error', () => { video = 'error'; showStatus(); }); }\n"
          "for (const chart of skjumpCharts) {\n"
          "  const spec = Object.assign({datasets: skjumpData}, chart.spec);\n"
          "  vegaEmbed('#' + chart.id, spec, {actions: false, renderer: 'svg'})\n"
          "    .then(() => { rendered += 1; showStatus(); })\n"
          "    .catch(error => { failed.push(chart.id + ': ' + error); showStatus(); });\n"
          "}\nshowStatus();\n</script>\n</body></html>\n";
  return html.str();
}

}  // namespace skjump
