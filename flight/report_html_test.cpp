#include "flight/report_html.h"

#include <cmath>

#include <gtest/gtest.h>

#include "core/report_page_testing.h"
#include "flight/flight_model.h"
#include "flight/hill_profile_io.h"
#include "flight/stick_figure.h"
#include "flight/time_function_aero_io.h"

namespace skjump::flight {
namespace {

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

TEST(ReportHtml, EscapesTextAndDrawsElevenStickPicturesWithVegaLite) {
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
  report.comparison = {{"t (s)", "DCGx"}, {"0.2 <x>", "1"}};
  const std::string html = SimulationReportHtml(report);
  EXPECT_EQ(html.find("<script>alert(1)"), std::string::npos);
  EXPECT_NE(html.find("<h1>flight &lt;script&gt;alert(1)&lt;/script&gt;</h1>"), std::string::npos);
  EXPECT_NE(html.find("a &amp; b"), std::string::npos);
  EXPECT_NE(html.find("0.2 &lt;x&gt;"), std::string::npos);
  // The page's own part (between the inlined libraries and its data script) draws no SVG: the
  // charts are drawn by Vega-Lite in the browser.
  const size_t body = html.find("</head><body>");
  ASSERT_NE(body, std::string::npos);
  EXPECT_EQ(html.substr(body, html.rfind("<script>") - body).find("<svg"), std::string::npos);

  const Json charts = ScriptValue(html, "skjumpCharts");
  ASSERT_EQ(charts.size(), 2u);
  EXPECT_EQ(charts[0]["id"], "flight-sticks");
  EXPECT_EQ(charts[1]["id"], "flight-path");
  // Equal scales: metres per pixel the same on both axes.
  for (const Json& chart : charts) {
    const Json& spec_json = chart["spec"];
    const Json& x = spec_json["layer"][0]["encoding"]["x"]["scale"]["domain"];
    const Json& y = spec_json["layer"][0]["encoding"]["y"]["scale"]["domain"];
    const double x_scale = spec_json["width"].get<double>() / (x[1].get<double>() - x[0].get<double>());
    const double y_scale = spec_json["height"].get<double>() / (y[1].get<double>() - y[0].get<double>());
    EXPECT_NEAR(x_scale / y_scale, 1.0, 0.01) << chart["id"];
  }

  // One picture of five segments every 0.1 s from 0 to 1 s, placed on the simulated CoG.
  const Json data = ScriptValue(html, "skjumpData");
  const Json& sticks = data["sticks"];
  ASSERT_EQ(sticks.size(), 11u * 5u);
  EXPECT_EQ(sticks, StickPictureRows(report));
  for (int n = 0; n <= 10; ++n) {
    const double t = n * 0.1;
    int segments = 0;
    for (const Json& row : sticks)
      if (std::abs(row["t"].get<double>() - t) < 1e-9) ++segments;
    EXPECT_EQ(segments, 5) << t;
    const TrajectoryPoint& p = tr.At(t);
    const StickFigure f = MakeStickFigure(spec.posture.At(t), p.beta, {p.CGx, p.CGy});
    const Json& leg = sticks[static_cast<size_t>(5 * n + 1)];
    EXPECT_EQ(leg["segment"], "leg");
    EXPECT_NEAR(leg["x"].get<double>(), f.ankle.x, 1e-9);
    EXPECT_NEAR(leg["y2"].get<double>(), f.hip.y, 1e-9);
    EXPECT_NEAR(data["cog_marks"][static_cast<size_t>(n)]["x"].get<double>(), p.CGx, 1e-9);
  }
  ASSERT_EQ(data["landing"].size(), 1u);
  EXPECT_NEAR(data["landing"][0]["x"].get<double>(), tr.landing.x, 1e-12);
  EXPECT_NEAR(data["path"].back()["y"].get<double>(), tr.landing.y, 1e-12);

  // Without a posture: the CoG marks only.
  report.posture.reset();
  EXPECT_TRUE(StickPictureRows(report).empty());
  EXPECT_EQ(ScriptValue(SimulationReportHtml(report), "skjumpData")["cog_marks"].size(), 11u);
}

}  // namespace
}  // namespace skjump::flight
