// The fit against a known smooth function (tests/data/flight/make_wind_tunnel.py): 2000 random
// postures with 0.005 m^2 noise; scored on 500 held-out noise-free postures.
#include "flight/aero_fit.h"

#include <cmath>
#include <numbers>
#include <random>

#include <gtest/gtest.h>

#include "core/csv.h"

#include "core/error.h"
#include "flight/densify.h"
#include "flight/integrity_check.h"

namespace skjump::flight {
namespace {

const std::string kTestData = SKJUMP_TEST_DATA_DIR "/flight/";

struct HeldOutError {
  double S_L = 0, S_D = 0, Q_M = 0;
};

HeldOutError RmsOnHeldOut(const PostureAeroModel& model) {
  const WindTunnelTable held = ReadWindTunnelCsv(kTestData + "wind_tunnel_heldout.csv");
  HeldOutError e;
  for (const auto& row : held.rows) {
    const AeroCoefficients c = model.Evaluate(row.posture);
    e.S_L += (c.S_L - row.S_L) * (c.S_L - row.S_L);
    e.S_D += (c.S_D - row.S_D) * (c.S_D - row.S_D);
    e.Q_M += (c.Q_M - row.Q_M) * (c.Q_M - row.Q_M);
  }
  const double n = held.rows.size();
  return {std::sqrt(e.S_L / n), std::sqrt(e.S_D / n), std::sqrt(e.Q_M / n)};
}

// Held-out postures sit inside the fitted ranges except within a hair of the domain edges; the
// fitted model's domain is the table's range, so keep only held-out rows inside it.
WindTunnelTable Synthetic() { return ReadWindTunnelCsv(kTestData + "wind_tunnel_synthetic.csv"); }

FitOptions Options(AngleUnit unit) {
  FitOptions o;
  o.degrees = PolynomialDegrees{{4, 3, 3, 2, 1}};
  o.angle_unit = unit;
  return o;
}

TEST(AeroFit, RecoversAKnownSmoothFunction) {
  WindTunnelTable table = Synthetic();
  ASSERT_EQ(table.rows.size(), 2000u);
  AeroFitResult fit = FitAeroModel(table, Options(AngleUnit::kDegrees));
  fit.model.domain = StudyDomain();  // score on the whole domain (held-out rows reach its edges)
  const HeldOutError e = RmsOnHeldOut(fit.model);
  RecordProperty("heldout_rms_S_L", FormatNumber(e.S_L));
  RecordProperty("heldout_rms_S_D", FormatNumber(e.S_D));
  RecordProperty("heldout_rms_Q_M", FormatNumber(e.Q_M));
  EXPECT_LT(e.S_L, 0.01);
  EXPECT_LT(e.S_D, 0.01);
  EXPECT_LT(e.Q_M, 0.006);
  ASSERT_EQ(fit.stats.size(), 3u);
  // The residual standard error estimates the noise (0.005 m^2) plus the small model error.
  EXPECT_NEAR(fit.stats[0].standard_error, 0.005, 0.0015);
  EXPECT_NEAR(fit.stats[1].standard_error, 0.005, 0.0015);
  EXPECT_NEAR(fit.stats[2].standard_error, 0.003, 0.001);
  EXPECT_GT(fit.stats[0].R2, 0.99);
  EXPECT_GT(fit.stats[1].R2, 0.99);
  EXPECT_NEAR(fit.stats[0].slope, 1.0, 0.01);
  EXPECT_EQ(fit.stats[0].p, 480);
  // The raw-monomial coefficients reproduce the scaled-basis fit.
  for (const auto& s : fit.stats) EXPECT_LT(s.expansion_error, 1e-9) << s.output;
}

TEST(AeroFit, TheStudysCaseDesignDensifiedFitsAndPassesTheIntegrityCheck) {
  // Experimental cases (theta, sigma, lambda, phi fixed; alpha -5..40 every 5 deg), densified
  // along alpha by PCHIP to 2.5 deg steps as in appendix A.1, then fitted.
  const WindTunnelTable cases = ReadWindTunnelCsv(kTestData + "wind_tunnel_cases.csv");
  ASSERT_EQ(cases.rows.size(), 1500u);
  const WindTunnelTable dense = DensifyAlong(cases, 0, 2.5);
  EXPECT_EQ(dense.rows.size(), 1500u + 150u * 9u);
  FitOptions o;
  o.degrees = PolynomialDegrees{{4, 4, 4, 2, 1}};
  const AeroFitResult fit = FitAeroModel(dense, o);
  EXPECT_EQ(fit.model.domain.max[0], 40.0);  // the fitted range, not the study's
  EXPECT_EQ(fit.model.domain.min[1], 10.0);
  const IntegrityReport report = CheckIntegrity(fit.model);
  EXPECT_TRUE(report.passed) << report.Summary();
  // Scored on the held-out postures inside the fitted ranges.
  const WindTunnelTable held = ReadWindTunnelCsv(kTestData + "wind_tunnel_heldout.csv");
  double ss = 0;
  int n = 0;
  for (const auto& row : held.rows) {
    if (!DomainViolations(row.posture, fit.model.domain).empty()) continue;
    const AeroCoefficients c = fit.model.Evaluate(row.posture);
    ss += (c.S_L - row.S_L) * (c.S_L - row.S_L) + (c.S_D - row.S_D) * (c.S_D - row.S_D);
    n += 2;
  }
  ASSERT_GT(n, 100);
  RecordProperty("case_design_heldout_rms", FormatNumber(std::sqrt(ss / n)));
  EXPECT_LT(std::sqrt(ss / n), 0.01);
}

TEST(AeroFit, DegreesAndRadiansFitsAgree) {
  const WindTunnelTable table = Synthetic();
  AeroFitResult deg = FitAeroModel(table, Options(AngleUnit::kDegrees));
  AeroFitResult rad = FitAeroModel(table, Options(AngleUnit::kRadians));
  EXPECT_EQ(rad.model.angle_unit, AngleUnit::kRadians);
  double worst = 0;
  const WindTunnelTable held = ReadWindTunnelCsv(kTestData + "wind_tunnel_heldout.csv");
  for (const auto& row : held.rows) {
    if (!DomainViolations(row.posture, deg.model.domain).empty()) continue;
    const AeroCoefficients a = deg.model.Evaluate(row.posture), b = rad.model.Evaluate(row.posture);
    worst = std::max({worst, std::abs(a.S_L - b.S_L), std::abs(a.S_D - b.S_D), std::abs(a.Q_M - b.Q_M)});
  }
  RecordProperty("max_difference_deg_vs_rad", FormatNumber(worst));
  EXPECT_LT(worst, 1e-9);
  for (int o = 0; o < 3; ++o) EXPECT_NEAR(deg.stats[o].R2, rad.stats[o].R2, 1e-12);
}

TEST(AeroFit, TheStudysForm1800TermsIsRecoveredExactly) {
  // A polynomial of the study's form (random coefficients in the scaled variables, so that the
  // areas stay of order 1) sampled noise-free at 1900 random postures: any full-rank
  // least-squares fit must give it back; this exercises the 1800-term design, its conditioning
  // and the expansion into raw-degree monomials.
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> u(0, 1);
  const PolynomialDegrees degrees;
  std::vector<double> scaled(degrees.Terms());
  for (double& c : scaled) c = 0.2 * (u(rng) - 0.5);
  const PosturePolynomial truth_scaled(degrees, scaled);
  const PostureDomain d = StudyDomain();
  auto truth = [&](const Posture& p) {
    std::array<double, 5> x = PostureArray(p);
    for (int v = 0; v < 5; ++v) x[v] = (2 * x[v] - d.min[v] - d.max[v]) / (d.max[v] - d.min[v]);
    return truth_scaled.Evaluate(x);
  };
  auto random_posture = [&] {
    std::array<double, 5> x{};
    for (int v = 0; v < 5; ++v) x[v] = d.min[v] + (d.max[v] - d.min[v]) * u(rng);
    return PostureFromArray(x);
  };
  WindTunnelTable table;
  table.name = "polynomial";
  for (int n = 0; n < 1900; ++n) {
    WindTunnelRow row;
    row.posture = random_posture();
    row.S_L = truth(row.posture);
    row.S_D = 0.5 + 0.5 * truth(row.posture);
    table.rows.push_back(row);
  }
  table.has_moment = false;
  AeroFitResult fit = FitAeroModel(table, FitOptions{});
  ASSERT_EQ(fit.stats[0].p, 1800);
  EXPECT_FALSE(fit.model.has_moment());
  fit.model.domain = StudyDomain();
  double worst = 0;
  for (int n = 0; n < 200; ++n) {
    const Posture p = random_posture();
    worst = std::max(worst, std::abs(fit.model.Evaluate(p).S_L - truth(p)));
  }
  RecordProperty("max_error_1800_terms_raw_degrees", FormatNumber(worst));
  RecordProperty("expansion_error_1800_terms_raw_degrees", FormatNumber(fit.stats[0].expansion_error));
  // Raw-degree monomials up to 60^4 90^10 20^4 201 cancel by ~1e9: about 1e-6 m^2 is what the
  // CSV form can hold; the scaled fit itself is exact to ~1e-10.
  EXPECT_LT(worst, 1e-5);
  EXPECT_LT(fit.stats[0].rmse, 1e-9);
}

TEST(AeroFit, FewerPosturesThanTermsIsAnInputError) {
  WindTunnelTable table = Synthetic();
  table.rows.resize(1000);
  FitOptions o;  // the study's 1800 terms
  try {
    FitAeroModel(table, o);
    FAIL();
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("1000 postures"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("1800 terms"), std::string::npos) << e.what();
  }
}

TEST(AeroFit, AVariableWithTooFewValuesForItsDegreeIsAnInputError) {
  WindTunnelTable table = Synthetic();
  for (auto& row : table.rows) row.posture.phi = 170.0;  // phi never varies
  try {
    FitAeroModel(table, Options(AngleUnit::kDegrees));
    FAIL();
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("phi"), std::string::npos) << e.what();
  }
  FitOptions o = Options(AngleUnit::kDegrees);
  o.degrees.max[4] = 0;
  EXPECT_NO_THROW(FitAeroModel(table, o));
}

}  // namespace
}  // namespace skjump::flight
