#include "flight/cubic_spline.h"

#include <map>

#include <gtest/gtest.h>

#include "core/csv.h"

namespace skjump::flight {
namespace {

const std::string kTestData = SKJUMP_TEST_DATA_DIR "/flight/";

TEST(CubicSpline, NotAKnotMatchesScipyAndMatlab) {
  const std::map<std::string, std::pair<std::vector<double>, std::vector<double>>> series = {
      {"hip_large_sigma", {{0.0, 0.045, 0.10, 0.15, 0.20, 0.30, 0.70, 1.00}, {54.0, 44.7, 37.3, 35.8, 34.5, 30.0, 22.0, 20.0}}},
      {"uneven", {{0.0, 0.3, 0.35, 1.2, 2.0, 2.1}, {1.0, -2.0, 0.5, 4.0, 3.0, -1.0}}},
      {"four", {{0.0, 1.0, 3.0, 3.5}, {2.0, 0.0, 1.0, 5.0}}}};
  const CsvTable ref = CsvTable::Read(kTestData + "spline_reference.csv");
  ASSERT_EQ(ref.rows(), 3u * 41u);
  for (size_t r = 0; r < ref.rows(); ++r) {
    const auto& [t, y] = series.at(ref.Cell(r, 0));
    const CubicSpline s(t, y);
    const double q = ref.Number(r, 1);
    EXPECT_NEAR(s.Value(q), ref.Number(r, 2), 1e-10 * (1 + std::abs(ref.Number(r, 2)))) << ref.Cell(r, 0) << " t " << q;
    if (q > t.front() && q < t.back()) {
      EXPECT_NEAR(s.Derivative(q), ref.Number(r, 3), 1e-8 * (1 + std::abs(ref.Number(r, 3)))) << ref.Cell(r, 0) << " t " << q;
    }
  }
}

TEST(CubicSpline, ReproducesACubicAndHoldsOutside) {
  auto f = [](double t) { return 2 - t + 0.5 * t * t - 0.3 * t * t * t; };
  std::vector<double> t{0, 0.4, 1.1, 1.5, 2.6, 3.0}, y;
  for (double v : t) y.push_back(f(v));
  const CubicSpline s(t, y);
  for (double q = 0; q <= 3.0; q += 0.05) EXPECT_NEAR(s.Value(q), f(q), 1e-12);
  EXPECT_DOUBLE_EQ(s.Value(5.0), f(3.0));
  EXPECT_DOUBLE_EQ(s.Value(-1.0), f(0.0));
  EXPECT_EQ(s.Derivative(4.0), 0.0);
}

TEST(CubicSpline, FewKnots) {
  EXPECT_DOUBLE_EQ(CubicSpline({0.5}, {170}).Value(2.0), 170);
  EXPECT_DOUBLE_EQ(CubicSpline({0, 1}, {0, 2}).Value(0.25), 0.5);
  const CubicSpline parabola({0, 1, 3}, {0, 1, 9});  // y = t^2
  EXPECT_NEAR(parabola.Value(2.0), 4.0, 1e-12);
  EXPECT_THROW(CubicSpline({0, 0}, {1, 2}), std::invalid_argument);
}

}  // namespace
}  // namespace skjump::flight
