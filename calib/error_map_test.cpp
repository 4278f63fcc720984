#include "calib/error_map.h"

#include <gtest/gtest.h>

namespace skjump {
namespace {

TEST(ErrorField, BilinearBetweenNodesAndJsonRoundTrip) {
  // sigma = 1 mm + 0.01 mm per px of u: linear, so the bilinear field reproduces it exactly.
  const ErrorField field = SampleErrorField(
      640, 480, [](const Eigen::Vector2d& p) { return (1 + 0.01 * p.x()) / 1000; }, "test", 9, 7);
  EXPECT_NEAR(field.At({0, 0}) * 1000, 1.0, 1e-9);
  EXPECT_NEAR(field.At({333.3, 100}) * 1000, 1 + 3.333, 1e-9);
  EXPECT_TRUE(std::isnan(field.At({-3, 0})));
  const auto back = ErrorField::FromJson(field.ToJson());
  ASSERT_TRUE(back);
  EXPECT_NEAR(back->At({333.3, 100}), field.At({333.3, 100}), 1e-7);
  EXPECT_FALSE(ErrorField::FromJson(Json::object()));
}

TEST(ErrorField, AthleteErrorsAlongAPathAndItsText) {
  const ErrorField field = SampleErrorField(
      640, 480, [](const Eigen::Vector2d& p) { return (1 + 0.01 * p.x()) / 1000; }, "test");
  // A mapping of 40 px/m with the origin at pixel (320, 240), Y up.
  Eigen::Matrix3d h;
  h << 40, 0, 320, 0, -40, 240, 0, 0, 1;
  const PlaneCalibration calibration(h, {}, 640, 480);
  const auto errors = AthleteErrors(field, calibration, {{-5.1, 0.5}, {0.2, 0.8}, {4.9, 0.1}});
  ASSERT_EQ(errors.size(), 3u);
  EXPECT_NEAR(errors[0].pixel.x(), 320 - 5.1 * 40, 1e-9);
  EXPECT_NEAR(errors[2].sigma_mm, 1 + 0.01 * (320 + 4.9 * 40), 1e-6);
  // A path that never comes near X = 0 has no value there.
  const auto gap = AthleteErrors(field, calibration, {{-5, 0.5}, {5, 0.5}});
  EXPECT_TRUE(std::isnan(gap[1].sigma_mm));
  EXPECT_NE(AthleteErrorText(errors).find("at X +5 m"), std::string::npos);
  const cv::Mat map = DrawErrorMap(cv::Mat(), field, {AthleteBand(calibration)}, errors);
  EXPECT_EQ(map.cols, 640);
  EXPECT_EQ(map.rows, 480);
}

}  // namespace
}  // namespace skjump
