#include "analysis/compare_report.h"

#include <cmath>
#include <map>
#include <set>
#include <sstream>
#include <stdexcept>

#include "analysis/quality.h"
#include "analysis/report_html.h"
#include "analysis/report_parts.h"
#include "core/error.h"
#include "core/html_escape.h"
#include "core/quantities.h"
#include "core/report_page.h"
#include "core/string_printf.h"

namespace fs = std::filesystem;

namespace skjump {
namespace {

// Vega's category10, so that a jump has the same colour in the plots and the captions.
const char* kColours[] = {"#1f77b4", "#ff7f0e", "#2ca02c", "#d62728", "#9467bd", "#8c564b", "#e377c2", "#7f7f7f", "#bcbd22", "#17becf"};

const std::vector<std::string> kFrameKeys = {"hip", "knee", "epsilon", "theta", "alpha", "gamma", "tau", "kappa", "Vx", "Vy", "beta", "DCGy"};
const std::vector<std::string> kForceCurveKeys = {"F", "v", "DCG"};
const std::vector<std::string> kForceKeys = {"Fmax1", "Fmax2", "F2_F1", "Vmax", "DCG_min", "T1", "DCG_0m", "Ts_s", "Ts_t",
                                             "F_mean_6_0", "Fz_peak", "I_6_0"};

std::string Colour(size_t i) { return kColours[i % (sizeof kColours / sizeof *kColours)]; }

std::string Swatch(size_t i) { return "<span class=\"swatch\" style=\"color:" + Colour(i) + "\">&#9632;</span> "; }

fs::path RequireAnalysisFile(const fs::path& dir, const char* name) {
  const fs::path path = dir / name;
  if (!fs::is_regular_file(path))
    throw InputError(dir.string(), "", std::string("is not a results folder of 'skjump analyze': it has no ") + name,
                     "give folders that 'skjump analyze TRIAL.json --out DIR' wrote (analyse the trial again if this one is "
                     "from an older skjump)");
  return path;
}

// The value of `key` in object (a number), NaN otherwise.
double NumberAt(const Json& object, const std::string& key) {
  const Json value = object.is_object() ? object.value(key, Json()) : Json();
  return value.is_number() ? value.get<double>() : NAN;
}

// "+1.2" / "-0.4": b - a as shown for `key` (both rounded as shown first, so that the
// difference matches the two numbers a reader sees).
std::string Difference(const std::string& key, double a, double b) {
  if (!std::isfinite(a) || !std::isfinite(b)) return "&ndash;";
  const std::string shown_a = FormatQuantity(key, a), shown_b = FormatQuantity(key, b);
  const double d = std::stod(shown_b) - std::stod(shown_a);
  const Quantity* q = FindQuantity(key);
  std::string text = StringPrintf("%+.*f", q ? q->decimals : 3, d);
  if (text.find_first_not_of("+-0.") == std::string::npos) text = text.substr(1);  // "0.0", not "+0.0"
  return text;
}

// Side by side: each jump's value, then each later jump's difference from the first.
std::vector<QuantityColumn> SideBySide(const std::vector<ComparedJump>& jumps, const std::string& part) {
  std::vector<QuantityColumn> columns;
  auto object = [&jumps, part](size_t i) { return part.empty() ? jumps[i].results : jumps[i].results.value(part, Json()); };
  for (size_t i = 0; i < jumps.size(); ++i)
    columns.push_back({Swatch(i) + EscapeHtml(jumps[i].label), [object, i](const std::string& key) { return QuantityCell(object(i), key); }});
  for (size_t i = 1; i < jumps.size(); ++i)
    columns.push_back({"difference " + Swatch(i) + "&minus; " + Swatch(0), [object, i](const std::string& key) {
                         if (!object(0).is_object() || !object(0).contains(key)) return std::string();
                         return Difference(key, NumberAt(object(0), key), NumberAt(object(i), key));
                       }});
  return columns;
}

std::string JumpList(const std::vector<ComparedJump>& jumps) {
  std::string html = "<table class=\"quantities\" id=\"jumps\"><tr><th>jump</th><th>results folder</th><th>quality</th></tr>";
  for (size_t i = 0; i < jumps.size(); ++i)
    html += "<tr><th>" + Swatch(i) + EscapeHtml(jumps[i].label) + "</th><td class=\"l\">" + EscapeHtml(jumps[i].folder) +
            "</td><td class=\"l\">" + EscapeHtml(QualityHeadline(jumps[i].results.value("quality", Json::array()))) + "</td></tr>";
  return html + "</table>\n<p class=\"note\">Each jump's own report (report.html in its folder) lists its warnings.</p>\n";
}

// One dataset of every jump's rows, each row naming its jump; the time range of all of them.
Json JoinedRows(const std::vector<ComparedJump>& jumps, const char* series, const std::vector<std::string>& keys) {
  Json rows = Json::array();
  for (const ComparedJump& jump : jumps)
    for (Json& row : ShownRows(jump.series.value(series, Json::array()), ReportTimeZero(jump.results), keys, {{"jump", jump.label}}))
      rows.push_back(std::move(row));
  return rows;
}

void AddComparedCharts(ReportPage& page, const std::vector<ComparedJump>& jumps, std::set<std::string>& used) {
  Json colours = Json::array();
  for (size_t i = 0; i < jumps.size(); ++i) colours.push_back({{"jump", jumps[i].label}, {"colour", Colour(i)}});
  const Json frames = JoinedRows(jumps, "frames", kFrameKeys);
  const Json force = JoinedRows(jumps, "force_curve", kForceCurveKeys);
  page.AddDataset("frames", frames);
  page.AddDataset("force", force);
  const Json marks = TimeMarks(jumps[0].series.value("photocells", Json::array()), ReportTimeZero(jumps[0].results), true);
  auto add = [&](const std::string& dataset, const Json& rows, const std::vector<std::string>& keys) {
    const auto [t0, t1] = TimeRange(rows);
    for (const std::string& key : keys) {
      TimeChart chart{QuantityLabel(key), dataset, {key}, "", t0, t1, "jump", colours};
      page.AddTimeChart("plot-" + key, TimeChartSpec(chart, marks));
      used.insert(key);
    }
  };
  add("frames", frames, kFrameKeys);
  if (!force.empty()) add("force", force, kForceCurveKeys);
}

}  // namespace

ComparedJump LoadComparedJump(const fs::path& dir) {
  if (!fs::is_directory(dir))
    throw InputError(dir.string(), "", "is not a folder", "give results folders that 'skjump analyze TRIAL.json --out DIR' wrote");
  ComparedJump jump;
  jump.folder = dir.string();
  jump.results = ReadJsonFile(RequireAnalysisFile(dir, "results.json"));
  jump.series = ReadJsonFile(RequireAnalysisFile(dir, "plot_data.json"));
  if (!jump.results.is_object() || !jump.series.is_object())
    throw InputError(dir.string(), "", "holds a results.json or plot_data.json that is not a JSON object",
                     "analyse the trial again with 'skjump analyze'");
  if (fs::is_regular_file(dir / "overlay.mp4")) jump.video_base64 = Base64OfFile(dir / "overlay.mp4");
  const Json trial = jump.results.value("trial", Json::object());
  const std::string name = trial.value("athlete", Json::object()).value("name", "unnamed");
  const std::string folder = fs::path(dir).lexically_normal().filename().string();
  jump.label = trial.value("label", Json()).is_string() ? trial.at("label").get<std::string>()
                                                       : name + " (" + (folder.empty() ? dir.string() : folder) + ")";
  return jump;
}

std::string RenderComparisonReport(std::vector<ComparedJump> jumps) {
  if (jumps.size() < 2) throw std::invalid_argument("a comparison needs two or more jumps");
  std::map<std::string, int> seen;
  for (ComparedJump& jump : jumps)
    if (int n = ++seen[jump.label]; n > 1) jump.label += " (" + std::to_string(n) + ")";
  std::string names;
  for (const ComparedJump& jump : jumps) names += (names.empty() ? "" : " vs ") + jump.label;
  std::set<std::string> used = {"time"};

  ReportPage page("skjump comparison: " + names, "Jump comparison: " + names);
  page.AddHtml("<h2>Jumps</h2>\n" + JumpList(jumps) + "<h2>Videos and plots, synchronised at the take-off</h2>\n<div class=\"videos\">");
  bool any_video = false;
  for (size_t i = 0; i < jumps.size(); ++i) {
    const auto timeline = ReportVideoTimeline(jumps[i].series, ReportTimeZero(jumps[i].results));
    if (jumps[i].video_base64.empty() || !timeline) continue;
    page.AddLinkedVideo("video-" + std::to_string(i), jumps[i].video_base64, *timeline, Swatch(i) + EscapeHtml(jumps[i].label));
    any_video = true;
  }
  page.AddHtml("</div>\n");
  if (any_video) page.AddPlayerControls();
  page.AddHtml("<div class=\"plots\">");
  AddComparedCharts(page, jumps, used);
  page.AddHtml("</div>\n");

  std::ostringstream html;
  html << "<h2>Take-off posture at the 0 m edge</h2>\n" << QuantityTable(ReportPostureKeys(), SideBySide(jumps, "takeoff_posture"), "posture", &used);
  html << QuantityTable({"delta_kappa", "delta_tau"}, SideBySide(jumps, ""), "", &used);
  if (const std::string force = QuantityTable(kForceKeys, SideBySide(jumps, "force"), "force", &used); !force.empty())
    html << "<h2>Force plate</h2>\n" << force;
  html << "<p class=\"note\">Differences are each jump's value minus the first jump's, as the values are shown.</p>\n";
  html << QuantityLegend(used);
  page.AddHtml(html.str());
  return page.Render();
}

}  // namespace skjump
