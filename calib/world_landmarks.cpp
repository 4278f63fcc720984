#include "calib/world_landmarks.h"

#include <cmath>
#include <cstdio>

#include "core/error.h"

namespace skjump {

LandmarkSeries WorldLandmarks(const LandmarkSeries& pixels, const PlaneCalibration& calibration) {
  LandmarkSeries world = pixels;
  world.unit = LandmarkUnit::kMetres;
  for (auto& track : world.points)
    for (auto& p : track)
      if (std::isfinite(p.x()) && std::isfinite(p.y())) p = calibration.ToWorld(p);
  return world;
}

void CheckLandmarksInsideImage(const LandmarkSeries& pixels, const PlaneCalibration& calibration,
                               const std::string& source) {
  if (calibration.width() <= 0 || calibration.height() <= 0) return;
  const double margin = 1.0;
  for (size_t i = 0; i < pixels.names.size(); ++i)
    for (size_t r = 0; r < pixels.rows(); ++r) {
      const Eigen::Vector2d& p = pixels.points[i][r];
      if (!std::isfinite(p.x())) continue;
      if (p.x() < -0.5 - margin || p.y() < -0.5 - margin || p.x() > calibration.width() - 0.5 + margin ||
          p.y() > calibration.height() - 0.5 + margin) {
        char text[200];
        std::snprintf(text, sizeof text, "landmark '%s' at (%.1f, %.1f) px lies outside the %dx%d image of the calibration",
                      pixels.names[i].c_str(), p.x(), p.y(), calibration.width(), calibration.height());
        throw InputError(source, "frame " + std::to_string(pixels.frames[r]) + ", column '" + pixels.names[i] + "_u'",
                         text, "use the calibration made for this video (same image size)");
      }
    }
}

}  // namespace skjump
