// The study's statistics against scipy 1.10 (tests/data/study/stats_reference.json, made by
// tests/data/study/make_stats_reference.py with Debian's /usr/bin/python3).
#include "study/statistics.h"

#include <cmath>
#include <fstream>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

namespace skjump::study {
namespace {

nlohmann::json Reference() {
  std::ifstream in(std::string(SKJUMP_TEST_DATA_DIR) + "/study/stats_reference.json");
  EXPECT_TRUE(in.good());
  return nlohmann::json::parse(in);
}

std::vector<double> Values(const nlohmann::json& j) { return j.get<std::vector<double>>(); }

// relative 1e-9, or absolute 1e-12 near zero
void ExpectClose(double actual, double expected, const std::string& what) {
  EXPECT_NEAR(actual, expected, 1e-9 * std::fabs(expected) + 1e-12) << what;
}

TEST(StatisticsTest, TwoGroupTestsMatchScipy) {
  const auto ref = Reference();
  ASSERT_GE(ref["two_groups"].size(), 6u);
  int exact_cases = 0, normal_cases = 0;
  for (const auto& c : ref["two_groups"]) {
    const auto a = Values(c["a"]), b = Values(c["b"]);
    ExpectClose(Mean(a), c["mean_a"], "mean");
    ExpectClose(StandardDeviation(b), c["sd_b"], "sd");
    const auto student = StudentT(a, b, true);
    ExpectClose(student.t, c["student"]["t"], "student t");
    ExpectClose(student.df, c["student"]["df"], "student df");
    ExpectClose(student.p, c["student"]["p"], "student p");
    const auto welch = StudentT(a, b, false);
    ExpectClose(welch.t, c["welch"]["t"], "welch t");
    ExpectClose(welch.df, c["welch"]["df"], "welch df");
    ExpectClose(welch.p, c["welch"]["p"], "welch p");
    const auto f = VarianceFTest(a, b);
    ExpectClose(f.F, c["f_test"]["F"], "F");
    ExpectClose(f.p, c["f_test"]["p"], "F p");
    const auto normal = MannWhitneyU(a, b, UMethod::kNormal);
    ExpectClose(normal.U, c["u_normal"]["U"], "U");
    ExpectClose(normal.p, c["u_normal"]["p"], "U p normal");
    EXPECT_FALSE(normal.exact);
    if (c.contains("u_exact")) {
      const auto exact = MannWhitneyU(a, b, UMethod::kExact);
      ExpectClose(exact.U, c["u_exact"]["U"], "U exact");
      ExpectClose(exact.p, c["u_exact"]["p"], "U p exact");
      EXPECT_TRUE(exact.exact);
    }
    const auto automatic = MannWhitneyU(a, b);
    EXPECT_EQ(automatic.exact, c["u_auto"]["exact"].get<bool>());
    ExpectClose(automatic.p, c["u_auto"]["p"], "U p auto");
    (automatic.exact ? exact_cases : normal_cases)++;
  }
  EXPECT_GT(exact_cases, 0);
  EXPECT_GT(normal_cases, 0);
}

TEST(StatisticsTest, CorrelationsAndRegressionMatchScipy) {
  const auto ref = Reference();
  ASSERT_GE(ref["correlations"].size(), 4u);
  for (const auto& c : ref["correlations"]) {
    const auto x = Values(c["x"]), y = Values(c["y"]);
    const auto pearson = Pearson(x, y);
    EXPECT_EQ(pearson.n, x.size());
    ExpectClose(pearson.r, c["pearson"]["r"], "pearson r");
    ExpectClose(pearson.p, c["pearson"]["p"], "pearson p");
    const auto spearman = Spearman(x, y);
    ExpectClose(spearman.r, c["spearman"]["r"], "spearman rho");
    ExpectClose(spearman.p, c["spearman"]["p"], "spearman p");
    const auto line = LinearRegression(x, y);
    for (const char* key : {"slope", "intercept", "r", "p", "slope_stderr", "intercept_stderr"}) {
      const double value = std::string(key) == "slope"       ? line.slope
                           : std::string(key) == "intercept" ? line.intercept
                           : std::string(key) == "r"         ? line.r
                           : std::string(key) == "p"         ? line.p
                           : std::string(key) == "slope_stderr" ? line.slope_stderr
                                                                : line.intercept_stderr;
      ExpectClose(value, c["regression"][key], key);
    }
    const auto ranks = Ranks(x);
    const auto expected_ranks = Values(c["ranks_x"]);
    ASSERT_EQ(ranks.size(), expected_ranks.size());
    for (size_t i = 0; i < ranks.size(); ++i) EXPECT_DOUBLE_EQ(ranks[i], expected_ranks[i]);
    ExpectClose(Median(x), c["median_x"], "median");
  }
}

TEST(StatisticsTest, AnovaAndFisherPlsdMatchScipy) {
  const auto ref = Reference();
  ASSERT_GE(ref["anova"].size(), 2u);
  for (const auto& c : ref["anova"]) {
    std::vector<std::vector<double>> groups;
    for (const auto& g : c["groups"]) groups.push_back(Values(g));
    const auto anova = OneWayAnova(groups);
    ExpectClose(anova.F, c["F"], "F");
    ExpectClose(anova.p, c["p"], "p");
    ExpectClose(anova.df_between, c["df_between"], "df1");
    ExpectClose(anova.df_within, c["df_within"], "df2");
    ExpectClose(anova.ms_within, c["ms_within"], "MSE");
    ASSERT_EQ(anova.pairs.size(), c["pairs"].size());
    for (size_t k = 0; k < anova.pairs.size(); ++k) {
      const auto& e = c["pairs"][k];
      EXPECT_EQ(anova.pairs[k].i, e["i"].get<size_t>());
      EXPECT_EQ(anova.pairs[k].j, e["j"].get<size_t>());
      ExpectClose(anova.pairs[k].mean_difference, e["mean_difference"], "diff");
      ExpectClose(anova.pairs[k].plsd, e["plsd"], "plsd");
      ExpectClose(anova.pairs[k].t, e["t"], "t");
      ExpectClose(anova.pairs[k].p, e["p"], "pair p");
    }
  }
}

TEST(StatisticsTest, DegenerateInputsGiveNaNNotNumbers) {
  EXPECT_TRUE(std::isnan(Pearson({1, 2}, {3, 4}).r));
  EXPECT_TRUE(std::isnan(Pearson({1, 1, 1}, {3, 4, 5}).r));
  EXPECT_TRUE(std::isnan(StudentT({1}, {2, 3}, true).p));
  EXPECT_TRUE(std::isnan(StudentT({1, 1}, {1, 1}, true).p));
  EXPECT_TRUE(std::isnan(StandardDeviation({1})));
  EXPECT_TRUE(std::isnan(OneWayAnova({{1, 2}}).F));
  EXPECT_EQ(Finite({1, NAN, 2, INFINITY}).size(), 2u);
  // identical values (whose mean is not exact in floating point) have no spread at all
  const std::vector<double> same(7, 0.72), other = {1, 2, 3, 4, 5, 6, 7};
  EXPECT_EQ(StandardDeviation(same), 0.0);
  EXPECT_TRUE(std::isnan(Pearson(same, other).r));
  EXPECT_TRUE(std::isnan(Spearman(other, same).r));
  EXPECT_TRUE(std::isnan(StudentT(same, same, true).p));
  EXPECT_TRUE(std::isnan(VarianceFTest(same, same).p));
  EXPECT_EQ(VarianceFTest(other, same).p, 0.0);
  EXPECT_EQ(MannWhitneyU(same, same).p, 1.0);
}

TEST(StatisticsTest, SignificanceMarksFollowTheStudy) {
  EXPECT_EQ(SignificanceMark(0.00005), "****");
  EXPECT_EQ(SignificanceMark(0.0005), "***");
  EXPECT_EQ(SignificanceMark(0.005), "**");
  EXPECT_EQ(SignificanceMark(0.03), "*");
  EXPECT_EQ(SignificanceMark(0.05), "N.S.");
  EXPECT_EQ(SignificanceMark(NAN), "");
}

TEST(StatisticsTest, ExactUDistributionSumsToAllArrangements) {
  // with all of a above all of b, U = n1 n2 and p = 2 / C(n1 + n2, n1)
  const auto u = MannWhitneyU({10, 11, 12}, {1, 2, 3, 4}, UMethod::kExact);
  EXPECT_DOUBLE_EQ(u.U, 12.0);
  EXPECT_NEAR(u.p, 2.0 / 35.0, 1e-15);
}

}  // namespace
}  // namespace skjump::study
