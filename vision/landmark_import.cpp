#include "vision/landmark_import.h"

#include <algorithm>
#include <cmath>
#include <set>
#include <sstream>

#include "core/csv.h"
#include "core/error.h"

namespace skjump {
namespace {

double ToNumber(const std::string& text, const std::string& path, size_t line, size_t column, bool decimal_comma) {
  return ParseCsvNumber(text, path, "line " + std::to_string(line) + ", column " + std::to_string(column + 1), decimal_comma);
}

// Frame number from the first cell: an integer, or the last run of digits of an image path.
int FrameOf(const std::string& cell, const std::string& path, size_t line) {
  size_t end = cell.size();
  while (end > 0 && !std::isdigit(static_cast<unsigned char>(cell[end - 1]))) --end;
  size_t begin = end;
  while (begin > 0 && std::isdigit(static_cast<unsigned char>(cell[begin - 1]))) --begin;
  if (begin == end)
    throw InputError(path, "line " + std::to_string(line), "the first cell '" + cell + "' holds no frame number",
                     "DeepLabCut rows start with the frame index or the image's file name");
  if (end - begin > 8)  // 10^8 frames: over four days at 240 fps
    throw InputError(path, "line " + std::to_string(line), "the frame number " + cell.substr(begin, end - begin) + " is too large",
                     "frame numbers count video frames (at most 99999999)");
  return std::stoi(cell.substr(begin, end - begin));
}

std::string MapName(const std::string& name, const std::map<std::string, std::string>& name_map) {
  const auto it = name_map.find(name);
  if (it != name_map.end()) return it->second;
  return IsStandardLandmark(name) ? name : std::string();
}

void CheckMapTargets(const std::map<std::string, std::string>& name_map, const std::string& source) {
  for (const auto& [from, to] : name_map)
    if (!IsStandardLandmark(to))
      throw InputError(source, "name map '" + from + "=" + to + "'", "'" + to + "' is not a landmark name",
                       "map to shoulder, hip, knee, ankle, toe, ski_tip or ski_tail");
}

}  // namespace

std::map<std::string, std::string> ParseNameMap(const std::vector<std::string>& items) {
  std::map<std::string, std::string> map;
  for (const auto& item : items) {
    std::stringstream stream(item);
    std::string pair;
    while (std::getline(stream, pair, ',')) {
      if (pair.empty()) continue;
      const auto eq = pair.find('=');
      if (eq == std::string::npos || eq == 0 || eq + 1 == pair.size())
        throw UsageError("name map item '" + pair + "' is not of the form name=landmark");
      map[pair.substr(0, eq)] = pair.substr(eq + 1);
    }
  }
  return map;
}

ImportedLandmarks ReadDeepLabCutCsv(const std::string& path, const std::map<std::string, std::string>& name_map,
                                    const std::string& individual) {
  CheckMapTargets(name_map, path);
  const std::string text = ReadCsvText(path);
  const CsvDialect dialect = DetectCsvDialect(text, path);
  const std::vector<std::string> lines = SplitCsvText(text);
  std::vector<std::string> individuals, bodyparts, coords;
  std::vector<std::pair<size_t, std::vector<std::string>>> data;
  for (size_t k = 0; k < lines.size(); ++k) {
    const size_t line_number = k + 1;
    if (lines[k].empty()) continue;
    auto cells = SplitCsvLine(lines[k], dialect.delimiter);
    if (coords.empty()) {
      const std::string& label = cells[0];
      if (label == "scorer") continue;
      if (label == "individuals") individuals = cells;
      else if (label == "bodyparts") bodyparts = cells;
      else if (label == "coords") coords = cells;
      else
        throw InputError(path, "line " + std::to_string(line_number), "unexpected header row '" + VisibleText(label) + "'",
                         "a DeepLabCut CSV starts with the rows scorer, [individuals,] bodyparts, coords");
      continue;
    }
    if (cells.size() != coords.size())
      throw InputError(path, "line " + std::to_string(line_number),
                       "has " + std::to_string(cells.size()) + " cells, the header " + std::to_string(coords.size()),
                       "the file may be truncated");
    data.emplace_back(line_number, std::move(cells));
  }
  if (bodyparts.empty() || coords.empty())
    throw InputError(path, "header", "no 'bodyparts' and 'coords' rows", "is this a DeepLabCut CSV (not its .h5)?");
  if (bodyparts.size() != coords.size() || (!individuals.empty() && individuals.size() != coords.size()))
    throw InputError(path, "header", "the header rows have different lengths");
  std::string chosen = individual;
  if (!individuals.empty() && chosen.empty()) chosen = individuals.size() > 1 ? individuals[1] : "";
  // Columns of each landmark: x, y, likelihood.
  struct Columns {
    int x = -1, y = -1, likelihood = -1;
  };
  std::map<std::string, Columns> columns;
  std::set<std::string> skipped;
  std::vector<std::string> order;
  for (size_t c = 1; c < coords.size(); ++c) {
    if (!individuals.empty() && individuals[c] != chosen) continue;
    const std::string name = MapName(bodyparts[c], name_map);
    if (name.empty()) {
      skipped.insert(bodyparts[c]);
      continue;
    }
    if (!columns.count(name)) order.push_back(name);
    Columns& col = columns[name];
    if (coords[c] == "x") col.x = static_cast<int>(c);
    else if (coords[c] == "y") col.y = static_cast<int>(c);
    else if (coords[c] == "likelihood") col.likelihood = static_cast<int>(c);
  }
  if (!individuals.empty() && columns.empty() && skipped.empty())
    throw InputError(path, "individuals row", "no individual '" + chosen + "'");
  if (columns.empty())
    throw InputError(path, "bodyparts row", "no body part maps to a landmark",
                     "give a name map, e.g. --map RKnee=knee,RHip=hip");
  for (const auto& [name, col] : columns)
    if (col.x < 0 || col.y < 0) throw InputError(path, "coords row", "body part for '" + name + "' lacks x or y");
  // Standard order of landmarks.
  std::sort(order.begin(), order.end(), [](const std::string& a, const std::string& b) {
    auto rank = [](const std::string& n) { return std::find(kLandmarkNames.begin(), kLandmarkNames.end(), n) - kLandmarkNames.begin(); };
    return rank(a) < rank(b);
  });
  std::vector<int> frames;
  for (const auto& [number, cells] : data) {
    frames.push_back(FrameOf(cells[0], path, number));
    if (frames.size() > 1 && frames.back() <= frames[frames.size() - 2])
      throw InputError(path, "line " + std::to_string(number), "frames are not strictly increasing");
  }
  ImportedLandmarks imported;
  imported.series = LandmarkSeries::Empty(order, frames, LandmarkUnit::kPixels);
  for (size_t i = 0; i < order.size(); ++i) {
    const Columns& col = columns[order[i]];
    for (size_t r = 0; r < data.size(); ++r) {
      const auto& [number, cells] = data[r];
      const bool comma = dialect.decimal_comma;
      const double x = ToNumber(cells[col.x], path, number, col.x, comma), y = ToNumber(cells[col.y], path, number, col.y, comma);
      const double q = col.likelihood >= 0 ? ToNumber(cells[col.likelihood], path, number, col.likelihood, comma) : std::nan("");
      if (std::isnan(x) || std::isnan(y)) continue;
      imported.series.points[i][r] = Eigen::Vector2d(x, y);
      imported.series.quality[i][r] = std::isnan(q) ? q : std::clamp(q, 0.0, 1.0);
    }
  }
  imported.skipped.assign(skipped.begin(), skipped.end());
  return imported;
}

LandmarkSeries ReadPointCsvs(const std::map<std::string, std::string>& files) {
  if (files.empty()) throw UsageError("no point files given");
  std::set<int> all_frames;
  struct Loaded {
    std::string name;
    std::map<int, std::pair<Eigen::Vector2d, double>> rows;
  };
  std::vector<Loaded> loaded;
  for (const auto& [name, path] : files) {
    if (!IsStandardLandmark(name))
      throw InputError(path, "", "'" + name + "' is not a landmark name", "use shoulder, hip, knee, ankle, toe, ski_tip or ski_tail");
    const CsvTable table = CsvTable::Read(path);
    const size_t cf = table.Column("frame"), cx = table.Column("x"), cy = table.Column("y");
    const bool has_l = table.HasColumn("likelihood"), has_q = table.HasColumn("q");
    const size_t cq = has_l ? table.Column("likelihood") : has_q ? table.Column("q") : 0;
    Loaded points{name, {}};
    for (size_t r = 0; r < table.rows(); ++r) {
      const double frame = table.Number(r, cf);
      if (!std::isfinite(frame) || frame != std::floor(frame))
        throw InputError(path, "line " + std::to_string(table.LineOf(r)), "frame must be a whole number");
      if (points.rows.count(static_cast<int>(frame)))
        throw InputError(path, "line " + std::to_string(table.LineOf(r)), "frame " + std::to_string(int(frame)) + " appears twice");
      const double x = table.Number(r, cx), y = table.Number(r, cy);
      if (std::isnan(x) != std::isnan(y))
        throw InputError(path, "line " + std::to_string(table.LineOf(r)), "only one coordinate given");
      const double q = (has_l || has_q) ? table.Number(r, cq) : std::nan("");
      points.rows[static_cast<int>(frame)] = {Eigen::Vector2d(x, y), q};
      all_frames.insert(static_cast<int>(frame));
    }
    loaded.push_back(std::move(points));
  }
  std::vector<std::string> names;
  for (auto landmark : kLandmarkNames)
    for (const auto& l : loaded)
      if (l.name == landmark) names.push_back(l.name);
  std::vector<int> frames(all_frames.begin(), all_frames.end());
  LandmarkSeries series = LandmarkSeries::Empty(names, frames, LandmarkUnit::kPixels);
  for (const auto& l : loaded) {
    const int i = series.IndexOf(l.name);
    for (size_t r = 0; r < frames.size(); ++r) {
      const auto it = l.rows.find(frames[r]);
      if (it == l.rows.end() || !it->second.first.allFinite()) continue;
      series.points[i][r] = it->second.first;
      series.quality[i][r] = it->second.second;
    }
  }
  return series;
}

}  // namespace skjump
