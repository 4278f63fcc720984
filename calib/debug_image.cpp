#include "calib/debug_image.h"

#include <cmath>
#include <cstdio>
#include <string>
#include <tuple>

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

void Label(cv::Mat& canvas, const std::string& text, const cv::Point2d& at, const cv::Scalar& colour) {
  // A dark outline keeps the label readable on the bright frame plates and the grey sky alike.
  cv::putText(canvas, text, at, cv::FONT_HERSHEY_SIMPLEX, 0.45, cv::Scalar(0, 0, 0), 3, cv::LINE_AA);
  cv::putText(canvas, text, at, cv::FONT_HERSHEY_SIMPLEX, 0.45, colour, 1, cv::LINE_AA);
}

bool Inside(const cv::Mat& canvas, const Eigen::Vector2d& p) {
  return p.allFinite() && p.x() >= 0 && p.y() >= 0 && p.x() < canvas.cols && p.y() < canvas.rows;
}

// The world origin (the take-off edge) marked by a ring and cross, the X (red) and Y (blue) axes
// 1 m long with ticks every 0.25 m, labelled: a wrong origin or a swapped axis is seen at once.
// An origin outside the image is said in words at the top.
void DrawOriginAndAxes(cv::Mat& canvas, const PlaneCalibration& calibration) {
  const Eigen::Vector2d o = calibration.ToPixel({0, 0});
  const cv::Scalar red(0, 0, 255), blue(255, 0, 0), yellow(0, 255, 255);
  for (const auto& [direction, colour, name] : {std::tuple{Eigen::Vector2d(1, 0), red, "X"}, std::tuple{Eigen::Vector2d(0, 1), blue, "Y"}}) {
    Polyline(canvas, calibration, {0, 0}, direction, colour, 2);
    const Eigen::Vector2d tip = calibration.ToPixel(direction), before = calibration.ToPixel(0.85 * direction);
    if (tip.allFinite() && before.allFinite()) cv::arrowedLine(canvas, S(before), S(tip), colour, 2, cv::LINE_AA, kShift, 1.0);
    const Eigen::Vector2d normal = Eigen::Vector2d(-direction.y(), direction.x()) * 0.03;
    for (double at : {0.25, 0.5, 0.75}) {
      const Eigen::Vector2d a = calibration.ToPixel(at * direction - normal), b = calibration.ToPixel(at * direction + normal);
      if (a.allFinite() && b.allFinite()) cv::line(canvas, S(a), S(b), colour, 1, cv::LINE_AA, kShift);
    }
    if (tip.allFinite()) Label(canvas, std::string(name) + " 1 m", P(tip) + cv::Point2d(4, direction.x() > 0 ? 14 : -4), colour);
  }
  if (Inside(canvas, o)) {
    cv::circle(canvas, S(o), 6 << kShift, yellow, 2, cv::LINE_AA, kShift);
    cv::line(canvas, S(o + Eigen::Vector2d(-9, 0)), S(o + Eigen::Vector2d(9, 0)), yellow, 1, cv::LINE_AA, kShift);
    cv::line(canvas, S(o + Eigen::Vector2d(0, -9)), S(o + Eigen::Vector2d(0, 9)), yellow, 1, cv::LINE_AA, kShift);
    Label(canvas, "origin (0, 0): take-off edge", P(o) + cv::Point2d(-60, 24), yellow);
  } else {
    char text[160];
    std::snprintf(text, sizeof text, "origin (take-off edge) outside the image, at pixel (%.0f, %.0f)", o.x(), o.y());
    Label(canvas, text, cv::Point(6, 16), yellow);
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
  DrawOriginAndAxes(canvas, calibration);
  char legend[200];
  std::snprintf(legend, sizeof legend, "%d points, RMS %.3f px / %.2f mm, residuals x%.0f, grid 1 m, distortion %s", result.report.control_points,
                result.report.rms_px, result.report.rms_mm, magnify, result.report.distortion.empty() ? "?" : result.report.distortion.c_str());
  cv::putText(canvas, legend, cv::Point(6, canvas.rows - 8), cv::FONT_HERSHEY_SIMPLEX, 0.4, cv::Scalar(255, 255, 255), 1, cv::LINE_AA);
  return canvas;
}

}  // namespace skjump
