#include "core/inrun_profile.h"

#include <cmath>

#include <gtest/gtest.h>

#include "core/data_path.h"

namespace skjump {
namespace {

InrunProfile Hakuba() { return InrunProfile::Load(DataDirectory() / "hills" / "hakuba_k90_takeoff.json"); }

TEST(InrunProfile, SlopesOfTheHakubaTable) {
  const InrunProfile hill = Hakuba();
  EXPECT_NEAR(hill.SlopeDeg(0.0), 10.5, 1e-12);
  EXPECT_NEAR(hill.SlopeDeg(6.2), 10.5, 1e-9);
  // The 3.8 m arc of radius 85 m turns 2.56 deg; the thesis rounds the slope at 10 m to 13.1.
  EXPECT_NEAR(hill.SlopeDeg(10.0), 10.5 + 3.8 / 85.0 * 180 / M_PI, 1e-9);
  EXPECT_NEAR(hill.SlopeDeg(10.0), 13.1, 0.05);
  EXPECT_TRUE(std::isinf(hill.Radius(3.0)));
  EXPECT_DOUBLE_EQ(hill.Radius(8.0), 85.0);
}

TEST(InrunProfile, SurfaceIsContinuousAndHasUnitSpeed) {
  const InrunProfile hill = Hakuba();
  EXPECT_NEAR(hill.SurfacePoint(0).norm(), 0, 1e-12);
  for (double s = -2; s < 13; s += 0.01) {
    const double h = 1e-5;
    const Eigen::Vector2d derivative = (hill.SurfacePoint(s - h) - hill.SurfacePoint(s + h)) / (2 * h);
    EXPECT_NEAR(derivative.norm(), 1.0, 1e-6) << s;
    EXPECT_NEAR((derivative - hill.Tangent(s)).norm(), 0, 1e-6) << s;
  }
  const Eigen::Vector2d p = hill.SurfacePoint(6.2);
  EXPECT_NEAR(p.x(), -6.2 * std::cos(10.5 * M_PI / 180), 1e-12);
  EXPECT_NEAR(p.y(), 6.2 * std::sin(10.5 * M_PI / 180), 1e-12);
}

TEST(InrunProfile, PhotocellsFromTheFile) {
  const InrunProfile hill = Hakuba();
  EXPECT_EQ(hill.Photocells("experiment_2"), (std::vector<double>{0, 6, 10, 12}));
  EXPECT_EQ(hill.Photocells("experiment_1"), (std::vector<double>{0, 6, 10, 13}));
  EXPECT_DOUBLE_EQ(hill.trigger_photocell(), 12.0);
}

}  // namespace
}  // namespace skjump
