#include "flight/flight_model.h"

#include <filesystem>
#include <fstream>

#include <gtest/gtest.h>

#include "core/error.h"

namespace skjump::flight {
namespace {

TEST(FlightModel, TheFourModelsShipWithTable7AndPosturesInsideTheDomain) {
  const std::map<std::string, std::pair<double, double>> table7 = {
      {"hip_large", {0.41, 0.72}}, {"hip_small", {0.42, 0.68}}, {"mh", {0.40, 0.74}}, {"mh_case_study", {0.40, 0.74}}};
  for (const auto& id : StudyFlightModelIds()) {
    const FlightModelSpec spec = LoadFlightModel(id);
    EXPECT_DOUBLE_EQ(spec.initial.x, table7.at(id).first);
    EXPECT_DOUBLE_EQ(spec.initial.y, table7.at(id).second);
    EXPECT_DOUBLE_EQ(spec.initial.Vx, 25.02);
    EXPECT_DOUBLE_EQ(spec.initial.Vy, -2.32);
    EXPECT_FALSE(spec.reconstruction.empty());
    // Printed knots of 5.4.3.a are met.
    EXPECT_NEAR(spec.posture.At(0.15).theta, 60.4, 1e-12);
    EXPECT_NEAR(spec.posture.At(0.20).alpha, 9.5, 1e-12);
    EXPECT_NEAR(spec.posture.At(0.10).lambda, 0.1, 1e-12);
    EXPECT_DOUBLE_EQ(spec.posture.At(0.5).phi, 170.0);
    for (double t = 0; t <= 4.0; t += 0.005)
      EXPECT_TRUE(DomainViolations(spec.posture.At(t), StudyDomain()).empty()) << id << " t " << t;
    // Held after the last knot.
    EXPECT_EQ(spec.posture.At(1.0).sigma, spec.posture.At(3.0).sigma);
  }
  EXPECT_NEAR(LoadFlightModel("hip_small").posture.At(0.10).sigma, 43.8, 1e-12);
  EXPECT_NEAR(LoadFlightModel("mh_case_study").posture.At(0.30).sigma, 29.4, 1e-12);
}

class MeasuredPostureFile : public ::testing::Test {
 protected:
  void Write(const std::string& text) { std::ofstream(path_) << text; }
  void TearDown() override { std::filesystem::remove(path_); }
  std::filesystem::path path_ = std::filesystem::temp_directory_path() / ("skjump_posture_" + std::to_string(::getpid()) + ".csv");
};

TEST_F(MeasuredPostureFile, KinematicsCsvWithEpsilon) {
  Write("frame,t,alpha,theta,epsilon,CGx,CGy,Vx,Vy\n0,-0.01,-4,85,125,0.1,0.7,25,-2\n1,0,-3.8,84,126,0.41,0.72,25.02,-2.32\n"
        "2,0.1,-2.2,66.7,142.7,2.9,0.4,24.8,-3.1\n3,0.2,9.5,53.2,145.5,5.4,0.1,24.6,-3.9\n");
  const MeasuredPosture m = ReadMeasuredPosture(path_, {});
  EXPECT_EQ(m.knots, 3);  // the row before the take-off is skipped
  EXPECT_NEAR(m.posture.At(0.1).sigma, 180 - 142.7, 1e-12);
  EXPECT_EQ(m.sigma_source, "180 - epsilon");
  ASSERT_TRUE(m.initial.has_value());
  EXPECT_DOUBLE_EQ(m.initial->x, 0.41);
  EXPECT_DOUBLE_EQ(m.posture.At(0.5).phi, 170.0);
  EXPECT_NEAR(m.posture.At(0.15).lambda, 2.8, 1e-12);  // the study's lambda series
  EXPECT_DOUBLE_EQ(m.posture.At(5.0).alpha, 9.5);      // held
}

TEST_F(MeasuredPostureFile, ByDistanceWithoutTimeUsesVx) {
  Write("distance,alpha,theta,sigma,Vx\n0,-3.8,84,54,25\n1,-4.5,80,45,25\n2,-3,72,38,25\n");
  MeasuredPostureDefaults defaults;
  defaults.lambda = 2.0;
  const MeasuredPosture m = ReadMeasuredPosture(path_, defaults);
  EXPECT_NEAR(m.posture.At(0.04).theta, 80, 1e-12);
  EXPECT_DOUBLE_EQ(m.posture.At(0.04).lambda, 2.0);
  EXPECT_FALSE(m.initial.has_value());
}

TEST_F(MeasuredPostureFile, WithoutAlphaIsAnInputError) {
  Write("t,theta,sigma\n0,84,54\n");
  try {
    ReadMeasuredPosture(path_, {});
    FAIL();
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("'alpha'"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace skjump::flight
