#include "vision/landmark_file.h"

#include <cmath>
#include <stdexcept>

#include "calib/world_landmarks.h"
#include "core/csv.h"

namespace skjump {

std::string LandmarkFileText(const LandmarkSeries& pixels, const PlaneCalibration* calibration) {
  if (pixels.unit != LandmarkUnit::kPixels) throw std::invalid_argument("LandmarkFileText: series is not in pixels");
  if (!calibration) return LandmarkCsvText(pixels);
  const LandmarkSeries world = WorldLandmarks(pixels, *calibration);
  std::vector<std::string> header = {"frame"};
  for (const auto& name : pixels.names)
    for (const char* suffix : {"_u", "_v", "_q", "_x", "_y"}) header.push_back(name + suffix);
  CsvWriter writer(header);
  for (size_t r = 0; r < pixels.rows(); ++r) {
    std::vector<double> row = {static_cast<double>(pixels.frames[r])};
    for (size_t i = 0; i < pixels.names.size(); ++i) {
      row.push_back(pixels.points[i][r].x());
      row.push_back(pixels.points[i][r].y());
      row.push_back(pixels.quality[i][r]);
      row.push_back(world.points[i][r].x());
      row.push_back(world.points[i][r].y());
    }
    writer.AddRow(row);
  }
  return writer.ToString();
}

}  // namespace skjump
