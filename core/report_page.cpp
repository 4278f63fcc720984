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
    "body{font-family:sans-serif;margin:1.5em;color:#222;max-width:1240px}h1{font-size:1.5em}"
    "h2{font-size:1.15em;margin-top:1.6em;border-bottom:1px solid #ccc}"
    "table{border-collapse:collapse;font-size:0.9em}td,th{padding:2px 8px;border-bottom:1px solid #eee;text-align:right}"
    "th{text-align:left;font-weight:600}td.l{text-align:left}.kv{display:inline-table;margin-right:2em;vertical-align:top}"
    ".plots{display:flex;flex-wrap:wrap;gap:12px}.plot{margin:0.4em 0}"
    ".flag{color:#b00;font-weight:600}.ok{color:#070}.note{color:#666;font-size:0.85em}.sig{font-weight:bold}"
    ".quality{border:2px solid #d08000;background:#fff7e6;padding:0.2em 1em 0.6em;margin:1em 0}"
    ".quality h2{margin-top:0.4em;border:none}.quality ul{margin:0;padding-left:1.2em}"
    ".q-warning{color:#a00}.q-note{color:#555}.q-code{font-family:monospace;font-size:0.85em;color:#666}"
    // The linked player (AddLinkedVideo, AddPlayerControls).
    ".videos{display:flex;flex-wrap:wrap;gap:10px;justify-content:center}.videos figure{margin:0;flex:1 1 480px;max-width:100%}"
    ".videos video{width:100%;background:#000;display:block;cursor:pointer}.videos figcaption{font-size:0.9em;color:#444}"
    ".videos figure.outside video{opacity:0.45}.clip-frame{color:#666;margin-left:0.6em}"
    ".player-controls{position:sticky;top:0;z-index:2;background:#f4f4f4;border:1px solid #ccc;padding:6px 10px;margin:8px 0;"
    "display:flex;flex-wrap:wrap;gap:8px;align-items:center}.player-controls button{font-size:1em;padding:3px 12px}"
    ".readout{font-family:monospace;font-size:1.05em;margin-left:0.6em}.keys{color:#666;font-size:0.85em}"
    "table.quantities th[title],td[title]{cursor:help}dl.legend dt{font-weight:600;margin-top:0.3em}dl.legend dd{margin-left:1.5em;color:#444}";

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
    "// A time chart's click or drag: the instant under the pointer (the x scale inverted).\n"
    "const pickSignal = spec => {\n"
    "  const at = \"invert('x', clamp(x(), 0, width))\";\n"
    "  spec.signals = (spec.signals || []).concat([{name: 'skjump_pick', value: null, on: [\n"
    "    {events: 'mousedown', update: at}, {events: 'mousemove[event.buttons === 1]', update: at}]}]);\n"
    "  return spec;\n"
    "};\n"
    "for (const chart of skjumpCharts) {\n"
    "  const datasets = {};\n"
    "  for (const name of chart.datasets) datasets[name] = skjumpData[name];\n"
    "  const spec = Object.assign({datasets: datasets}, chart.spec);\n"
    "  const options = {actions: false, renderer: 'svg'};\n"
    "  if (chart.linked) options.patch = pickSignal;\n"
    "  vegaEmbed('#' + chart.id, spec, options)\n"
    "    .then(result => { if (chart.linked && skjumpPlayer) skjumpPlayer.attach(result.view); rendered += 1; showStatus(); })\n"
    "    .catch(error => { failed.push(chart.id + ': ' + error); showStatus(); });\n"
    "}\n"
    "showStatus();\n";

