#include "flight/report_html.h"

#include <cmath>

#include <gtest/gtest.h>

#include "flight/flight_model.h"
#include "flight/hill_profile_io.h"
#include "flight/stick_figure.h"
#include "flight/time_function_aero_io.h"

namespace skjump::flight {
namespace {

size_t Count(const std::string& text, const std::string& what) {
  size_t n = 0;
  for (size_t at = text.find(what); at != std::string::npos; at = text.find(what, at + 1)) ++n;
  return n;
}

TEST(StickFigure, SegmentsFollowThePostureAndTheCentreOfMassIsTheCoG) {
  const Posture p{10, 60, 30, 5, 170};
  const StickFigure f = MakeStickFigure(p, -5.0, {3.0, -1.0});
  auto angle = [](Point2 a, Point2 b) { return std::atan2(b.y - a.y, b.x - a.x) * 180 / M_PI; };
  auto length = [](Point2 a, Point2 b) { return std::hypot(b.x - a.x, b.y - a.y); };
  EXPECT_NEAR(angle(f.ski_tail, f.ski_tip), 5.0, 1e-9);   // beta + alpha
  EXPECT_NEAR(angle(f.ankle, f.hip), 65.0, 1e-9);         // + theta
  EXPECT_NEAR(angle(f.hip, f.shoulder), 35.0, 1e-9);      // - sigma
  EXPECT_NEAR(length(f.ski_tail, f.ski_tip), 2.56, 1e-12); // Table 6
  EXPECT_NEAR(length(f.ankle, f.hip), 0.86, 1e-12);
  // Centre of mass of the Table 6 masses at their segment centres = the given CoG.
  const double m[] = {6.1, 4.0, 6.0, 12.6, 31.3, 5.7, 6.4};
  auto lerp = [](Point2 a, Point2 b, double w) { return Point2{a.x + (b.x - a.x) * w, a.y + (b.y - a.y) * w}; };
  const Point2 c[] = {lerp(f.ski_tail, f.ski_tip, 1.08 / 2.56), f.ankle, lerp(f.knee, f.ankle, 0.19 / 0.43),
                      lerp(f.hip, f.knee, 0.19 / 0.43), lerp(f.hip, f.shoulder, 0.5), lerp(f.shoulder, f.head, 0.5),
                      lerp(f.shoulder, f.hand, 0.31 / 0.58)};
  double M = 0, x = 0, y = 0;
  for (int i = 0; i < 7; ++i) {
    M += m[i];
    x += m[i] * c[i].x;
    y += m[i] * c[i].y;
  }
  EXPECT_NEAR(M, 72.1, 1e-12);
  EXPECT_NEAR(x / M, 3.0, 1e-12);
  EXPECT_NEAR(y / M, -1.0, 1e-12);
}

TEST(ReportHtml, EscapesTextAndDrawsElevenStickPictures) {
  EXPECT_EQ(EscapeHtml("<a href=\"x\">&'"), "&lt;a href=&quot;x&quot;&gt;&amp;&#39;");
  const HillProfile hill = LoadHillProfile("okurayama_k120");
  const FlightModelSpec spec = LoadFlightModel("hip_small");
  const Trajectory tr = SimulateFlight(
      spec.initial,
      TimeFunctionAeroAt(TimeFunctionAero::FromPhases(ReadImpliedAreaPhases(ThesisImpliedAreasPath(), spec.implied_areas_model),
                                                      PhaseReading::kPhaseMeans)),
      hill);
  SimulationReport report;
  report.title = "flight <script>alert(1)</script>";
  report.trajectory = &tr;
  report.hill = &hill;
  report.posture = spec.posture;
  report.notes = {"a & b"};
  const std::string html = SimulationReportHtml(report);
  EXPECT_EQ(html.find("<script>"), std::string::npos);
  EXPECT_NE(html.find("&lt;script&gt;"), std::string::npos);
  EXPECT_NE(html.find("a &amp; b"), std::string::npos);
  EXPECT_EQ(Count(html, "<circle"), 11u + 1u);  // 0.0 .. 1.0 s, and the landing mark
  EXPECT_EQ(Count(html, "stroke:#c33;stroke-width:2'"), 11u);  // one leg per picture
}

}  // namespace
}  // namespace skjump::flight
