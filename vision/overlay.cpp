#include "vision/overlay.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include <opencv2/imgproc.hpp>

namespace skjump {
namespace {

constexpr int kShift = 4;  // sub-pixel bits for OpenCV drawing
constexpr double kSubPixel = 1 << kShift;

enum Landmark { kShoulder, kHip, kKnee, kAnkle, kToe, kSkiTip, kSkiTail };

bool Valid(const Eigen::Vector2d& p) { return std::isfinite(p.x()) && std::isfinite(p.y()); }

cv::Point Fixed(const Eigen::Vector2d& p) {
  return {static_cast<int>(std::lround(p.x() * kSubPixel)), static_cast<int>(std::lround(p.y() * kSubPixel))};
}

cv::Point Rounded(const Eigen::Vector2d& p) { return {static_cast<int>(std::lround(p.x())), static_cast<int>(std::lround(p.y()))}; }

void Line(cv::Mat& image, const Eigen::Vector2d& a, const Eigen::Vector2d& b, const cv::Scalar& colour, int width) {
  if (Valid(a) && Valid(b)) cv::line(image, Fixed(a), Fixed(b), colour, width, cv::LINE_AA, kShift);
}

void Label(cv::Mat& image, const std::string& text, const Eigen::Vector2d& at, const cv::Scalar& colour, double scale) {
  if (!Valid(at)) return;
  const double font = 0.38 * scale;
  const int thickness = std::max(1, static_cast<int>(std::lround(scale)));
  cv::putText(image, text, Rounded(at), cv::FONT_HERSHEY_SIMPLEX, font, cv::Scalar(0, 0, 0), thickness + 2, cv::LINE_AA);
  cv::putText(image, text, Rounded(at), cv::FONT_HERSHEY_SIMPLEX, font, colour, thickness, cv::LINE_AA);
}

std::string Degrees(const char* name, double value) {
  char text[48];
  std::snprintf(text, sizeof text, "%s %.1f", name, value);
  return text;
}

// An arc at `centre` between the directions to `a` and `b` (the interior angle) with its value.
void AngleArc(cv::Mat& image, const Eigen::Vector2d& centre, const Eigen::Vector2d& a, const Eigen::Vector2d& b,
              double value, const char* name, const cv::Scalar& colour, const OverlayStyle& style) {
  if (!Valid(centre) || !Valid(a) || !Valid(b) || !std::isfinite(value)) return;
  const Eigen::Vector2d da = a - centre, db = b - centre;
  double start = std::atan2(da.y(), da.x()) * 180 / M_PI;
  double end = std::atan2(db.y(), db.x()) * 180 / M_PI;
  if (end < start) std::swap(start, end);
  if (end - start > 180) {
    std::swap(start, end);
    end += 360;
  }
  const double radius = 14 * style.scale;
  cv::ellipse(image, Fixed(centre), cv::Size(static_cast<int>(radius * kSubPixel), static_cast<int>(radius * kSubPixel)), 0,
              start, end, colour, std::max(1, static_cast<int>(style.scale)), cv::LINE_AA, kShift);
  const double middle = (start + end) / 2 * M_PI / 180;
  const Eigen::Vector2d text_at = centre + (radius + 6 * style.scale) * Eigen::Vector2d(std::cos(middle), std::sin(middle));
  Label(image, Degrees(name, value), text_at, colour, style.scale);
}

// A segment's angle to the horizontal: a dashed horizontal reference from `base` and the value.
// `forward` is +1 when the jump goes to the image's right, -1 to its left (text placed mirrored).
void HorizontalReference(cv::Mat& image, const Eigen::Vector2d& base, double length, double value, const char* name,
                         const cv::Scalar& colour, const Eigen::Vector2d& text_offset, double forward, const OverlayStyle& style) {
  if (!Valid(base) || !std::isfinite(value)) return;
  for (double x = 0; x < length; x += 6 * style.scale)
    Line(image, base + Eigen::Vector2d(forward * x, 0), base + Eigen::Vector2d(forward * std::min(x + 3 * style.scale, length), 0),
         colour, 1);
  // Mirrored, the label ends where it started (about 40 px of text at scale 1).
  const Eigen::Vector2d offset(forward > 0 ? text_offset.x() : -text_offset.x() - 40 * style.scale, text_offset.y());
  Label(image, Degrees(name, value), base + offset, colour, style.scale);
}

void ForceInset(cv::Mat& image, const OverlayScene& scene, double t, const OverlayStyle& style) {
  if (scene.force_t.size() < 2) return;
  const int w = static_cast<int>(150 * style.scale), h = static_cast<int>(70 * style.scale);
  const cv::Rect box(image.cols - w - 6, 6, w, h);
  cv::Mat roi = image(box);
  cv::Mat shade(roi.size(), roi.type(), cv::Scalar(30, 30, 30));
  cv::addWeighted(shade, 0.7, roi, 0.3, 0, roi);
  const auto t_range = std::minmax_element(scene.force_t.begin(), scene.force_t.end());
  const double tmin = *t_range.first, tmax = *t_range.second;
  double fmin = 0, fmax = 1;
  for (double f : scene.force_value)
    if (std::isfinite(f)) fmax = std::max(fmax, f), fmin = std::min(fmin, f);
  auto to_px = [&](double tt, double f) {
    return Eigen::Vector2d(box.x + 4 + (tt - tmin) / (tmax - tmin) * (w - 8), box.y + h - 12 - (f - fmin) / (fmax - fmin) * (h - 22));
  };
  for (size_t i = 1; i < scene.force_t.size(); ++i)
    Line(image, to_px(scene.force_t[i - 1], scene.force_value[i - 1]), to_px(scene.force_t[i], scene.force_value[i]),
         cv::Scalar(80, 220, 255), 1);
  if (t >= tmin && t <= tmax) Line(image, to_px(t, fmin), to_px(t, fmax), cv::Scalar(255, 255, 255), 1);
  Label(image, scene.force_label, Eigen::Vector2d(box.x + 4, box.y + 10 * style.scale), cv::Scalar(230, 230, 230), style.scale * 0.9);
}

}  // namespace

OverlayStyle OverlayStyle::ForImage(int width, int height) {
  OverlayStyle style;
  style.scale = std::max(1.0, std::min(width / 640.0, height / 480.0));
  return style;
}

cv::Scalar HipMarkerColour() { return cv::Scalar(255, 0, 255); }

cv::Mat DrawOverlay(const cv::Mat& image, const OverlayFrame& frame, const OverlayScene& scene, const OverlayStyle& style) {
  cv::Mat out = image.clone();
  const int line = std::max(1, static_cast<int>(std::lround(1.5 * style.scale)));
  const auto& p = frame.landmarks_px;

  for (const auto& [name, at] : scene.ground_marks_px) {
    Line(out, at + Eigen::Vector2d(0, -6 * style.scale), at + Eigen::Vector2d(0, 6 * style.scale), cv::Scalar(0, 200, 255), line);
    Label(out, name, at + Eigen::Vector2d(-8 * style.scale, 18 * style.scale), cv::Scalar(0, 200, 255), style.scale);
  }
  for (size_t i = 1; i < scene.cog_path_px.size(); ++i)
    Line(out, scene.cog_path_px[i - 1], scene.cog_path_px[i], cv::Scalar(0, 160, 0), 1);

  // Stick figure: trunk, thigh, shank, foot, skis.
  const cv::Scalar stick(255, 255, 0);
  Line(out, p[kShoulder], p[kHip], stick, line);
  Line(out, p[kHip], p[kKnee], stick, line);
  Line(out, p[kKnee], p[kAnkle], stick, line);
  Line(out, p[kAnkle], p[kToe], stick, line);
  Line(out, p[kSkiTail], p[kSkiTip], cv::Scalar(0, 140, 255), line);
  Line(out, p[kAnkle], p[kHip], cv::Scalar(200, 200, 200), 1);  // the leg line of tau
  for (size_t i = 0; i < p.size(); ++i)
    if (Valid(p[i]) && i != kHip)
      cv::circle(out, Fixed(p[i]), static_cast<int>(2.5 * style.scale * kSubPixel), cv::Scalar(0, 255, 255), -1, cv::LINE_AA, kShift);

  AngleArc(out, p[kHip], p[kShoulder], p[kKnee], frame.hip, "hip", cv::Scalar(255, 120, 255), style);
  AngleArc(out, p[kKnee], p[kHip], p[kAnkle], frame.knee, "knee", cv::Scalar(120, 255, 120), style);
  AngleArc(out, p[kAnkle], p[kHip], p[kSkiTip], frame.theta, "theta", cv::Scalar(255, 200, 120), style);
  const double reference = 40 * style.scale;
  const double forward = scene.jump_to_left ? -1 : 1;
  HorizontalReference(out, p[kAnkle], reference, frame.tau, "tau", cv::Scalar(200, 200, 200), Eigen::Vector2d(reference + 4, 4), forward, style);
  HorizontalReference(out, p[kHip], reference, frame.kappa, "kappa", cv::Scalar(255, 255, 0), Eigen::Vector2d(reference + 4, -4), forward, style);
  HorizontalReference(out, p[kSkiTail], reference, frame.gamma, "gamma", cv::Scalar(0, 140, 255), Eigen::Vector2d(-10, 16 * style.scale),
                      forward, style);

  if (Valid(frame.cog_px)) {
    cv::circle(out, Fixed(frame.cog_px), static_cast<int>(4 * style.scale * kSubPixel), cv::Scalar(0, 0, 0), -1, cv::LINE_AA, kShift);
    cv::circle(out, Fixed(frame.cog_px), static_cast<int>(3 * style.scale * kSubPixel), cv::Scalar(0, 255, 0), -1, cv::LINE_AA, kShift);
    if (Valid(frame.velocity_tip_px))
      cv::arrowedLine(out, Fixed(frame.cog_px), Fixed(frame.velocity_tip_px), cv::Scalar(0, 255, 0), line, cv::LINE_AA, kShift, 0.15);
  }
  if (Valid(p[kHip]))  // drawn last so nothing covers it
    cv::circle(out, Fixed(p[kHip]), static_cast<int>(3 * style.scale * kSubPixel), HipMarkerColour(), -1, cv::LINE_AA, kShift);

  char header[96];
  std::snprintf(header, sizeof header, "frame %d   t = %+.4f s", frame.frame, frame.t);
  Label(out, header, Eigen::Vector2d(8, 16 * style.scale), cv::Scalar(255, 255, 255), style.scale);
  if (!scene.title.empty()) Label(out, scene.title, Eigen::Vector2d(8, 32 * style.scale), cv::Scalar(255, 255, 255), style.scale);
  if (frame.is_takeoff) {
    cv::rectangle(out, cv::Rect(1, 1, out.cols - 2, out.rows - 2), cv::Scalar(0, 0, 255), std::max(2, line));
    Label(out, "TAKE-OFF (ankle at the edge)", Eigen::Vector2d(8, out.rows - 10), cv::Scalar(0, 0, 255), style.scale * 1.2);
  }
  ForceInset(out, scene, frame.t, style);
  return out;
}

}  // namespace skjump