// The linked player: one instant `time` (s on the page's time axis) shown by every linked video
// and by the cursor of every time chart. The first video leads; frame n of a clip shows the
// instant frame0 + n / fps and plays from currentTime n / playback_fps.
const char* kPlayer =
    "const skjumpPlayer = (() => {\n"
    "  const clips = skjumpVideos.map(v => Object.assign({el: document.getElementById(v.id)}, v));\n"
    "  if (!clips.length) return null;\n"
    "  const lead = clips[0], views = [];\n"
    "  let speed = 0.125, time = lead.frame0;\n"
    "  const frameOf = (c, t) => Math.round((t - c.frame0) * c.fps);\n"
    "  const inClip = (c, n) => n >= 0 && n < c.frames;\n"
    "  const clamp = (c, n) => Math.max(0, Math.min(c.frames - 1, n));\n"
    "  const timeOf = (c, n) => c.frame0 + n / c.fps;\n"
    "  const shown = c => clamp(c, Math.floor(c.el.currentTime * c.playback_fps + 1e-4));\n"
    "  const setFrame = (c, n) => { c.el.currentTime = (clamp(c, n) + 0.5) / c.playback_fps; };\n"
    "  const rate = c => speed * c.playback_fps / c.fps;\n"
    "  const signed = (x, d) => (x < 0 ? '\\u2212' : '+') + Math.abs(x).toFixed(d);\n"
    "  function show(t) {\n"
    "    time = t;\n"
    "    for (const view of views) view.signal('skjump_cursor', t).runAsync();\n"
    "    const readout = document.getElementById('skjump-time');\n"
    "    if (readout) readout.textContent = 't = ' + signed(t, 3) + ' s from the take-off';\n"
    "    for (const c of clips) {\n"
    "      const n = frameOf(c, t), label = c.el.parentNode.querySelector('.clip-frame');\n"
    "      c.el.parentNode.classList.toggle('outside', !inClip(c, n));\n"
    "      if (label) label.textContent = inClip(c, n) ? 'frame ' + n + ' (of 0\u2013' + (c.frames - 1) + ')'\n"
    "                                                : (n < 0 ? 'before' : 'after') + ' this clip';\n"
    "    }\n"
    "  }\n"
    "  function follow(t, playing) {\n"
    "    for (const c of clips.slice(1)) {\n"
    "      const n = frameOf(c, t);\n"
    "      if (!playing || !inClip(c, n)) {\n"
    "        if (!c.el.paused) c.el.pause();\n"
    "        if (!c.el.seeking && shown(c) !== clamp(c, n)) setFrame(c, n);\n"
    "      } else if (c.el.paused) {\n"
    "        setFrame(c, n); c.el.playbackRate = rate(c); c.el.play();\n"
    "      } else if (!c.el.seeking && Math.abs(shown(c) - n) > 2) {\n"
    "        setFrame(c, n);\n"
    "      }\n"
    "    }\n"
    "  }\n"
    "  function tick() {\n"
    "    const t = timeOf(lead, shown(lead));\n"
    "    follow(t, !lead.el.paused);\n"
    "    show(t);\n"
    "    if (!lead.el.paused) requestAnimationFrame(tick);\n"
    "  }\n"
    "  function pause() { for (const c of clips) c.el.pause(); }\n"
    "  function seek(t) {\n"
    "    pause();\n"
    "    const n = clamp(lead, frameOf(lead, t));\n"
    "    setFrame(lead, n);\n"
    "    follow(timeOf(lead, n), false);\n"
    "    show(timeOf(lead, n));\n"
    "  }\n"
    "  function step(k) { seek(timeOf(lead, shown(lead) + k)); }\n"
    "  function play() {\n"
    "    if (shown(lead) >= lead.frames - 1) setFrame(lead, 0);\n"
    "    lead.el.playbackRate = rate(lead);\n"
    "    lead.el.play();\n"
    "  }\n"
    "  const toggle = () => (lead.el.paused ? play() : pause());\n"
    "  const button = document.getElementById('skjump-play');\n"
    "  lead.el.addEventListener('play', () => { if (button) button.textContent = 'Pause'; requestAnimationFrame(tick); });\n"
    "  lead.el.addEventListener('pause', () => { if (button) button.textContent = 'Play'; tick(); });\n"
    "  lead.el.addEventListener('seeked', () => {\n"
    "    if (!lead.el.paused) return;\n"
    "    const t = timeOf(lead, shown(lead));\n"
    "    follow(t, false);\n"
    "    show(t);\n"
    "  });\n"
    "  lead.el.addEventListener('loadeddata', () => show(timeOf(lead, shown(lead))));\n"
    "  for (const c of clips) c.el.addEventListener('click', toggle);\n"
    "  // A follower still seeking when the instant changed: brought to it when that seek ends.\n"
    "  for (const c of clips.slice(1)) c.el.addEventListener('seeked', () => { if (lead.el.paused) follow(time, false); });\n"
    "  const on = (id, f) => { const el = document.getElementById(id); if (el) el.addEventListener('click', f); };\n"
    "  on('skjump-play', toggle);\n"
    "  on('skjump-back', event => step(event.shiftKey ? -10 : -1));\n"
    "  on('skjump-forward', event => step(event.shiftKey ? 10 : 1));\n"
    "  const chooser = document.getElementById('skjump-speed');\n"
    "  if (chooser) chooser.addEventListener('change', () => {\n"
    "    speed = Number(chooser.value);\n"
    "    for (const c of clips) c.el.playbackRate = rate(c);\n"
    "  });\n"
    "  document.addEventListener('keydown', event => {\n"
    "    if (['INPUT', 'SELECT', 'TEXTAREA'].includes(event.target.tagName) || event.ctrlKey || event.metaKey) return;\n"
    "    const k = event.shiftKey ? 10 : 1;\n"
    "    if (event.key === 'ArrowRight') step(k);\n"
    "    else if (event.key === 'ArrowLeft') step(-k);\n"
    "    else if (event.key === ' ' || event.key === 'k') toggle();\n"
    "    else return;\n"
    "    event.preventDefault();\n"
    "  });\n"
    "  return {\n"
    "    attach(view) {\n"
    "      views.push(view);\n"
    "      view.signal('skjump_cursor', time).runAsync();\n"
    "      view.addSignalListener('skjump_pick', (name, t) => { if (Number.isFinite(t)) seek(t); });\n"
    "    },\n"
    "    seek, step,\n"
    "  };\n"
    "})();\n";

