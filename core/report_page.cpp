#include "core/report_page.h"

#include <cctype>
#include <cstdlib>
#include <fstream>
#include <set>
#include <sstream>
#include <stdexcept>

#include "core/data_path.h"
#include "core/error.h"

namespace fs = std::filesystem;

namespace skjump {
namespace {

// The house style (first written for analyze's report).
const char* kStyle =
    "body{font-family:sans-serif;margin:1.5em;color:#222;max-width:1000px}h1{font-size:1.5em}"
    "h2{font-size:1.15em;margin-top:1.6em;border-bottom:1px solid #ccc}"
    "table{border-collapse:collapse;font-size:0.9em}td,th{padding:2px 8px;border-bottom:1px solid #eee;text-align:right}"
    "th{text-align:left;font-weight:600}td.l{text-align:left}.kv{display:inline-table;margin-right:2em;vertical-align:top}"
    ".plots{display:flex;flex-wrap:wrap;gap:12px}.plot{margin:0.4em 0}"
    ".flag{color:#b00;font-weight:600}.ok{color:#070}.note{color:#666;font-size:0.85em}.sig{font-weight:bold}"
    ".quality{border:2px solid #d08000;background:#fff7e6;padding:0.2em 1em 0.6em;margin:1em 0}"
    ".quality h2{margin-top:0.4em;border:none}.quality ul{margin:0;padding-left:1.2em}"
    ".q-warning{color:#a00}.q-note{color:#555}.q-code{font-family:monospace;font-size:0.85em;color:#666}";

std::string ReadLibrary(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in)
    throw InputError(path.string(), "", "the report's plotting library is missing",
                     "run scripts/install-deps.sh (it installs vega, vega-lite and vega-embed into "
                     "third_party/node_modules), or set SKJUMP_JS to a folder holding them");
  std::stringstream buffer;
  buffer << in.rdbuf();
  return buffer.str();
}

// A library's text inside <script>: a literal "</script" would end the element early.
std::string InlineScript(std::string code) {
  for (size_t at = code.find("</"); at != std::string::npos; at = code.find("</", at + 2)) {
    std::string next = code.substr(at + 2, 6);
    for (char& c : next) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
    if (next == "script") code.replace(at, 2, "<\\/");
  }
  return code;
}

bool IsValidId(const std::string& id) {
  if (id.empty()) return false;
  for (char c : id)
    if (!std::isalnum(static_cast<unsigned char>(c)) && c != '-' && c != '_') return false;
  return true;
}

// Names of the datasets a spec refers to ("data": {"name": ...} at any depth).
void CollectDatasetNames(const Json& spec, std::set<std::string>& names) {
  if (spec.is_object()) {
    for (auto it = spec.begin(); it != spec.end(); ++it) {
      if (it.key() == "data" && it.value().is_object() && it.value().contains("name") && it.value().at("name").is_string())
        names.insert(it.value().at("name").get<std::string>());
      CollectDatasetNames(it.value(), names);
    }
  } else if (spec.is_array()) {
    for (const Json& item : spec) CollectDatasetNames(item, names);
  }
}

// Draws every chart with vega-embed and keeps the status line up to date.
const char* kRunner =
    "let rendered = 0, failed = [], video = null;\n"
    "function showStatus() {\n"
    "  document.getElementById('skjump-status').textContent = 'charts rendered ' + rendered + '/' + skjumpCharts.length +\n"
    "    (video === null ? '' : '; video ' + video) + (failed.length ? '; failed: ' + failed.join(', ') : '');\n"
    "}\n"
    "const player = document.querySelector('video');\n"
    "if (player) {\n"
    "  video = 'loading';\n"
    "  const loaded = () => {\n"
    "    video = 'loaded ' + player.videoWidth + 'x' + player.videoHeight + ' readyState ' + player.readyState +\n"
    "            ' duration ' + player.duration.toFixed(3);\n"
    "    showStatus();\n"
    "  };\n"
    "  if (player.readyState >= 2) loaded(); else player.addEventListener('loadeddata', loaded);\n"
    "  player.addEventListener('error', () => { video = 'error'; showStatus(); });\n"
    "}\n"
    "for (const chart of skjumpCharts) {\n"
    "  const datasets = {};\n"
    "  for (const name of chart.datasets) datasets[name] = skjumpData[name];\n"
    "  const spec = Object.assign({datasets: datasets}, chart.spec);\n"
    "  vegaEmbed('#' + chart.id, spec, {actions: false, renderer: 'svg'})\n"
    "    .then(() => { rendered += 1; showStatus(); })\n"
    "    .catch(error => { failed.push(chart.id + ': ' + error); showStatus(); });\n"
    "}\n"
    "showStatus();\n";

}  // namespace

