#include "flight/integrity_check.h"

#include <gtest/gtest.h>

#include "flight/aero_model_io.h"

namespace skjump::flight {
namespace {

// A plausible linear model: S_L = 0.2 + 0.012 alpha, S_D = 0.35 + 0.008 alpha + 0.001 theta.
PostureAeroModel Plausible(double drag_slope = 0.008) {
  const PolynomialDegrees d{{1, 1, 0, 0, 0}};
  PostureAeroModel m;
  m.S_L = PosturePolynomial::FromTerms(d, {{{0, 0, 0, 0, 0}, 0.2}, {{1, 0, 0, 0, 0}, 0.012}});
  m.S_D = PosturePolynomial::FromTerms(d, {{{0, 0, 0, 0, 0}, 0.35}, {{1, 0, 0, 0, 0}, drag_slope}, {{0, 1, 0, 0, 0}, 0.001}});
  return m;
}

const IntegrityCriterion& Criterion(const IntegrityReport& r, const std::string& id) {
  for (const auto& c : r.criteria)
    if (c.id == id) return c;
  throw std::runtime_error("no criterion " + id);
}

TEST(IntegrityCheck, PrintedThesisTablesFailWithTheFigures) {
  const LoadedAeroModel loaded = LoadAeroModel(ResolveAeroModelFolder("thesis-printed"));
  const IntegrityReport report = CheckIntegrity(loaded.model);
  EXPECT_FALSE(report.passed);
  EXPECT_FALSE(Criterion(report, "negative_drag").passed());
  EXPECT_FALSE(Criterion(report, "area_bound").passed());
  EXPECT_FALSE(Criterion(report, "drag_falls_with_alpha").passed());
  // Fig. 37's posture (theta 75, sigma 70, lambda 0, phi 170): S_D = -0.148 m^2 at alpha 10.
  bool found = false;
  for (const auto& [p, v] : report.figure37)
    if (p.alpha == 10.0) {
      found = true;
      EXPECT_NEAR(v.S_D, -0.148, 0.001);
    }
  EXPECT_TRUE(found);
  EXPECT_NE(report.Summary().find("FAILED"), std::string::npos);
  EXPECT_EQ(report.grid_points, 14 * 10 * 10 * 5 * 3);
}

TEST(IntegrityCheck, APlausibleModelPasses) {
  const IntegrityReport report = CheckIntegrity(Plausible());
  EXPECT_TRUE(report.passed) << report.Summary();
  EXPECT_EQ(report.Summary(), "PASSED");
  EXPECT_GT(report.typical_points, 100);
}

TEST(IntegrityCheck, DragFallingWithAlphaFails) {
  const IntegrityReport report = CheckIntegrity(Plausible(-0.005));  // 0.025 m^2 less per 5 deg
  EXPECT_FALSE(report.passed);
  const auto& falling = Criterion(report, "drag_falls_with_alpha");
  EXPECT_GT(falling.failed_typical, 0);
  ASSERT_FALSE(falling.worst_typical.empty());
  EXPECT_NE(falling.worst_typical.front().detail.find("S_D falls"), std::string::npos);
  EXPECT_TRUE(Criterion(report, "area_bound").passed());
}

TEST(IntegrityCheck, AreaAboveTwoSquareMetresFails) {
  PostureAeroModel m = Plausible();
  const PolynomialDegrees d{{1, 1, 0, 0, 0}};
  m.S_L = PosturePolynomial::FromTerms(d, {{{0, 0, 0, 0, 0}, 0.2}, {{0, 1, 0, 0, 0}, 0.025}});  // 2.45 m^2 at theta 90
  const IntegrityReport report = CheckIntegrity(m);
  const auto& area = Criterion(report, "area_bound");
  EXPECT_GT(area.failed_grid, 0);
  ASSERT_FALSE(area.worst_grid.empty());
  EXPECT_EQ(area.worst_grid.front().posture.theta, 90.0);
}

}  // namespace
}  // namespace skjump::flight
