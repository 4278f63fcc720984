#include "kinematics/landmark_mapping.h"

#include <cmath>

#include "core/csv.h"
#include "core/error.h"
#include "core/json_file.h"

namespace skjump {

LandmarkMapping LoadLandmarkMapping(const std::filesystem::path& path) {
  const std::string file = path.string();
  const Json json = ReadJsonFile(path);
  if (!json.is_object()) throw InputError(file, "top level", "must be an object with \"landmarks\"");
  LandmarkMapping mapping;
  const std::string unit = json.value("unit", "m");
  if (unit == "m") {
    mapping.unit = LandmarkUnit::kMetres;
  } else if (unit == "px") {
    mapping.unit = LandmarkUnit::kPixels;
  } else {
    throw InputError(file, "field 'unit'", "must be \"m\" or \"px\", not \"" + unit + "\"");
  }
  mapping.scale = OptionalNumber(json, "scale", 1.0, file);
  if (!(mapping.scale > 0)) throw InputError(file, "field 'scale'", "must be positive");
  if (json.contains("frame")) mapping.frame_column = RequireString(json, "frame", file);
  if (!json.contains("landmarks") || !json.at("landmarks").is_object() || json.at("landmarks").empty())
    throw InputError(file, "field 'landmarks'", "is missing or empty", "map the landmark names to columns, e.g. {\"hip\": \"RGT\"}");
  const bool px = mapping.unit == LandmarkUnit::kPixels;
  for (const auto& [name, value] : json.at("landmarks").items()) {
    if (!IsStandardLandmark(name))
      throw InputError(file, "field 'landmarks." + name + "'", "unknown landmark '" + name + "'",
                       "use shoulder, hip, knee, ankle, toe, ski_tip or ski_tail");
    if (value.is_string()) {
      const std::string prefix = value.get<std::string>();
      mapping.columns[name] = {prefix + (px ? "_u" : "_x"), prefix + (px ? "_v" : "_y")};
    } else if (value.is_object()) {
      const std::string where = file + " (landmarks." + name + ")";
      mapping.columns[name] = {RequireString(value, px ? "u" : "x", where), RequireString(value, px ? "v" : "y", where)};
    } else {
      throw InputError(file, "field 'landmarks." + name + "'", "must be a column prefix or {\"x\": ..., \"y\": ...}");
    }
  }
  return mapping;
}

LandmarkSeries ReadMappedLandmarks(const std::string& path, const LandmarkMapping& mapping) {
  const CsvTable table = CsvTable::Read(path);
  const size_t frame_column = table.Column(mapping.frame_column);
  std::vector<int> frames(table.rows());
  for (size_t r = 0; r < table.rows(); ++r) {
    const double frame = table.Number(r, frame_column);
    if (!std::isfinite(frame) || frame != std::floor(frame))
      throw InputError(path, "line " + std::to_string(table.LineOf(r)) + ", column '" + mapping.frame_column + "'",
                       "frame must be a whole number");
    frames[r] = static_cast<int>(frame);
    if (r > 0 && frames[r] <= frames[r - 1])
      throw InputError(path, "line " + std::to_string(table.LineOf(r)), "frames are not strictly increasing",
                       "sort the rows by frame and remove duplicates");
  }
  std::vector<std::string> names;
  for (const auto& spec : kLandmarkNames)
    if (mapping.columns.count(std::string(spec))) names.emplace_back(spec);
  LandmarkSeries series = LandmarkSeries::Empty(names, frames, mapping.unit);
  for (size_t i = 0; i < names.size(); ++i) {
    const auto& [xc, yc] = mapping.columns.at(names[i]);
    const size_t cx = table.Column(xc), cy = table.Column(yc);
    for (size_t r = 0; r < table.rows(); ++r) {
      const double x = table.Number(r, cx), y = table.Number(r, cy);
      if (std::isnan(x) != std::isnan(y))
        throw InputError(path, "line " + std::to_string(table.LineOf(r)), "landmark '" + names[i] + "' (" + xc + ", " + yc +
                                                                              ") has only one coordinate");
      series.points[i][r] = Eigen::Vector2d(x, y) * mapping.scale;
    }
  }
  return series;
}

}  // namespace skjump
