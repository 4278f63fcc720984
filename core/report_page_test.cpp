#include "core/report_page.h"

#include <cstdlib>
#include <fstream>
#include <unistd.h>

#include <gtest/gtest.h>

#include "core/error.h"

namespace fs = std::filesystem;

namespace skjump {
namespace {

// Stand-in plotting libraries in a temporary folder, pointed to by $SKJUMP_JS for one test.
class FakeLibraries {
 public:
  explicit FakeLibraries(bool complete) : dir_(fs::temp_directory_path() / ("skjump_report_page_" + std::to_string(::getpid()))) {
    fs::remove_all(dir_);
    for (const char* name : {"vega", "vega-lite", "vega-embed"}) {
      fs::create_directories(dir_ / name / "build");
      if (!complete && std::string(name) == "vega-lite") continue;
      std::ofstream(dir_ / name / "build" / (std::string(name) + ".min.js")) << "var " << (name[4] ? "lib" : "v")
                                                                              << " = '</script><b>'; // " << name;
    }
    const char* old = std::getenv("SKJUMP_JS");
    had_old_ = old != nullptr;
    if (old) old_ = old;
    ::setenv("SKJUMP_JS", dir_.c_str(), 1);
  }
  ~FakeLibraries() {
    if (had_old_) {
      ::setenv("SKJUMP_JS", old_.c_str(), 1);
    } else {
      ::unsetenv("SKJUMP_JS");
    }
    fs::remove_all(dir_);
  }
  const fs::path& dir() const { return dir_; }

