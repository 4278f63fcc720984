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
