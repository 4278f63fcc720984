#include "core/landmarks.h"

#include <algorithm>
#include <cmath>
#include <map>

#include "core/csv.h"
#include "core/error.h"

namespace skjump {
namespace {

const char* Suffix(LandmarkUnit unit, int axis) {
  if (unit == LandmarkUnit::kPixels) return axis == 0 ? "_u" : "_v";
  return axis == 0 ? "_x" : "_y";
}

bool EndsWith(const std::string& text, const std::string& suffix) {
  return text.size() > suffix.size() && text.compare(text.size() - suffix.size(), suffix.size(), suffix) == 0;
}

}  // namespace

int LandmarkSeries::IndexOf(std::string_view name) const {
  const auto it = std::find(names.begin(), names.end(), name);
  return it == names.end() ? -1 : static_cast<int>(it - names.begin());
}

int LandmarkSeries::Require(std::string_view name, const std::string& source) const {
  const int index = IndexOf(name);
  if (index < 0)
    throw InputError(source, "header", "no landmark '" + std::string(name) + "'",
                     "digitise or track it, or map another column to it");
  return index;
}

LandmarkSeries LandmarkSeries::Empty(std::vector<std::string> names, std::vector<int> frames, LandmarkUnit unit) {
  LandmarkSeries series;
  series.unit = unit;
  series.names = std::move(names);
  series.frames = std::move(frames);
  const Eigen::Vector2d missing(std::nan(""), std::nan(""));
  series.points.assign(series.names.size(), std::vector<Eigen::Vector2d>(series.frames.size(), missing));
  series.quality.assign(series.names.size(), std::vector<double>(series.frames.size(), std::nan("")));
  return series;
}

bool IsStandardLandmark(std::string_view name) {
  return std::find(kLandmarkNames.begin(), kLandmarkNames.end(), name) != kLandmarkNames.end();
}

bool LandmarkCsvHasUnit(const std::string& path, LandmarkUnit unit) {
  const CsvTable table = CsvTable::Read(path);
  for (const auto& column : table.header())
    if (EndsWith(column, Suffix(unit, 0))) return true;
  return false;
}

LandmarkSeries ReadLandmarkCsv(const std::string& path, LandmarkUnit unit, bool allow_any_names) {
  const CsvTable table = CsvTable::Read(path);
  const size_t frame_column = table.Column("frame");
  std::vector<std::string> names;
  for (const auto& column : table.header()) {
    if (!EndsWith(column, Suffix(unit, 0))) continue;
    const std::string name = column.substr(0, column.size() - 2);
    if (!allow_any_names && !IsStandardLandmark(name))
      throw InputError(path, "column '" + VisibleText(column) + "'", "unknown landmark '" + VisibleText(name) + "'",
                       "use shoulder, hip, knee, ankle, toe, ski_tip, ski_tail, or a mapping file");
    if (!table.HasColumn(name + Suffix(unit, 1)))
      throw InputError(path, "header", "column '" + VisibleText(column) + "' has no partner '" + VisibleText(name) + Suffix(unit, 1) + "'");
    names.push_back(name);
  }
  if (names.empty())
    throw InputError(path, "header",
                     std::string("no landmark columns in ") + (unit == LandmarkUnit::kPixels ? "pixels (<name>_u,<name>_v)" : "metres (<name>_x,<name>_y)"),
                     "expected columns such as hip_u,hip_v");
  std::vector<int> frames(table.rows());
  for (size_t r = 0; r < table.rows(); ++r) {
    const double frame = table.Number(r, frame_column);
    if (!std::isfinite(frame) || frame != std::floor(frame))
      throw InputError(path, "line " + std::to_string(table.LineOf(r)) + ", column 'frame'", "frame must be a whole number");
    frames[r] = static_cast<int>(frame);
    if (r > 0 && frames[r] <= frames[r - 1])
      throw InputError(path, "line " + std::to_string(table.LineOf(r)), "frames are not strictly increasing",
                       "sort the rows by frame and remove duplicates");
  }
  LandmarkSeries series = LandmarkSeries::Empty(names, frames, unit);
  for (size_t i = 0; i < names.size(); ++i) {
    const size_t cx = table.Column(names[i] + Suffix(unit, 0));
    const size_t cy = table.Column(names[i] + Suffix(unit, 1));
    const bool has_quality = table.HasColumn(names[i] + "_q");
    const size_t cq = has_quality ? table.Column(names[i] + "_q") : 0;
    for (size_t r = 0; r < table.rows(); ++r) {
      const double x = table.Number(r, cx), y = table.Number(r, cy);
      if (std::isnan(x) != std::isnan(y))
        throw InputError(path, "line " + std::to_string(table.LineOf(r)), "landmark '" + names[i] + "' has only one coordinate",
                         "give both coordinates or leave both empty");
      series.points[i][r] = Eigen::Vector2d(x, y);
      if (has_quality) series.quality[i][r] = table.Number(r, cq);
    }
  }
  return series;
}

std::string LandmarkCsvText(const LandmarkSeries& series) {
  std::vector<std::string> header = {"frame"};
  for (const auto& name : series.names) {
    header.push_back(name + Suffix(series.unit, 0));
    header.push_back(name + Suffix(series.unit, 1));
    header.push_back(name + "_q");
  }
  CsvWriter writer(header);
  for (size_t r = 0; r < series.rows(); ++r) {
    std::vector<double> row = {static_cast<double>(series.frames[r])};
    for (size_t i = 0; i < series.names.size(); ++i) {
      row.push_back(series.points[i][r].x());
      row.push_back(series.points[i][r].y());
      row.push_back(series.quality[i][r]);
    }
    writer.AddRow(row);
  }
  return writer.ToString();
}

}  // namespace skjump
