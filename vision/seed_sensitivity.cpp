#include "vision/seed_sensitivity.h"

#include <algorithm>
#include <chrono>
#include <cmath>

namespace skjump {
namespace {

// Seed i of draw d moved by `shift` in a direction spread over the circle by the draw and
// decorrelated between landmarks by the golden angle.
Eigen::Vector2d Shifted(const Eigen::Vector2d& seed, int i, int d, int draws, double shift, const cv::Size& size) {
  const double angle = 2 * M_PI * (static_cast<double>(d) / draws + 0.618034 * i);
  Eigen::Vector2d moved = seed + shift * Eigen::Vector2d(std::cos(angle), std::sin(angle));
  moved.x() = std::clamp(moved.x(), 0.0, size.width - 1.0);
  moved.y() = std::clamp(moved.y(), 0.0, size.height - 1.0);
  return moved;
}

// Row of video frame `frame` in a series, or -1.
int RowOf(const LandmarkSeries& series, int frame) {
  const auto it = std::lower_bound(series.frames.begin(), series.frames.end(), frame);
  return it != series.frames.end() && *it == frame ? static_cast<int>(it - series.frames.begin()) : -1;
}

}  // namespace

SeedSensitivity MeasureSeedSensitivity(const FrameSource& frames, int frame_count, int seed_frame,
                                       const std::vector<std::string>& names, const std::vector<Eigen::Vector2d>& seeds,
                                       const TrackerOptions& options, const TrackResult& base,
                                       const SeedSensitivityOptions& sensitivity) {
  const auto start = std::chrono::steady_clock::now();
  const int last = options.last_frame < 0 ? frame_count - 1 : std::min(options.last_frame, frame_count - 1);
  TrackerOptions window = options;
  window.first_frame = std::max(options.first_frame, seed_frame - sensitivity.half_window);
  window.last_frame = std::min(last, seed_frame + sensitivity.half_window);
  const cv::Size size = frames(seed_frame).size();

  SeedSensitivity result;
  result.shift_px = sensitivity.shift_px;
  result.draws = sensitivity.draws;
  result.first_frame = window.first_frame;
  result.last_frame = window.last_frame;
  std::vector<double> sum(names.size(), 0.0);
  result.points.resize(names.size());
  for (size_t i = 0; i < names.size(); ++i) result.points[i].name = names[i];

  for (int d = 0; d < sensitivity.draws; ++d) {
    std::vector<Eigen::Vector2d> moved = seeds;
    for (size_t i = 0; i < seeds.size(); ++i)
      if (seeds[i].allFinite()) moved[i] = Shifted(seeds[i], static_cast<int>(i), d, sensitivity.draws, sensitivity.shift_px, size);
    const TrackResult again = TrackLandmarks(frames, frame_count, seed_frame, names, moved, window);
    for (size_t i = 0; i < names.size(); ++i) {
      const int a = base.series.IndexOf(names[i]), b = again.series.IndexOf(names[i]);
      if (a < 0 || b < 0) continue;
      for (int frame = window.first_frame; frame <= window.last_frame; ++frame) {
        const int row_a = RowOf(base.series, frame), row_b = RowOf(again.series, frame);
        if (row_a < 0 || row_b < 0) continue;
        const Eigen::Vector2d pa = base.series.points[a][row_a], pb = again.series.points[b][row_b];
        if (!pa.allFinite() || !pb.allFinite()) continue;
        const double distance = (pa - pb).norm();
        sum[i] += distance * distance;
        result.points[i].max_px = std::max(result.points[i].max_px, distance);
        ++result.points[i].samples;
      }
    }
  }
  for (size_t i = 0; i < names.size(); ++i)
    if (result.points[i].samples > 0) result.points[i].rms_px = std::sqrt(sum[i] / result.points[i].samples);
  result.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return result;
}

Json SeedSensitivityJson(const SeedSensitivity& sensitivity) {
  Json points = Json::array();
  for (const LandmarkSensitivity& p : sensitivity.points)
    points.push_back({{"name", p.name}, {"rms_px", p.samples ? Json(p.rms_px) : Json(nullptr)},
                      {"max_px", p.samples ? Json(p.max_px) : Json(nullptr)}, {"samples", p.samples}});
  return {{"shift_px", sensitivity.shift_px}, {"draws", sensitivity.draws},
          {"frames", {sensitivity.first_frame, sensitivity.last_frame}}, {"seconds", sensitivity.seconds},
          {"warn_px", kSeedSensitivityWarnPx}, {"points", points}};
}

}  // namespace skjump
