#include "calib/auto_lines.h"

#include <algorithm>
#include <cmath>

#include <opencv2/imgproc.hpp>
#include <opencv2/videoio.hpp>

#include "core/error.h"

#include "calib/tag_detection.h"

namespace skjump {
namespace {

// The sub-pixel position (along the normal n, from p) of the gradient peak, NaN when weak.
double EdgeOffset(const cv::Mat& grey, const Eigen::Vector2d& p, const Eigen::Vector2d& n, const AutoLineOptions& o) {
  const int steps = static_cast<int>(std::ceil(o.search_px * 4));
  std::vector<double> profile;
  for (int k = -steps - 1; k <= steps + 1; ++k) {
    const Eigen::Vector2d q = p + n * (k * 0.25);
    profile.push_back(SampleBilinear(grey, q.x(), q.y()));
  }
  if (std::abs(profile.back() - profile.front()) < o.min_contrast) return NAN;
  int best = -1;
  double peak = 0;
  for (int i = 1; i + 1 < static_cast<int>(profile.size()); ++i) {
    const double g = std::abs(profile[i + 1] - profile[i - 1]);
    if (g > peak) peak = g, best = i;
  }
  if (best <= 1 || best + 2 >= static_cast<int>(profile.size())) return NAN;
  const double gm = std::abs(profile[best] - profile[best - 2]), g0 = peak, gp = std::abs(profile[best + 2] - profile[best]);
  const double denominator = gm - 2 * g0 + gp;
  const double sub = denominator != 0 ? 0.5 * (gm - gp) / denominator : 0;
  return (best - steps - 1 + std::clamp(sub, -0.5, 0.5)) * 0.25;
}

}  // namespace

std::vector<PixelPolyline> FindStraightEdges(const cv::Mat& grey, const AutoLineOptions& options,
                                             const std::vector<std::vector<cv::Point>>& exclude) {
  cv::Ptr<cv::LineSegmentDetector> detector = cv::createLineSegmentDetector(cv::LSD_REFINE_STD);
  std::vector<cv::Vec4f> segments;
  detector->detect(grey, segments);
  cv::Mat mask = cv::Mat::zeros(grey.size(), CV_8UC1);
  if (!exclude.empty()) cv::fillPoly(mask, exclude, cv::Scalar(255));
  const double min_length = options.min_length_fraction * grey.cols;
  std::vector<std::pair<double, cv::Vec4f>> long_ones;
  for (const auto& s : segments) {
    const double length = std::hypot(s[2] - s[0], s[3] - s[1]);
    const cv::Point mid(static_cast<int>((s[0] + s[2]) / 2), static_cast<int>((s[1] + s[3]) / 2));
    if (length >= min_length && !mask.at<uchar>(std::clamp(mid.y, 0, grey.rows - 1), std::clamp(mid.x, 0, grey.cols - 1)))
      long_ones.push_back({length, s});
  }
  std::sort(long_ones.begin(), long_ones.end(), [](const auto& a, const auto& b) { return a.first > b.first; });
  std::vector<PixelPolyline> lines;
  for (const auto& [length, s] : long_ones) {
    if (static_cast<int>(lines.size()) >= options.max_lines) break;
    const Eigen::Vector2d a(s[0], s[1]), b(s[2], s[3]);
    const Eigen::Vector2d t = (b - a).normalized(), n(-t.y(), t.x());
    // The two sides of a thin stripe are one line: skip a segment along one already kept.
    const Eigen::Vector2d mid = 0.5 * (a + b);
    if (std::any_of(lines.begin(), lines.end(), [&](const PixelPolyline& kept) {
          const Eigen::Vector2d ka = kept.pixels.front(), kb = kept.pixels.back();
          const Eigen::Vector2d kt = (kb - ka).normalized();
          const double distance = std::abs((mid - ka).x() * kt.y() - (mid - ka).y() * kt.x());
          return std::abs(kt.dot(t)) > 0.995 && distance < 4 && (mid - ka).dot(kt) > 0 && (mid - ka).dot(kt) < (kb - ka).norm();
        }))
      continue;
    PixelPolyline line{"auto " + std::to_string(lines.size() + 1), "auto", {}};
    for (double d = options.step_px; d <= length - options.step_px; d += options.step_px) {
      const Eigen::Vector2d p = a + t * d;
      const double offset = EdgeOffset(grey, p, n, options);
      if (std::isfinite(offset)) line.pixels.push_back(p + n * offset);
    }
    if (line.pixels.size() >= 0.7 * (length / options.step_px)) lines.push_back(line);
  }
  return lines;
}

std::vector<std::vector<cv::Point>> TagRegions(const cv::Mat& grey, const TagDetectorOptions& detector_options) {
  const TagDetector detector(detector_options);
  std::vector<cv::Point2f> corners;
  for (const auto& tag : detector.Detect(grey))
    for (const auto& c : tag.corners) corners.emplace_back(static_cast<float>(c.x()), static_cast<float>(c.y()));
  if (corners.size() < 3) return {};
  std::vector<cv::Point2f> hull;
  cv::convexHull(corners, hull);
  cv::Point2f centre(0, 0);
  for (const auto& p : hull) centre += p / static_cast<float>(hull.size());
  std::vector<cv::Point> grown;
  for (const auto& p : hull) grown.emplace_back(centre + 1.5f * (p - centre));
  return {grown};
}

cv::Mat FirstVideoFrameGrey(const std::filesystem::path& clip) {
  cv::VideoCapture capture(clip.string(), cv::CAP_FFMPEG);
  cv::Mat frame, grey;
  if (!capture.isOpened() || !capture.read(frame) || frame.empty())
    throw InputError(clip.string(), "", "has no frame that decodes", "give the calibration clip");
  if (frame.channels() == 1) return frame;
  cv::cvtColor(frame, grey, cv::COLOR_BGR2GRAY);
  return grey;
}

}  // namespace skjump
