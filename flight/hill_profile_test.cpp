#include "flight/hill_profile.h"

#include <gtest/gtest.h>

#include "core/csv.h"
#include "core/data_path.h"
#include "core/error.h"
#include "core/json_file.h"
#include "flight/hill_profile_io.h"

namespace skjump::flight {
namespace {

const std::string kTestData = SKJUMP_TEST_DATA_DIR "/flight/";

TEST(HillProfile, OkurayamaMatchesEquation16AndItsSamplePoints) {
  const HillProfile hill = LoadHillProfile("okurayama_k120");
  EXPECT_EQ(hill.pieces().size(), 4u);
  EXPECT_DOUBLE_EQ(hill.x_min(), 0.0);
  EXPECT_DOUBLE_EQ(hill.x_max(), 180.058);
  const Json json = ReadJsonFile(DataDirectory() / "hills" / "okurayama_k120.json");
  for (const auto& p : json.at("sample_points"))
    EXPECT_NEAR(hill.HeightAt(p.at("x").get<double>()), p.at("y").get<double>(), 1e-4) << p.dump();
  // Pieces join within half a millimetre (as the data file's continuity checks say).
  for (double x : {87.418, 103.391, 120.058}) {
    EXPECT_NEAR(hill.HeightAt(x - 1e-9), hill.HeightAt(x + 1e-9), 5e-4) << x;
    EXPECT_NEAR(hill.SlopeAt(x - 1e-9), hill.SlopeAt(x + 1e-9), 1e-4) << x;
  }
  EXPECT_THROW(hill.HeightAt(-0.1), std::out_of_range);
  EXPECT_THROW(hill.HeightAt(181.0), std::out_of_range);
}

TEST(HillProfile, LengthAlongTheProfileMatchesScipyQuad) {
  const HillProfile hill = LoadHillProfile("okurayama_k120");
  const CsvTable ref = CsvTable::Read(kTestData + "hill_reference.csv");
  for (size_t r = 0; r < ref.rows(); ++r) {
    const double x = ref.Number(r, 0);
    EXPECT_NEAR(hill.HeightAt(x), ref.Number(r, 1), 1e-9) << x;
    EXPECT_NEAR(hill.ArcLength(x), ref.Number(r, 2), 1e-7) << x;
  }
}

TEST(HillProfile, RoundingDownToHalfMetres) {
  EXPECT_DOUBLE_EQ(RoundDownToStep(91.8), 91.5);
  EXPECT_DOUBLE_EQ(RoundDownToStep(91.1), 91.0);
  EXPECT_DOUBLE_EQ(RoundDownToStep(91.5), 91.5);
  EXPECT_DOUBLE_EQ(RoundDownToStep(91.49999999999), 91.5);  // rounding noise is not a lost half metre
  EXPECT_DOUBLE_EQ(RoundDownToStep(91.49), 91.0);
}

TEST(HillProfile, TakeOffFileIsNotALandingHill) {
  try {
    LoadHillProfile("hakuba_k90_takeoff");
    FAIL();
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("no landing-hill profile"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace skjump::flight
