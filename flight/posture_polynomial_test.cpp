// Tests of the polynomial machinery against an independent exact sum (Python fractions,
// tests/data/flight/make_printed_sums.py) of the printed thesis tables.
#include "flight/posture_polynomial.h"

#include <cmath>
#include <random>

#include <gtest/gtest.h>

#include "core/csv.h"
#include "core/error.h"
#include "flight/aero_model_io.h"

namespace skjump::flight {
namespace {

const std::string kTestData = SKJUMP_TEST_DATA_DIR "/flight/";

TEST(PosturePolynomial, PrintedTablesLoadWithAll1800Terms) {
  const LoadedAeroModel loaded = LoadAeroModel(ResolveAeroModelFolder("thesis-printed"));
  EXPECT_EQ(loaded.terms_in_files[0], 1800);
  EXPECT_EQ(loaded.terms_in_files[1], 1800);
  EXPECT_EQ(loaded.terms_in_files[2], 1800);
  EXPECT_EQ(loaded.model.S_L.degrees(), PolynomialDegrees{});
  EXPECT_EQ(loaded.model.S_L.coefficients().size(), 1800u);
  // Spot check against the CSV's first rows (seed order: i,j,k,l,m with m fastest).
  EXPECT_DOUBLE_EQ(loaded.model.S_L.Coefficient({0, 0, 0, 0, 0}), 2.29082801627E-01);
  EXPECT_DOUBLE_EQ(loaded.model.S_L.Coefficient({0, 0, 0, 1, 1}), 4.95929614963E-03);
}

TEST(PosturePolynomial, EvaluationEqualsExactSumOfTheCsvTerms) {
  const LoadedAeroModel loaded = LoadAeroModel(ResolveAeroModelFolder("thesis-printed"));
  const CsvTable reference = CsvTable::Read(kTestData + "printed_sums.csv");
  ASSERT_EQ(reference.rows(), 10u);
  const PosturePolynomial* polys[3] = {&loaded.model.S_L, &loaded.model.S_D, &*loaded.model.Q_M};
  const char* names[3] = {"SL", "SD", "QM"};
  double worst_scaled = 0;
  for (size_t r = 0; r < reference.rows(); ++r) {
    std::array<double, 5> x{};
    for (int v = 0; v < 5; ++v) x[v] = reference.Number(r, v);
    for (int o = 0; o < 3; ++o) {
      const double exact = reference.Number(r, reference.Column(names[o]));
      const double scale = reference.Number(r, reference.Column(std::string(names[o]) + "_abs"));
      const double value = polys[o]->Evaluate(x);
      // Relative to the sum of |terms| (the conditioning of the sum): 1e-12.
      EXPECT_LE(std::abs(value - exact), 1e-12 * scale) << names[o] << " row " << r;
      worst_scaled = std::max(worst_scaled, std::abs(value - exact) / scale);
      // The absolute-term sum itself is computed right too.
      EXPECT_NEAR(polys[o]->AbsoluteTermSum(x), scale, 1e-12 * scale);
      // Where the sum is well conditioned (|value| >= 1e-4 of the term scale), relative to the value.
      if (std::abs(exact) >= 1e-4 * scale) {
        EXPECT_LE(std::abs(value - exact), 1e-12 * std::abs(exact) + 1e-300) << names[o] << " row " << r;
      }
    }
  }
  RecordProperty("worst_error_relative_to_abs_term_sum", FormatNumber(worst_scaled));
  EXPECT_LT(worst_scaled, 1e-14);
}

TEST(PosturePolynomial, Figure37PostureGivesNegativeDragAsPrinted) {
  const LoadedAeroModel loaded = LoadAeroModel(ResolveAeroModelFolder("thesis-printed"));
  const AeroCoefficients c = loaded.model.EvaluateInsideDomain({10, 75, 70, 0, 170});
  EXPECT_NEAR(c.S_D, -0.148, 0.001);
  EXPECT_NEAR(loaded.model.EvaluateInsideDomain({45, 75, 70, 0, 170}).S_D, 4.4977, 0.001);
}

TEST(PosturePolynomial, NaiveAndFastAgree) {
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> u(-1, 1);
  PolynomialDegrees degrees{{2, 3, 1, 2, 1}};
  std::vector<double> c(degrees.Terms());
  for (double& v : c) v = u(rng);
  const PosturePolynomial p(degrees, c);
  for (int n = 0; n < 20; ++n) {
    const std::array<double, 5> x{u(rng) * 3, u(rng) * 3, u(rng) * 3, u(rng) * 3, u(rng) * 3};
    EXPECT_NEAR(p.Evaluate(x), p.EvaluateNaive(x), 1e-12 * p.AbsoluteTermSum(x));
  }
}

TEST(PosturePolynomial, GradientIsExact) {
  // P = 2 + 3 a^2 t - a t^2 s^3 + 0.5 l^4 f  (degrees 2,2,3,4,1)
  const PolynomialDegrees degrees{{2, 2, 3, 4, 1}};
  const PosturePolynomial p = PosturePolynomial::FromTerms(
      degrees, {{{0, 0, 0, 0, 0}, 2.0}, {{2, 1, 0, 0, 0}, 3.0}, {{1, 2, 3, 0, 0}, -1.0}, {{0, 0, 0, 4, 1}, 0.5}});
  const std::array<double, 5> x{1.5, -2.0, 0.7, 1.3, 3.0};
  const auto [a, t, s, l, f] = x;
  EXPECT_DOUBLE_EQ(p.Evaluate(x), 2 + 3 * a * a * t - a * t * t * s * s * s + 0.5 * l * l * l * l * f);
  const auto g = p.Gradient(x);
  EXPECT_NEAR(g[0], 6 * a * t - t * t * s * s * s, 1e-12);
  EXPECT_NEAR(g[1], 3 * a * a - 2 * a * t * s * s * s, 1e-12);
  EXPECT_NEAR(g[2], -3 * a * t * t * s * s, 1e-12);
  EXPECT_NEAR(g[3], 2 * l * l * l * f, 1e-12);
  EXPECT_NEAR(g[4], 0.5 * l * l * l * l, 1e-12);
}

TEST(PosturePolynomial, GradientOfPrintedTablesMatchesFiniteDifferences) {
  const LoadedAeroModel loaded = LoadAeroModel(ResolveAeroModelFolder("thesis-printed"));
  const Posture posture{12.0, 55.0, 35.0, 5.0, 180.0};
  const AeroPartials partials = loaded.model.Partials(posture);
  for (int v = 0; v < 5; ++v) {
    const double h = 1e-3;
    Posture plus = posture, minus = posture;
    SetPostureValue(plus, v, PostureValue(posture, v) + h);
    SetPostureValue(minus, v, PostureValue(posture, v) - h);
    const double fd = (loaded.model.EvaluateInsideDomain(plus).S_D - loaded.model.EvaluateInsideDomain(minus).S_D) / (2 * h);
    // Central difference error O(h^2 f''') plus rounding of a badly conditioned sum: relative 1e-4.
    EXPECT_NEAR(partials.dS_D[v], fd, 1e-4 * std::abs(fd) + 1e-3) << PostureVariableNames()[v];
  }
}

TEST(PosturePolynomial, TermsRoundTripInCsvOrder) {
  const PolynomialDegrees degrees{{1, 2, 0, 1, 1}};
  std::vector<double> c(degrees.Terms());
  for (size_t i = 0; i < c.size(); ++i) c[i] = double(i);
  const PosturePolynomial p(degrees, c);
  const auto terms = p.Terms();
  ASSERT_EQ(terms.size(), c.size());
  EXPECT_EQ(terms[1].powers, (std::array<int, 5>{0, 0, 0, 0, 1}));
  EXPECT_EQ(terms[2].powers, (std::array<int, 5>{0, 0, 0, 1, 0}));
  for (const auto& term : terms) EXPECT_EQ(p.Coefficient(term.powers), term.value);
  EXPECT_THROW(PosturePolynomial::FromTerms(degrees, {{{2, 0, 0, 0, 0}, 1.0}}), std::invalid_argument);
}

TEST(PosturePolynomial, ParseDegrees) {
  EXPECT_EQ(ParseDegrees("4,5,5,4,1"), PolynomialDegrees{});
  EXPECT_EQ(ParseDegrees("4,5,5,4,1").Terms(), 1800);
  EXPECT_THROW(ParseDegrees("4,5,5,4"), UsageError);
  EXPECT_THROW(ParseDegrees("4,5,5,4,1,2"), UsageError);
  EXPECT_THROW(ParseDegrees("4,x,5,4,1"), UsageError);
  EXPECT_THROW(ParseDegrees("4,-1,5,4,1"), UsageError);
}

}  // namespace
}  // namespace skjump::flight
