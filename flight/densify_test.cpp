#include "flight/densify.h"

#include <cmath>
#include <map>

#include <gtest/gtest.h>

#include "core/csv.h"

namespace skjump::flight {
namespace {

const std::string kTestData = SKJUMP_TEST_DATA_DIR "/flight/";

TEST(Pchip, MatchesScipy) {
  // Same knots as make_flight_references.py.
  const std::map<std::string, std::pair<std::vector<double>, std::vector<double>>> series = {
      {"alpha_sweep", {{-5, 0, 5, 10, 15, 20, 25, 30, 35, 40}, {0.05, 0.12, 0.25, 0.41, 0.55, 0.62, 0.66, 0.67, 0.69, 0.68}}},
      {"uneven", {{0.0, 1.0, 1.5, 4.0, 4.2, 7.0}, {0.0, 2.0, 2.0, -1.0, 3.0, 3.5}}},
      {"three", {{30.0, 40.0, 70.0}, {0.6, 0.7, 0.5}}}};
  const CsvTable ref = CsvTable::Read(kTestData + "pchip_reference.csv");
  int compared = 0;
  for (size_t r = 0; r < ref.rows(); ++r) {
    const auto& [x, y] = series.at(ref.Cell(r, 0));
    const double value = Pchip(x, y, {ref.Number(r, 1)})[0];
    EXPECT_NEAR(value, ref.Number(r, 2), 1e-12) << ref.Cell(r, 0) << " x " << ref.Number(r, 1);
    ++compared;
  }
  EXPECT_EQ(compared, 3 * 37);
}

TEST(Pchip, TwoPointsAreLinearAndNoExtrapolation) {
  EXPECT_DOUBLE_EQ(Pchip({0, 10}, {1, 3}, {2.5})[0], 1.5);
  EXPECT_THROW(Pchip({0, 10}, {1, 3}, {10.5}), std::invalid_argument);
}

TEST(DensifyAlong, LinearBetweenTwoCasesPchipAcrossMore) {
  WindTunnelTable table;
  // Two cases differing in lambda only (as Fig. A2: lambda 4.2 and 8.2).
  for (double lambda : {4.2, 8.2})
    for (double alpha : {0.0, 5.0, 10.0}) {
      WindTunnelRow row;
      row.posture = {alpha, 80, 60, lambda, 170};
      row.S_L = 0.1 * lambda + 0.01 * alpha;
      row.S_D = 0.3 + 0.02 * lambda;
      row.Q_M = 0.01;
      table.rows.push_back(row);
    }
  table.has_moment = true;
  const WindTunnelTable dense = DensifyAlong(table, 3, 1.0);  // lambda 5, 6, 7, 8
  ASSERT_EQ(dense.rows.size(), 6u + 3u * 4u);
  for (size_t r = 6; r < dense.rows.size(); ++r) {
    const auto& row = dense.rows[r];
    EXPECT_NEAR(row.S_L, 0.1 * row.posture.lambda + 0.01 * row.posture.alpha, 1e-12);
    EXPECT_EQ(row.origin, "interpolated (lambda linear)");
  }
  // Along alpha within each case (3 values): PCHIP, and a linear series stays linear.
  const WindTunnelTable by_alpha = DensifyAlong(table, 0, 2.5);
  EXPECT_EQ(by_alpha.rows.size(), 6u + 2u * 2u);
  for (size_t r = 6; r < by_alpha.rows.size(); ++r) {
    EXPECT_NEAR(by_alpha.rows[r].S_L, 0.1 * by_alpha.rows[r].posture.lambda + 0.01 * by_alpha.rows[r].posture.alpha, 1e-12);
    EXPECT_EQ(by_alpha.rows[r].origin, "interpolated (alpha PCHIP)");
  }
}

TEST(DensifyAlong, InterpolatedValuesAreCloseToTheTruth) {
  // The case design of make_wind_tunnel.py is noise-free: PCHIP between 5 deg steps of alpha
  // should be within a few 1e-3 m^2 of the smooth function (checked against the held-out
  // function values through a fine grid in a single case).
  const WindTunnelTable cases = ReadWindTunnelCsv(kTestData + "wind_tunnel_cases.csv");
  const WindTunnelTable dense = DensifyAlong(cases, 0, 1.0);
  EXPECT_EQ(dense.rows.size(), cases.rows.size() + 150u * 36u);
  // Truth of the synthetic function (same formula as the generator).
  auto truth_SD = [](const Posture& p) {
    const double r = M_PI / 180;
    const double a = p.alpha * r, t = p.theta * r, s = p.sigma * r, l = p.lambda * r, f = (p.phi - 170) * r;
    return 0.30 + 0.45 * std::pow(std::sin(a + 0.1), 2) + 0.12 * std::cos(t) * (1 + 0.3 * std::sin(a)) +
           0.08 * std::sin(s) * std::cos(t / 2) + 0.15 * l + 0.03 * f;
  };
  double worst = 0;
  for (size_t r = cases.rows.size(); r < dense.rows.size(); ++r)
    worst = std::max(worst, std::abs(dense.rows[r].S_D - truth_SD(dense.rows[r].posture)));
  RecordProperty("pchip_worst_error_SD", FormatNumber(worst));
  EXPECT_LT(worst, 0.005);
}

}  // namespace
}  // namespace skjump::flight
