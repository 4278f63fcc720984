#include "kinematics/butterworth.h"

#include <cmath>
#include <complex>
#include <map>
#include <numbers>
#include <stdexcept>

#include <gtest/gtest.h>

#include "core/csv.h"

namespace skjump {
namespace {

const std::string kDir = std::string(SKJUMP_TEST_DATA_DIR) + "/kinematics/";

struct FilterCase {
  int order = 0;
  double cutoff = 0, fs = 0;
  ButterworthCoefficients expected;
  std::vector<double> x, y;
};

std::map<int, FilterCase> LoadCases() {
  std::map<int, FilterCase> cases;
  const CsvTable coef = CsvTable::Read(kDir + "filter_coefficients.csv");
  for (size_t r = 0; r < coef.rows(); ++r) {
    FilterCase& c = cases[static_cast<int>(coef.Number(r, coef.Column("case")))];
    c.order = static_cast<int>(coef.Number(r, coef.Column("order")));
    c.cutoff = coef.Number(r, coef.Column("cutoff_hz"));
    c.fs = coef.Number(r, coef.Column("sample_rate_hz"));
    const double value = coef.Number(r, coef.Column("value"));
    (coef.Cell(r, coef.Column("which")) == "b" ? c.expected.b : c.expected.a).push_back(value);
  }
  const CsvTable signals = CsvTable::Read(kDir + "filter_signals.csv");
  for (size_t r = 0; r < signals.rows(); ++r) {
    FilterCase& c = cases.at(static_cast<int>(signals.Number(r, 0)));
    c.x.push_back(signals.Number(r, signals.Column("x")));
    c.y.push_back(signals.Number(r, signals.Column("y")));
  }
  return cases;
}

TEST(Butterworth, CoefficientsMatchScipyButter) {
  const auto cases = LoadCases();
  ASSERT_GE(cases.size(), 10u);
  for (const auto& [id, c] : cases) {
    const ButterworthCoefficients got = ButterworthLowPass(c.order, c.cutoff, c.fs);
    ASSERT_EQ(got.b.size(), c.expected.b.size()) << "case " << id;
    ASSERT_EQ(got.a.size(), c.expected.a.size()) << "case " << id;
    for (size_t i = 0; i < got.b.size(); ++i)
      EXPECT_NEAR(got.b[i], c.expected.b[i], 1e-12 * std::max(1.0, std::abs(c.expected.b[i]))) << "case " << id;
    for (size_t i = 0; i < got.a.size(); ++i)
      EXPECT_NEAR(got.a[i], c.expected.a[i], 1e-12 * std::max(1.0, std::abs(c.expected.a[i]))) << "case " << id;
  }
}

// 1e-9 in units of the signal's amplitude (at least 1): for unit-scale signals that is 1e-9
// absolute; kN force signals inherit scipy's own rounding in lfilter_zi (see the next test).
TEST(Butterworth, FiltFiltMatchesScipyTo1e9) {
  const auto cases = LoadCases();
  double worst_abs = 0, worst_rel = 0;
  for (const auto& [id, c] : cases) {
    const std::vector<double> y = FiltFilt(ButterworthLowPass(c.order, c.cutoff, c.fs), c.x);
    ASSERT_EQ(y.size(), c.y.size()) << "case " << id;
    double scale = 1;
    for (double v : c.x) scale = std::max(scale, std::abs(v));
    for (size_t i = 0; i < y.size(); ++i) {
      ASSERT_NEAR(y[i], c.y[i], 1e-9 * scale) << "case " << id << " sample " << i;
      worst_abs = std::max(worst_abs, std::abs(y[i] - c.y[i]));
      worst_rel = std::max(worst_rel, std::abs(y[i] - c.y[i]) / scale);
    }
  }
  std::printf("filtfilt vs scipy over %zu cases: worst %.3g absolute, %.3g relative to amplitude\n",
              cases.size(), worst_abs, worst_rel);
}

TEST(Butterworth, FiltFiltWithPadlenMatchesScipy) {
  const auto cases = LoadCases();
  const CsvTable table = CsvTable::Read(kDir + "filter_padlen.csv");
  std::map<std::pair<int, int>, std::vector<double>> expected;
  for (size_t r = 0; r < table.rows(); ++r)
    expected[{static_cast<int>(table.Number(r, 0)), static_cast<int>(table.Number(r, 1))}].push_back(table.Number(r, 3));
  ASSERT_GE(expected.size(), 4u);
  for (const auto& [key, y_ref] : expected) {
    const FilterCase& c = cases.at(key.first);
    const std::vector<double> y = FiltFilt(ButterworthLowPass(c.order, c.cutoff, c.fs), c.x, key.second);
    ASSERT_EQ(y.size(), y_ref.size());
    double scale = 1;
    for (double v : c.x) scale = std::max(scale, std::abs(v));
    for (size_t i = 0; i < y.size(); ++i) ASSERT_NEAR(y[i], y_ref[i], 1e-9 * scale) << key.first << " " << key.second;
  }
  EXPECT_THROW(FiltFilt(ButterworthLowPass(2, 6, 240), std::vector<double>(20, 1.0), 20), std::invalid_argument);
}

TEST(Butterworth, LFilterZiIsExact) {
  const auto cases = LoadCases();
  const CsvTable zi = CsvTable::Read(kDir + "filter_zi.csv");
  ASSERT_GT(zi.rows(), 20u);
  double worst_ours = 0, worst_scipy = 0;
  for (size_t r = 0; r < zi.rows(); ++r) {
    const FilterCase& c = cases.at(static_cast<int>(zi.Number(r, 0)));
    // From scipy's coefficients, as the exact values are: zi is ill-conditioned in them.
    const std::vector<double> got = LFilterZi(c.expected);
    const size_t i = static_cast<size_t>(zi.Number(r, 1));
    ASSERT_LT(i, got.size());
    const double exact = zi.Number(r, zi.Column("zi_exact"));
    EXPECT_NEAR(got[i], exact, 1e-12 * std::max(1.0, std::abs(exact)));
    worst_ours = std::max(worst_ours, std::abs(got[i] - exact));
    worst_scipy = std::max(worst_scipy, std::abs(zi.Number(r, zi.Column("zi_scipy")) - exact));
  }
  std::printf("lfilter_zi vs exact: ours %.3g, scipy %.3g\n", worst_ours, worst_scipy);
}

TEST(Butterworth, TooShortSignalsAreRefusedLikeScipy) {
  const CsvTable shorts = CsvTable::Read(kDir + "filter_short.csv");
  ASSERT_GE(shorts.rows(), 3u);
  for (size_t r = 0; r < shorts.rows(); ++r) {
    const auto c = ButterworthLowPass(static_cast<int>(shorts.Number(r, 1)), shorts.Number(r, 2), shorts.Number(r, 3));
    const std::vector<double> x(static_cast<size_t>(shorts.Number(r, 4)), 1.0);
    try {
      FiltFilt(c, x);
      ADD_FAILURE() << "length " << x.size() << " accepted";
    } catch (const std::invalid_argument& e) {
      EXPECT_NE(std::string(e.what()).find("more than " + std::to_string(FiltFiltPadLength(c))), std::string::npos)
          << e.what();
    }
  }
}

TEST(Butterworth, RejectsBadDesigns) {
  EXPECT_THROW(ButterworthLowPass(0, 6, 240), std::invalid_argument);
  EXPECT_THROW(ButterworthLowPass(2, 0, 240), std::invalid_argument);
  EXPECT_THROW(ButterworthLowPass(2, 120, 240), std::invalid_argument);
  EXPECT_THROW(ButterworthLowPass(2, 6, -1), std::invalid_argument);
}

// |H(e^{jw})| of b/a at frequency f.
double Gain(const ButterworthCoefficients& c, double f, double fs) {
  const std::complex<double> z = std::exp(std::complex<double>(0, -2 * std::numbers::pi * f / fs));
  std::complex<double> num = 0, den = 0, zk = 1;
  for (size_t k = 0; k < std::max(c.b.size(), c.a.size()); ++k, zk *= z) {
    if (k < c.b.size()) num += c.b[k] * zk;
    if (k < c.a.size()) den += c.a[k] * zk;
  }
  return std::abs(num / den);
}

TEST(Butterworth, DualPassCorrectionPutsTheTwoPassMinus3dBPointAtTheCutoff) {
  const double c2 = std::pow(std::sqrt(2.0) - 1.0, 0.25);
  EXPECT_NEAR(c2, 0.802, 5e-4);
  for (const auto& [fc, fs, order] : {std::tuple{6.0, 240.0, 2}, std::tuple{20.0, 2000.0, 2},
                                      std::tuple{50.0, 2000.0, 2}, std::tuple{6.0, 240.0, 4}}) {
    const double pass = DualPassCorrectedCutoff(fc, fs, order);
    EXPECT_GT(pass, fc);
    if (order == 2) {
      EXPECT_NEAR(pass, fs / std::numbers::pi * std::atan(std::tan(std::numbers::pi * fc / fs) / c2), 1e-12);
    }
    const auto c = ButterworthLowPass(order, pass, fs);
    // Two passes square the gain: the overall gain at fc is 1/sqrt(2).
    EXPECT_NEAR(std::pow(Gain(c, fc, fs), 2), 1 / std::sqrt(2.0), 1e-9) << fc << " Hz at " << fs;
    // Without the correction the two-pass gain at fc is 1/2 (-6 dB).
    EXPECT_NEAR(std::pow(Gain(ButterworthLowPass(order, fc, fs), fc, fs), 2), 0.5, 1e-9);
  }
}

TEST(Butterworth, LFilterZiGivesASteadyStepResponse) {
  const auto c = ButterworthLowPass(4, 10, 240);
  std::vector<double> zi = LFilterZi(c);
  for (double& z : zi) z *= 3.5;
  const std::vector<double> y = LFilter(c, std::vector<double>(50, 3.5), zi);
  for (double v : y) EXPECT_NEAR(v, 3.5, 1e-12);
}

}  // namespace
}  // namespace skjump