 private:
  fs::path dir_;
  std::string old_;
  bool had_old_ = false;
};

size_t Count(const std::string& text, const std::string& what) {
  size_t n = 0;
  for (size_t at = text.find(what); at != std::string::npos; at = text.find(what, at + 1)) ++n;
  return n;
}

// The JSON after "const <name> = " in the page's last script.
Json ScriptValue(const std::string& html, const std::string& name) {
  const std::string key = "const " + name + " = ";
  const size_t at = html.rfind(key);
  EXPECT_NE(at, std::string::npos) << name;
  if (at == std::string::npos) return Json();
  const size_t begin = at + key.size();
  return Json::parse(html.substr(begin, html.find(";\n", begin) - begin));
}

Json LineSpec(const std::string& dataset) {
  return {{"$schema", kVegaLiteSchema}, {"data", {{"name", dataset}}}, {"mark", "line"},
          {"encoding", {{"x", {{"field", "x"}, {"type", "quantitative"}}}, {"y", {{"field", "y"}, {"type", "quantitative"}}}}}};
}

TEST(ReportPage, ScriptSafeJsonHasNoAngleBracketAndKeepsTheValue) {
  const Json value = {{"name", "T.O'<b>&Co</script><!--"}, {"x", 1.5}};
  const std::string text = ScriptSafeJson(value);
  EXPECT_EQ(text.find('<'), std::string::npos);
  EXPECT_NE(text.find("T.O'\\u003cb>&Co\\u003c/script>\\u003c!--"), std::string::npos);
  EXPECT_EQ(Json::parse(text), value);
}

TEST(ReportPage, EscapesTheTitleAndInlinesTheLibrariesScriptSafe) {
  FakeLibraries libraries(true);
  ReportPage page("Jump of T.O'<b>&Co");
  page.AddHtml("<p>" + EscapeHtml("a < b & c") + "</p>");
  page.AddDataset("points", Json::array({{{"x", 1}, {"y", 2}, {"athlete", "</script><script>alert(1)</script>"}}}));
  page.AddDataset("unused", Json::array());
  page.AddChart("chart-a", LineSpec("points"));
  page.AddChart("chart_b", {{"layer", Json::array({LineSpec("points"), LineSpec("unused")})}});
  const std::string html = page.Render();
  EXPECT_NE(html.find("<title>Jump of T.O&#39;&lt;b&gt;&amp;Co</title>"), std::string::npos);
  EXPECT_NE(html.find("<h1>Jump of T.O&#39;&lt;b&gt;&amp;Co</h1>"), std::string::npos);
  EXPECT_EQ(html.find("<b>&"), std::string::npos);
  EXPECT_NE(html.find("<p>a &lt; b &amp; c</p>"), std::string::npos);
  // The three libraries inlined, each with its "</script" defused; the page's own scripts only.
  EXPECT_EQ(Count(html, "'<\\/script><b>'"), 3u);
  EXPECT_EQ(Count(html, "<script>"), 4u);
  EXPECT_EQ(Count(html, "</script>"), 4u);
  EXPECT_EQ(html.find("alert(1)</script>"), std::string::npos);
  EXPECT_EQ(html.find(" src="), std::string::npos);
  // Data and charts as parsed back from the script; each chart gets the datasets it names.
  const Json data = ScriptValue(html, "skjumpData");
  EXPECT_EQ(data["points"][0]["athlete"], "</script><script>alert(1)</script>");
  const Json charts = ScriptValue(html, "skjumpCharts");
  ASSERT_EQ(charts.size(), 2u);
  EXPECT_EQ(charts[0]["id"], "chart-a");
  EXPECT_EQ(charts[0]["datasets"], Json::array({"points"}));
  EXPECT_EQ(charts[1]["datasets"], Json::array({"points", "unused"}));
  EXPECT_NE(html.find("<div id=\"chart-a\" class=\"plot\"></div><div id=\"chart_b\" class=\"plot\"></div>"), std::string::npos);
}

TEST(ReportPage, StatusLineCountsTheChartsAndTheVideo) {
  FakeLibraries libraries(true);
  ReportPage page("t");
  page.AddDataset("d", Json::array());
  for (const char* id : {"c0", "c1", "c2"}) page.AddChart(id, LineSpec("d"));
  EXPECT_EQ(page.chart_count(), 3u);
  std::string html = page.Render();
  // Hidden: the status is for tests, not for readers.
  EXPECT_NE(html.find("<p id=\"skjump-status\" hidden>rendering 3 charts&hellip;</p>"), std::string::npos);
  EXPECT_EQ(ScriptValue(html, "skjumpCharts").size(), 3u);
  EXPECT_NE(html.find("'charts rendered ' + rendered + '/' + skjumpCharts.length"), std::string::npos);
  EXPECT_EQ(html.find("<video"), std::string::npos);
  page.AddVideo("overlay", "AAAA", 640);
  html = page.Render();
  EXPECT_NE(html.find("<video id=\"overlay\" controls muted playsinline width=\"640\" src=\"data:video/mp4;base64,AAAA\">"),
            std::string::npos);
  EXPECT_NE(html.find("document.querySelector('video')"), std::string::npos);
}

// A time chart gets the cursor layer (at the param the player sets) after its own; linked
// videos carry their timelines for the player.
TEST(ReportPage, TimeChartsHaveACursorAndLinkedVideosTheirTimeline) {
  FakeLibraries libraries(true);
  ReportPage page("t");
  page.AddDataset("d", Json::array());
  Json spec = LineSpec("d");
  spec["encoding"]["x"]["title"] = "time from the take-off (s)";
  spec["transform"] = Json::array({{{"filter", "isValid(datum.y)"}}});
  page.AddTimeChart("c0", spec);
  page.AddLinkedVideo("clip", "AAAA", {-0.4, 240, 120, 189}, "jump A");
  page.AddPlayerControls();
  EXPECT_THROW(page.AddLinkedVideo("bad", "AAAA", {0, 240, 240, 0}, "x"), std::invalid_argument);
  const std::string html = page.Render();
  const Json charts = ScriptValue(html, "skjumpCharts");
  ASSERT_EQ(charts.size(), 1u);
  EXPECT_TRUE(charts[0]["linked"].get<bool>());
  const Json& layers = charts[0]["spec"]["layer"];
  ASSERT_EQ(layers.size(), 2u);
  EXPECT_EQ(layers[0]["mark"], "line");
  EXPECT_EQ(layers[0]["transform"][0]["filter"], "isValid(datum.y)");  // the chart's own transform stays with its layer
  EXPECT_EQ(layers[1]["name"], "cursor");
  EXPECT_EQ(layers[1]["transform"][0]["calculate"], "skjump_cursor");
  EXPECT_EQ(layers[1]["encoding"]["x"]["title"], "time from the take-off (s)");
  EXPECT_EQ(charts[0]["spec"]["params"][0]["name"], "skjump_cursor");
  const Json videos = ScriptValue(html, "skjumpVideos");
  ASSERT_EQ(videos.size(), 1u);
  EXPECT_EQ(videos[0]["playback_fps"], 120.0);
  EXPECT_EQ(videos[0]["frames"], 189);
  EXPECT_NE(html.find("<figure><video id=\"clip\" muted playsinline"), std::string::npos);
  EXPECT_NE(html.find("id=\"skjump-speed\""), std::string::npos);
  EXPECT_NE(html.find("<option value=\"0.0625\">1/16</option>"), std::string::npos);
}

TEST(ReportPage, RefusesBadIdsAndUnknownDatasets) {
  FakeLibraries libraries(true);
  ReportPage page("t");
  EXPECT_THROW(page.AddChart("a\"b", LineSpec("d")), std::invalid_argument);
  EXPECT_THROW(page.AddChart("", LineSpec("d")), std::invalid_argument);
  page.AddChart("a", LineSpec("missing"));
  EXPECT_THROW(page.AddChart("a", LineSpec("missing")), std::invalid_argument);
  EXPECT_THROW(page.Render(), std::invalid_argument);
}

TEST(ReportPage, MissingLibraryIsAnInputErrorNamingTheFileAndTheFix) {
  FakeLibraries libraries(false);
  EXPECT_EQ(JavaScriptLibraryDirectory(), libraries.dir());
  ReportPage page("t");
  try {
    page.Render();
    FAIL() << "no error";
  } catch (const InputError& e) {
    EXPECT_EQ(e.file(), (libraries.dir() / "vega-lite" / "build" / "vega-lite.min.js").string());
    EXPECT_NE(e.fix().find("scripts/install-deps.sh"), std::string::npos);
  }
}

TEST(ReportPage, Base64OfFile) {
  const fs::path path = fs::temp_directory_path() / ("skjump_base64_" + std::to_string(::getpid()));
  for (const auto& [bytes, code] : std::vector<std::pair<std::string, std::string>>{
           {"", ""}, {"f", "Zg=="}, {"fo", "Zm8="}, {"foo", "Zm9v"}, {"foob", "Zm9vYg=="}, {std::string("\xff\x00\x10", 3), "/wAQ"}}) {
    std::ofstream(path, std::ios::binary) << bytes;
    EXPECT_EQ(Base64OfFile(path), code) << bytes;
  }
  fs::remove(path);
  EXPECT_THROW(Base64OfFile(path), InputError);
}

}  // namespace
}  // namespace skjump