fs::path JavaScriptLibraryDirectory() {
  return LocateRuntimeFolder(std::getenv("SKJUMP_JS"), RunningExecutable(), "js", SKJUMP_JS_DIR);
}

std::string Base64OfFile(const fs::path& path) {
  static const char* kAlphabet = "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InputError(path.string(), "", "cannot read the file to inline it into the report");
  std::stringstream buffer;
  buffer << in.rdbuf();
  const std::string bytes = buffer.str();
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

std::string ScriptSafeJson(const Json& value) {
  const std::string text = value.dump();
  std::string out;
  out.reserve(text.size());
  for (char c : text) {
    if (c == '<') {
      out += "\\u003c";
    } else {
      out += c;
    }
  }
  return out;
}

ReportPage::ReportPage(std::string title, std::string heading)
    : title_(std::move(title)), heading_(heading.empty() ? title_ : std::move(heading)) {}

void ReportPage::AddHtml(const std::string& html) { body_ += html; }

void ReportPage::AddDataset(const std::string& name, Json rows) { datasets_[name] = std::move(rows); }

void ReportPage::AddChart(const std::string& id, Json spec) {
  if (!IsValidId(id)) throw std::invalid_argument("report chart id '" + id + "' is not made of letters, digits, - and _");
  for (const Chart& chart : charts_)
    if (chart.id == id) throw std::invalid_argument("report chart id '" + id + "' used twice");
  body_ += "<div id=\"" + id + "\" class=\"plot\"></div>";
  charts_.push_back({id, std::move(spec)});
}

void ReportPage::AddVideo(const std::string& id, const std::string& mp4_base64, int width) {
  if (!IsValidId(id)) throw std::invalid_argument("report video id '" + id + "' is not made of letters, digits, - and _");
  body_ += "<video id=\"" + id + "\" controls muted playsinline width=\"" + std::to_string(width) +
           "\" src=\"data:video/mp4;base64," + mp4_base64 + "\"></video>\n";
  has_video_ = true;
}

std::string ReportPage::Render() const {
  const fs::path js = JavaScriptLibraryDirectory();
  const std::string vega = ReadLibrary(js / "vega" / "build" / "vega.min.js");
  const std::string vega_lite = ReadLibrary(js / "vega-lite" / "build" / "vega-lite.min.js");
  const std::string vega_embed = ReadLibrary(js / "vega-embed" / "build" / "vega-embed.min.js");

  Json charts = Json::array();
  for (const Chart& chart : charts_) {
    std::set<std::string> names;
    CollectDatasetNames(chart.spec, names);
    for (const auto& name : names)
      if (!datasets_.contains(name))
        throw std::invalid_argument("report chart '" + chart.id + "' names the dataset '" + name + "', which was not added");
    charts.push_back({{"id", chart.id}, {"spec", chart.spec}, {"datasets", Json(std::vector<std::string>(names.begin(), names.end()))}});
  }

  std::string html;
  html.reserve(vega.size() + vega_lite.size() + vega_embed.size() + body_.size() + 4096);
  html += "<!DOCTYPE html>\n<html lang=\"en\"><head><meta charset=\"utf-8\">\n<title>" + EscapeHtml(title_) +
          "</title>\n<style>\n" + kStyle + "\n</style>\n";
  html += "<script>" + InlineScript(vega) + "</script>\n<script>" + InlineScript(vega_lite) + "</script>\n<script>" +
          InlineScript(vega_embed) + "</script>\n</head><body>\n";
  html += "<h1>" + EscapeHtml(heading_) + "</h1>\n";
  html += body_;
  html += "\n<p id=\"skjump-status\" class=\"note\">rendering " + std::to_string(charts_.size()) + " charts&hellip;</p>\n";
  html += "<script>\nconst skjumpData = " + ScriptSafeJson(datasets_) + ";\nconst skjumpCharts = " + ScriptSafeJson(charts) +
          ";\n" + kRunner + "</script>\n</body></html>\n";
  return html;
}

}  // namespace skjump
