#include "flight/aero_model.h"

#include <filesystem>
#include <fstream>
#include <numbers>

#include <gtest/gtest.h>

#include "core/error.h"
#include "flight/aero_model_io.h"

namespace skjump::flight {
namespace {

PostureAeroModel SimpleModel(AngleUnit unit) {
  // S_L = 0.1 + 0.01 alpha, S_D = 0.3 + 0.005 alpha + 0.001 theta, Q_M = 0.02 (in `unit`).
  const double k = unit == AngleUnit::kRadians ? 180.0 / std::numbers::pi : 1.0;
  const PolynomialDegrees d{{1, 1, 0, 0, 0}};
  PostureAeroModel m;
  m.name = "simple";
  m.angle_unit = unit;
  m.S_L = PosturePolynomial::FromTerms(d, {{{0, 0, 0, 0, 0}, 0.1}, {{1, 0, 0, 0, 0}, 0.01 * k}});
  m.S_D = PosturePolynomial::FromTerms(d, {{{0, 0, 0, 0, 0}, 0.3}, {{1, 0, 0, 0, 0}, 0.005 * k}, {{0, 1, 0, 0, 0}, 0.001 * k}});
  m.Q_M = PosturePolynomial::FromTerms(d, {{{0, 0, 0, 0, 0}, 0.02}});
  return m;
}

TEST(PostureAeroModel, OutsideTheDomainIsAnErrorNotAnExtrapolation) {
  const PostureAeroModel m = SimpleModel(AngleUnit::kDegrees);
  EXPECT_NO_THROW(m.Evaluate({60, 90, 90, 20, 201}));
  EXPECT_NO_THROW(m.Evaluate({-5, 0, 0, 0, 170}));
  try {
    m.Evaluate({75, 50, 30, 5, 170}, "test posture");
    FAIL() << "alpha 75 accepted";
  } catch (const OutsideDomainError& e) {
    ASSERT_EQ(e.violations().size(), 1u);
    EXPECT_EQ(e.violations()[0].variable, 0);
    EXPECT_NE(std::string(e.what()).find("alpha 75 deg is outside the model's range -5..60 deg"), std::string::npos) << e.what();
  }
  EXPECT_THROW(m.Evaluate({10, 50, 30, 5, 160}), InputError);  // phi below 170
  EXPECT_THROW(m.Evaluate({10, 50, 30, std::nan(""), 170}), InputError);
  EXPECT_THROW(m.Partials({10, 95, 30, 5, 170}), OutsideDomainError);
}

TEST(PostureAeroModel, RadiansModelTakesDegrees) {
  const PostureAeroModel deg = SimpleModel(AngleUnit::kDegrees), rad = SimpleModel(AngleUnit::kRadians);
  const Posture p{20, 40, 30, 5, 180};
  EXPECT_NEAR(deg.Evaluate(p).S_D, 0.3 + 0.1 + 0.04, 1e-12);
  EXPECT_NEAR(rad.Evaluate(p).S_D, deg.Evaluate(p).S_D, 1e-12);
  EXPECT_NEAR(rad.Partials(p).dS_D[0], 0.005, 1e-12);  // per degree in both
  EXPECT_NEAR(rad.Partials(p).dS_D[1], 0.001, 1e-12);
}

TEST(AeroModelIo, WriteAndReadBackExactly) {
  const auto dir = std::filesystem::temp_directory_path() / ("skjump_aero_io_" + std::to_string(::getpid()));
  std::filesystem::create_directories(dir);
  PostureAeroModel m = SimpleModel(AngleUnit::kRadians);
  std::ofstream(dir / "SL_coefficients.csv") << CoefficientsCsv(m.S_L);
  std::ofstream(dir / "SD_coefficients.csv") << CoefficientsCsv(m.S_D);
  std::ofstream(dir / "model.json") << DumpJson(AeroModelJson(m, {{"note", "test"}}));
  const LoadedAeroModel back = LoadAeroModel(dir);
  EXPECT_EQ(back.model.angle_unit, AngleUnit::kRadians);
  EXPECT_FALSE(back.model.has_moment());
  EXPECT_EQ(back.model.S_D.coefficients(), m.S_D.coefficients());
  EXPECT_EQ(back.terms_in_files[1], m.S_D.degrees().Terms());
  EXPECT_TRUE(std::isnan(back.model.Evaluate({1, 2, 3, 4, 180}).Q_M));
  // A duplicated term is refused with the line.
  std::ofstream(dir / "SL_coefficients.csv") << "i,j,k,l,m,value\n0,0,0,0,0,1\n0,0,0,0,0,2\n";
  try {
    LoadAeroModel(dir);
    FAIL();
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("line 3"), std::string::npos) << e.what();
  }
  std::filesystem::remove_all(dir);
}

TEST(AeroModelIo, UnknownModelListsTheAvailableOnes) {
  try {
    ResolveAeroModelFolder("no-such-model");
    FAIL();
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("thesis-printed"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace skjump::flight
