#include "analysis/report_html.h"

#include <gtest/gtest.h>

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

}  // namespace
}  // namespace skjump
