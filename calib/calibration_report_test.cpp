#include "calib/calibration_report.h"

#include <gtest/gtest.h>

namespace skjump {
namespace {

// Regression: the distortion line of the printed report passed two numbers to a format with
// three conversions (%s read a double as a pointer) and crashed `skjump calibrate --distortion k1`.
TEST(CalibrationReport, PrintsTheFittedDistortion) {
  CalibrationReport report;
  report.distortion = "k1";
  report.k1 = -0.14636;
  report.k2 = 0;
  const std::string text = report.ToText();
  EXPECT_NE(text.find("distortion: k1 (k1 -0.14636, k2 0.00000)\n"), std::string::npos) << text;
  report.distortion = "k1k2";
  report.k2 = 0.0125;
  report.centre_fitted = true;
  const std::string fitted = report.ToText();
  EXPECT_NE(fitted.find("distortion: k1k2 (k1 -0.14636, k2 0.01250, centre fitted)\n"), std::string::npos) << fitted;
}

TEST(CalibrationReport, NoDistortionLineWithoutDistortion) {
  CalibrationReport report;
  report.distortion = "none";
  EXPECT_NE(report.ToText().find("distortion: none\n"), std::string::npos);
}

// --distortion auto's line gives the test: statistic, p-value, residuals with and without, and
// what the term changes in world positions.
TEST(CalibrationReport, AutoDistortionLineGivesTheEvidence) {
  CalibrationReport report;
  report.distortion = "k1";
  report.distortion_requested = "auto";
  DistortionChoice test;
  test.chosen = DistortionModel::kK1;
  test.k1 = -0.1094, test.k1_sigma = 0.0099, test.f_k1 = 121, test.p_k1 = 1.9e-10;
  test.rms_none_px = 0.069, test.rms_k1_px = 0.028, test.k1_field_difference_m = 0.5343;
  report.distortion_test = test;
  const std::string text = report.ToText();
  EXPECT_NE(text.find("  --distortion auto: k1 significant (k1 -0.1094 +- 0.0099, |k1|/sigma 11.1, F-test p = 1.9e-10; residual RMS "
                      "0.069 px without, 0.028 px with); fitting k1 moves world positions by up to 534.3 mm across the image\n"),
            std::string::npos)
      << text;
  const Json json = report.ToJson()["distortion"];
  EXPECT_EQ(json["requested"], "auto");
  EXPECT_EQ(json["test"]["chosen"], "k1");
  EXPECT_NEAR(json["test"]["k1_field_difference_mm"].get<double>(), 534.3, 1e-9);
  EXPECT_TRUE(json["test"]["p_k2"].is_null());
}

// The mapping line says who chose it: the F-test (with its p-value) or --perspective on|off.
TEST(CalibrationReport, MappingLineNamesTheTestOrTheUsersChoice) {
  CalibrationReport report;
  report.perspective_fitted = false;
  report.perspective_p = 0.238;
  EXPECT_NE(report.ToText().find("mapping: affine (perspective terms not significant, F-test p = 0.238)\n"), std::string::npos);
  report.perspective_fitted = true;
  report.perspective_p = 1e-5;
  EXPECT_NE(report.ToText().find("mapping: homography (perspective terms significant, F-test p = 1e-05)\n"), std::string::npos);
  report.perspective_p = NAN;
  EXPECT_NE(report.ToText().find("mapping: homography (perspective terms on)\n"), std::string::npos);
  report.perspective_fitted = false;
  EXPECT_NE(report.ToText().find("mapping: affine (perspective terms off)\n"), std::string::npos);
}

}  // namespace
}  // namespace skjump
