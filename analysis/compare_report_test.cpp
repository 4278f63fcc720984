#include "analysis/compare_report.h"

#include <fstream>
#include <unistd.h>

#include <gtest/gtest.h>

#include "core/error.h"
#include "core/report_page_testing.h"

namespace fs = std::filesystem;

namespace skjump {
namespace {

ComparedJump Jump(const std::string& label, double epsilon, double takeoff_t) {
  ComparedJump jump;
  jump.folder = "/results/" + label;
  jump.label = label;
  jump.results = {{"takeoff_posture", {{"epsilon", epsilon}, {"Vx", 23.5}, {"t", takeoff_t}}}, {"quality", Json::array()}};
  jump.series = {{"frames", Json::array({{{"t", takeoff_t}, {"epsilon", epsilon}}, {{"t", takeoff_t + 0.1}, {"epsilon", epsilon + 10}}})},
                 {"video", {{"frame0_time", -0.5}, {"fps", 240.0}, {"playback_fps", 240.0}, {"frames", 189}}}};
  jump.video_base64 = "AAAA";
  return jump;
}

// Values side by side with the difference from the first jump (as shown), one video per jump
// with its frames on the shared time axis (from each jump's own take-off), repeated labels told apart.
TEST(CompareReport, SideBySideWithDifferencesAndVideosAtTheTakeoff) {
  const std::string html = RenderComparisonReport({Jump("A", 126.04, 0.0), Jump("A", 128.26, 0.01)});
  EXPECT_NE(html.find("<tr data-key=\"epsilon\">"), std::string::npos);
  EXPECT_NE(html.find("</th><td>126.0</td><td>128.3</td><td>+2.3</td></tr>"), std::string::npos) << html.substr(html.find("data-key=\"epsilon\""), 400);
  EXPECT_NE(html.find("</th><td>23.50</td><td>23.50</td><td>0.00</td></tr>"), std::string::npos);  // no "+0.00"
  EXPECT_NE(html.find("A (2)"), std::string::npos);
  const Json videos = ScriptValue(html, "skjumpVideos");
  ASSERT_EQ(videos.size(), 2u);
  EXPECT_NEAR(videos[0]["frame0"].get<double>(), -0.5, 1e-12);
  EXPECT_NEAR(videos[1]["frame0"].get<double>(), -0.51, 1e-12);
  const Json data = ScriptValue(html, "skjumpData");
  EXPECT_EQ(data["frames"].size(), 4u);
  EXPECT_EQ(data["frames"][2]["jump"], "A (2)");
  EXPECT_NEAR(data["frames"][2]["time"].get<double>(), 0.0, 1e-12);
  EXPECT_THROW(RenderComparisonReport({Jump("A", 1, 0)}), std::invalid_argument);
}

TEST(CompareReport, AFolderThatIsNotAnAnalysisIsAnInputErrorNamingIt) {
  const fs::path dir = fs::temp_directory_path() / ("skjump_compare_" + std::to_string(::getpid()));
  fs::create_directories(dir);
  std::ofstream(dir / "results.json") << "{}";
  try {
    LoadComparedJump(dir);
    FAIL() << "no error";
  } catch (const InputError& e) {
    EXPECT_EQ(e.file(), dir.string());
    EXPECT_NE(std::string(e.what()).find("plot_data.json"), std::string::npos);
    EXPECT_NE(e.fix().find("skjump analyze"), std::string::npos);
  }
  EXPECT_THROW(LoadComparedJump(dir / "missing"), InputError);
  fs::remove_all(dir);
}

}  // namespace
}  // namespace skjump
