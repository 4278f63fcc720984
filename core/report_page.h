#pragma once
// The one builder of skjump's HTML reports (analyze's report.html, simulate --report, aero-fit's
// residuals.html, study's report.html): a self-contained page that opens offline. It holds the
// house style (CSS), the sections the caller wrote, and Vega-Lite charts drawn by the vega,
// vega-lite and vega-embed libraries (installed from npm by scripts/install-deps.sh), which are
// inlined into the page. Chart data are named datasets stored once in the page; a chart spec
// refers to one with "data": {"name": "<dataset>"}.
//
// A hidden status element (<p id="skjump-status" hidden>, not shown to readers) reports "charts
// rendered R/N" (and "; video <state>" when the page holds a video element, "; failed: ..." when
// a chart did not render), so that a headless browser test can see that every chart rendered.
//
// Linked videos: videos added with AddLinkedVideo share one instant on the page's time axis
// (e.g. seconds from the take-off), shown by every one of them and by a cursor (a red rule) on
// every chart added with AddTimeChart. The player's controls (AddPlayerControls) play and pause,
// step one frame (buttons and the arrow keys), set the speed (1/16 to 1 of real time); a click or
// a drag on a time chart seeks every video to that instant. The first linked video leads; the
// others follow it, each at its own frame of the same instant (or held at its first or last
// frame when the instant is outside its clip).
//
// Escaping: the caller escapes every text it puts into HTML sections (core/html_escape.h); the
// page escapes the title; chart specs and datasets are JSON written script-safe ("<" as \u003c,
// so no "</script>" or "<!--" can appear inside the script block); vega draws text as SVG text.
#include <filesystem>
#include <string>
#include <vector>

#include "core/html_escape.h"
#include "core/json_file.h"

namespace skjump {

// The folder holding vega/, vega-lite/ and vega-embed/ (npm's node_modules): $SKJUMP_JS when
// set, else PREFIX/share/skjump/js beside an installed executable, else the source tree's
// third_party/node_modules (core/data_path.h, LocateRuntimeFolder).
std::filesystem::path JavaScriptLibraryDirectory();

// Base64 of a file's bytes (for inlining a video). InputError when the file cannot be read.
std::string Base64OfFile(const std::filesystem::path& path);

// JSON text safe inside a <script> element: every '<' is written as \u003c (still valid JSON,
// the same value).
std::string ScriptSafeJson(const Json& value);

// The Vega-Lite schema URL the charts name (documentation only: nothing is fetched).
inline constexpr const char* kVegaLiteSchema = "https://vega.github.io/schema/vega-lite/v6.json";

// Where a video's frames lie on the page's time axis.
struct VideoTimeline {
  double frame0 = 0;        // s on the page's time axis of frame 0
  double fps = 0;           // frames per second of the recording (frame n at frame0 + n / fps)
  double playback_fps = 0;  // frames per second the file plays at (fps / slow motion)
  int frames = 0;
};

class ReportPage {
 public:
  // `title`: plain text for <title> and the <h1> heading (`heading` when not empty).
  explicit ReportPage(std::string title, std::string heading = "");

  // Appends HTML as it is: every text in it is already escaped by the caller.
  void AddHtml(const std::string& html);
  // A dataset (array of row objects) for the charts; one of the same name is replaced.
  void AddDataset(const std::string& name, Json rows);
  // A Vega-Lite chart drawn here, in <div id="<id>" class="plot">. `id`: letters, digits, '-'
  // and '_' (std::invalid_argument otherwise, or when the id is used twice).
  void AddChart(const std::string& id, Json spec);
  // An MP4 video element (base64 of the file), reported in the status line.
  void AddVideo(const std::string& id, const std::string& mp4_base64, int width);
  // A video on the page's time axis in a <figure> with `caption_html` (escaped by the caller)
  // and the frame it shows. std::invalid_argument for a bad id or a timeline without frames.
  void AddLinkedVideo(const std::string& id, const std::string& mp4_base64, const VideoTimeline& timeline,
                      const std::string& caption_html);
  // The controls of the linked videos (play/pause, frame step, speed, the instant shown), here.
  void AddPlayerControls();
  // A chart whose x axis is the page's time axis: AddChart with a cursor layer at the videos'
  // instant (the spec's x scale should have a fixed domain: the cursor is clipped to it) and
  // seeking on a click or drag.
  void AddTimeChart(const std::string& id, Json spec);

  size_t chart_count() const { return charts_.size(); }

  // The page. Throws InputError naming the missing file when a plotting library is not
  // installed; std::invalid_argument when a chart names a dataset that was not added.
  std::string Render() const;

 private:
  struct Chart {
    std::string id;
    Json spec;
    bool linked = false;
  };
  std::string title_, heading_, body_;
  Json datasets_ = Json::object();
  std::vector<Chart> charts_;
  bool has_video_ = false;
  Json videos_ = Json::array();  // the linked videos' ids and timelines
};

}  // namespace skjump
