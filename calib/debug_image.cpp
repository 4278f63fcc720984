#include "calib/debug_image.h"

#include <cmath>
#include <cstdio>

#include <opencv2/imgproc.hpp>

namespace skjump {
namespace {

cv::Point2d P(const Eigen::Vector2d& p) { return {p.x(), p.y()}; }

// Sub-pixel drawing: OpenCV's shift parameter with 4 fractional bits (pixel centres at integers).
constexpr int kShift = 4;
cv::Point S(const Eigen::Vector2d& p) {
  return {static_cast<int>(std::lround(p.x() * (1 << kShift))), static_cast<int>(std::lround(p.y() * (1 << kShift)))};
}

void Polyline(cv::Mat& canvas, const PlaneCalibration& calibration, const Eigen::Vector2d& a, const Eigen::Vector2d& b,
              const cv::Scalar& colour, int thickness) {
  const int steps = 40;  // through the mapping, so distortion bends the drawn world lines
  Eigen::Vector2d previous = calibration.ToPixel(a);
  for (int i = 1; i <= steps; ++i) {
    const Eigen::Vector2d next = calibration.ToPixel(a + (b - a) * (static_cast<double>(i) / steps));
    if (previous.allFinite() && next.allFinite()) cv::line(canvas, S(previous), S(next), colour, thickness, cv::LINE_AA, kShift);
    previous = next;
  }
}

}  // namespace

cv::Mat DrawCalibrationDebugImage(const cv::Mat& image, const CalibrationResult& result, double magnify) {
  const PlaneCalibration& calibration = result.calibration;
  cv::Mat canvas;
  if (image.empty())
    canvas = cv::Mat(calibration.height(), calibration.width(), CV_8UC3, cv::Scalar(96, 96, 96));
  else if (image.channels() == 1)
    cv::cvtColor(image, canvas, cv::COLOR_GRAY2BGR);
  else
    canvas = image.clone();
  // World grid every metre over the field of view.
  const auto& field = result.report.coverage.field_world;
  const cv::Scalar grid(160, 160, 160);
  for (double x = std::ceil(field(0)); x <= field(1); x += 1)
    Polyline(canvas, calibration, {x, field(2)}, {x, field(3)}, grid, 1);
  for (double y = std::ceil(field(2)); y <= field(3); y += 1)
    Polyline(canvas, calibration, {field(0), y}, {field(1), y}, grid, 1);
  // Tags.
  for (const auto& tag : result.tags) {
    for (int i = 0; i < 4; ++i) cv::line(canvas, S(tag.corners[i]), S(tag.corners[(i + 1) % 4]), cv::Scalar(0, 200, 0), 1, cv::LINE_AA, kShift);
    cv::putText(canvas, std::to_string(tag.id), P(tag.centre) + cv::Point2d(-4, 4), cv::FONT_HERSHEY_SIMPLEX, 0.4, cv::Scalar(0, 255, 0), 1, cv::LINE_AA);
  }
  // Control points and residual vectors (reprojected minus observed, magnified).
  for (const auto& r : result.report.residuals) {
    cv::circle(canvas, S(r.pixel), 2 << kShift, cv::Scalar(0, 0, 255), 1, cv::LINE_AA, kShift);
    cv::line(canvas, S(r.pixel), S(r.pixel + magnify * r.residual_px), cv::Scalar(0, 255, 255), 1, cv::LINE_AA, kShift);
    if (r.system == "world") cv::putText(canvas, r.label, P(r.pixel) + cv::Point2d(4, -4), cv::FONT_HERSHEY_SIMPLEX, 0.35, cv::Scalar(0, 0, 255), 1, cv::LINE_AA);
  }
  // World axes at the origin: X (red) and Y (blue) 1 m long.
  const Eigen::Vector2d o = calibration.ToPixel({0, 0});
  const Eigen::Vector2d x = calibration.ToPixel({1, 0}), y = calibration.ToPixel({0, 1});
  cv::arrowedLine(canvas, S(o), S(x), cv::Scalar(0, 0, 255), 2, cv::LINE_AA, kShift, 0.15);
  cv::arrowedLine(canvas, S(o), S(y), cv::Scalar(255, 0, 0), 2, cv::LINE_AA, kShift, 0.15);
  cv::putText(canvas, "X", P(x) + cv::Point2d(3, 4), cv::FONT_HERSHEY_SIMPLEX, 0.45, cv::Scalar(0, 0, 255), 1, cv::LINE_AA);
  cv::putText(canvas, "Y", P(y) + cv::Point2d(3, -3), cv::FONT_HERSHEY_SIMPLEX, 0.45, cv::Scalar(255, 0, 0), 1, cv::LINE_AA);
  char legend[200];
  std::snprintf(legend, sizeof legend, "%d points, RMS %.3f px / %.2f mm, residuals x%.0f, grid 1 m", result.report.control_points,
                result.report.rms_px, result.report.rms_mm, magnify);
  cv::putText(canvas, legend, cv::Point(6, canvas.rows - 8), cv::FONT_HERSHEY_SIMPLEX, 0.4, cv::Scalar(255, 255, 255), 1, cv::LINE_AA);
  return canvas;
}

}  // namespace skjump
