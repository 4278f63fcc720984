#include "analysis/report_html.h"

#include <gtest/gtest.h>

#include "core/report_page_testing.h"

namespace skjump {
namespace {

TEST(ReportHtml, EscapesUserText) {
  EXPECT_EQ(EscapeHtml("<b>\"A&B\"</b>'"), "&lt;b&gt;&quot;A&amp;B&quot;&lt;/b&gt;&#39;");
}

TEST(ReportHtml, AthleteNameAndDataCannotBreakOutOfThePage) {
  TrialReportInput input;
  input.results = {{"trial", {{"athlete", {{"name", "<script>alert(1)</script>"}}}}},
                   {"takeoff_posture", {{"epsilon", 126.04}, {"t", 0.0}}}};
  input.series = {{"frames", Json::array({{{"t", 0.0}, {"distance", 0.0}, {"hip", 90.0}, {"note", "</script><b>"}}})}};
  const std::string html = RenderTrialReport(input);
  EXPECT_EQ(html.find("<script>alert(1)"), std::string::npos);
  EXPECT_NE(html.find("&lt;script&gt;alert(1)&lt;/script&gt;"), std::string::npos);
  EXPECT_EQ(html.find("</script><b>"), std::string::npos);
  EXPECT_NE(html.find("126.0"), std::string::npos);
}

TEST(ReportHtml, SaysHowTheKinematicsWereObtained) {
  TrialReportInput input;
  input.results = {{"trial", {{"athlete", {{"name", "A"}}}}},
                   {"takeoff_posture", nullptr},
                   {"kinematics",
                    {{"filter", {{"mode", "auto"}, {"median_cutoff", 20.84}, {"split_at_takeoff_frame", 124}}},
                     {"completed", {{"ankle", {{"frames", 2}, {"first", 123}, {"last", 124}, {"method", "knee-toe circles"}}},
                                    {"ski_tip", {{"frames", 0}, {"method", "rigid ski group (toe, ski_tail)"}}}}},
                     {"gaps", Json::array()}}}};
  input.series = {{"frames", Json::array()}};
  const std::string html = RenderTrialReport(input);
  EXPECT_NE(html.find("Winter's residual analysis (median 20.8 Hz)"), std::string::npos);
  EXPECT_NE(html.find("filtered apart from frame 124"), std::string::npos);
  EXPECT_NE(html.find("ankle completed in 2 frames (123-124) from the knee-toe circles"), std::string::npos);
  EXPECT_EQ(html.find("ski_tip completed"), std::string::npos);  // nothing to complete: not mentioned
}

// The calibration image with its origin and axes is a figure of the report (when there is one).
TEST(ReportHtml, ShowsTheCalibrationImageWithOriginAndAxes) {
  TrialReportInput input;
  input.results = {{"trial", {{"athlete", {{"name", "A"}}}}}, {"takeoff_posture", nullptr},
                   {"calibration", {{"points", 16}, {"rms_px", 0.02}, {"max_px", 0.05}, {"rms_mm", 0.4}, {"max_mm", 1.0}}}};
  input.series = {{"frames", Json::array()}};
  EXPECT_EQ(RenderTrialReport(input).find("Calibration: origin and axes"), std::string::npos);
  input.calibration_image_base64 = "iVBORw0KGgo=";
  const std::string html = RenderTrialReport(input);
  EXPECT_NE(html.find("<img alt=\"calibration image with the world origin and axes\" width=\"640\" src=\"data:image/png;base64,iVBORw0KGgo=\">"),
            std::string::npos);
  EXPECT_NE(html.find("<figcaption>Calibration: origin and axes."), std::string::npos);
}

}  // namespace
}  // namespace skjump

namespace skjump {
namespace {

// Every posture row names the quantity in plain words with symbol and unit, the definition on
// hover, rounded as the unit says; the video's frames lie on the time axis from the take-off.
TEST(ReportHtml, NamesUnitsRoundingAndTheVideosTimeline) {
  TrialReportInput input;
  input.results = {{"trial", {{"athlete", {{"name", "A"}, {"height", 1.75}}}}},
                   {"takeoff_posture", {{"epsilon", 126.04}, {"Vx", 23.5449}, {"CGy", 0.7214}, {"t", 0.002}, {"frame", 123.8}}},
                   {"force", {{"Fmax1", 16.4}}}};
  input.series = {{"frames", Json::array({{{"t", 0.0}, {"hip", 90.0}}})},
                  {"video", {{"frame0_time", -0.5}, {"fps", 240.0}, {"playback_fps", 120.0}, {"frames", 189}}}};
  input.overlay_video_base64 = "AAAA";
  const std::string html = RenderTrialReport(input);
  EXPECT_NE(html.find("<tr data-key=\"epsilon\"><th title=\"hip angle (trunk to leg) ε (deg): angle shoulder–hip–ankle"), std::string::npos);
  EXPECT_NE(html.find(">hip angle (trunk to leg) ε (deg)</th><td>126.0</td>"), std::string::npos);
  EXPECT_NE(html.find(">horizontal CoG velocity Vx (m/s)</th><td>23.54</td>"), std::string::npos);
  EXPECT_NE(html.find(">vertical CoG position CGy (mm)</th><td>721</td>"), std::string::npos);
  EXPECT_NE(html.find(">body height (m)</th><td>1.75</td>"), std::string::npos);
  EXPECT_NE(html.find(">peak force on the transition curve Fmax1 (N/kg)</th><td>16.40</td>"), std::string::npos);
  EXPECT_NE(html.find("<section id=\"quantities\">"), std::string::npos);
  EXPECT_NE(html.find("<p id=\"skjump-status\" hidden>"), std::string::npos);
  const Json videos = ScriptValue(html, "skjumpVideos");
  ASSERT_EQ(videos.size(), 1u);
  EXPECT_NEAR(videos[0]["frame0"].get<double>(), -0.502, 1e-12);  // frame 0 at -0.5 s on the trial clock, take-off at 0.002 s
  EXPECT_EQ(videos[0]["playback_fps"], 120.0);
  const Json data = ScriptValue(html, "skjumpData");
  EXPECT_NEAR(data["frames"][0]["time"].get<double>(), -0.002, 1e-9);
  for (const Json& chart : ScriptValue(html, "skjumpCharts"))
    if (chart["linked"].get<bool>()) {
      EXPECT_EQ(chart["spec"]["layer"][0]["encoding"]["x"]["title"], "time from the take-off t (s)");
    }
}

}  // namespace
}  // namespace skjump