// The layers of a time chart: the spec's own, then the cursor: a rule at the param
// `skjump_cursor`, which the player sets (none while it is null). Not named `cursor`: that is
// Vega's own signal for the mouse pointer.
Json WithCursorLayer(Json spec) {
  Json layers = Json::array();
  if (spec.contains("layer")) {
    layers = spec.at("layer");
  } else {
    Json own = Json::object();
    for (const char* key : {"mark", "encoding", "transform"})
      if (spec.contains(key)) {
        own[key] = spec.at(key);
        spec.erase(key);
      }
    layers.push_back(own);
  }
  Json title = nullptr;
  for (const Json& layer : layers)
    if (title.is_null() && layer.contains("encoding") && layer["encoding"].contains("x")) title = layer["encoding"]["x"].value("title", Json());
  layers.push_back({{"name", "cursor"},
                    {"data", {{"values", Json::array({Json::object()})}}},
                    {"transform", Json::array({{{"calculate", "skjump_cursor"}, {"as", "cursor_t"}}, {{"filter", "isValid(datum.cursor_t)"}}})},
                    {"mark", {{"type", "rule"}, {"color", "#d00"}, {"strokeWidth", 2}, {"clip", true}}},
                    {"encoding", {{"x", {{"field", "cursor_t"}, {"type", "quantitative"}, {"title", title}}}}}});
  spec["layer"] = layers;
  Json params = spec.value("params", Json::array());
  params.push_back({{"name", "skjump_cursor"}, {"value", nullptr}});
  spec["params"] = params;
  return spec;
}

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

void ReportPage::AddLinkedVideo(const std::string& id, const std::string& mp4_base64, const VideoTimeline& timeline,
                                const std::string& caption_html) {
  if (!IsValidId(id)) throw std::invalid_argument("report video id '" + id + "' is not made of letters, digits, - and _");
  if (timeline.frames < 1 || !(timeline.fps > 0) || !(timeline.playback_fps > 0))
    throw std::invalid_argument("report video '" + id + "' has no frames or no frame rate");
  body_ += "<figure><video id=\"" + id + "\" muted playsinline preload=\"auto\" src=\"data:video/mp4;base64," + mp4_base64 +
           "\"></video><figcaption>" + caption_html + "<span class=\"clip-frame\"></span></figcaption></figure>\n";
  videos_.push_back({{"id", id}, {"frame0", timeline.frame0}, {"fps", timeline.fps}, {"playback_fps", timeline.playback_fps},
                     {"frames", timeline.frames}});
  has_video_ = true;
}

void ReportPage::AddPlayerControls() {
  body_ +=
      "<div class=\"player-controls\" id=\"skjump-controls\">"
      "<button id=\"skjump-back\" title=\"one frame back (left arrow; with Shift: ten)\">&#9664; frame</button>"
      "<button id=\"skjump-play\" title=\"play or pause (space)\">Play</button>"
      "<button id=\"skjump-forward\" title=\"one frame on (right arrow; with Shift: ten)\">frame &#9654;</button>"
      "<label>speed <select id=\"skjump-speed\" title=\"playing speed as a share of real time\">"
      "<option value=\"0.0625\">1/16</option><option value=\"0.125\" selected>1/8</option><option value=\"0.25\">1/4</option>"
      "<option value=\"0.5\">1/2</option><option value=\"1\">1 (real time)</option></select></label>"
      "<span id=\"skjump-time\" class=\"readout\"></span>"
      "<span class=\"keys\">&larr; &rarr; step a frame, space plays; click or drag on a plot to go to that instant</span></div>\n";
}

void ReportPage::AddTimeChart(const std::string& id, Json spec) {
  AddChart(id, WithCursorLayer(std::move(spec)));
  charts_.back().linked = true;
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
    charts.push_back({{"id", chart.id}, {"spec", chart.spec}, {"datasets", Json(std::vector<std::string>(names.begin(), names.end()))},
                      {"linked", chart.linked}});
  }

  std::string html;
  html.reserve(vega.size() + vega_lite.size() + vega_embed.size() + body_.size() + 4096);
  html += "<!DOCTYPE html>\n<html lang=\"en\"><head><meta charset=\"utf-8\">\n<title>" + EscapeHtml(title_) +
          "</title>\n<style>\n" + kStyle + "\n</style>\n";
  html += "<script>" + InlineScript(vega) + "</script>\n<script>" + InlineScript(vega_lite) + "</script>\n<script>" +
          InlineScript(vega_embed) + "</script>\n</head><body>\n";
  html += "<h1>" + EscapeHtml(heading_) + "</h1>\n";
  html += body_;
  html += "\n<p id=\"skjump-status\" hidden>rendering " + std::to_string(charts_.size()) + " charts&hellip;</p>\n";
  html += "<script>\nconst skjumpData = " + ScriptSafeJson(datasets_) + ";\nconst skjumpCharts = " + ScriptSafeJson(charts) +
          ";\nconst skjumpVideos = " + ScriptSafeJson(videos_) + ";\n" + kPlayer + kRunner + "</script>\n</body></html>\n";
  return html;
}

}  // namespace skjump
