#include "calib/control_points.h"

#include <cmath>

#include "core/csv.h"
#include "core/error.h"

namespace skjump {

const char* PointSystemName(PointSystem system) { return system == PointSystem::kWorld ? "world" : "frame"; }

Eigen::Vector2d FrameTagCentre(int id, double frame_size) {
  switch (id) {
    case 0: return {0, 0};
    case 1: return {frame_size, 0};
    case 2: return {frame_size, frame_size};
    case 3: return {0, frame_size};
    default: return {NAN, NAN};
  }
}

std::vector<ControlPoint> FrameTagControlPoints(const std::vector<TagDetection>& tags, double tag_size,
                                                double frame_size, double rotation_deg) {
  static const char* kCornerNames[4] = {"BL", "BR", "TR", "TL"};
  const Eigen::Vector2d local_offsets[4] = {{-1, -1}, {1, -1}, {1, 1}, {-1, 1}};  // frame system, y up
  const double r = rotation_deg * M_PI / 180, c = std::cos(r), s = std::sin(r);
  std::vector<ControlPoint> points;
  for (const auto& tag : tags) {
    if (tag.id < 0 || tag.id > 3) continue;
    // Expected image direction of each mounted corner from the tag centre (image v points down).
    Eigen::Vector2d expected[4];
    for (int i = 0; i < 4; ++i) {
      const Eigen::Vector2d w(c * local_offsets[i].x() - s * local_offsets[i].y(), s * local_offsets[i].x() + c * local_offsets[i].y());
      expected[i] = Eigen::Vector2d(w.x(), -w.y()).normalized();
    }
    int best_shift = 0;
    double best_score = -1e9;
    for (int shift = 0; shift < 4; ++shift) {
      double score = 0;
      for (int i = 0; i < 4; ++i) score += (tag.corners[(i + shift) % 4] - tag.centre).normalized().dot(expected[i]);
      if (score > best_score) {
        best_score = score;
        best_shift = shift;
      }
    }
    const Eigen::Vector2d centre = FrameTagCentre(tag.id, frame_size);
    for (int i = 0; i < 4; ++i) {
      ControlPoint point;
      point.label = "tag" + std::to_string(tag.id) + "_" + kCornerNames[i];
      point.pixel = tag.corners[(i + best_shift) % 4];
      point.position = centre + tag_size / 2 * local_offsets[i];
      point.system = PointSystem::kFrame;
      point.tag_id = tag.id;
      points.push_back(point);
    }
  }
  return points;
}

std::vector<ControlPoint> ParseControlPoints(const std::string& text, const std::string& name) {
  const CsvTable table = CsvTable::Parse(text, name);
  const size_t cu = table.Column("u"), cv = table.Column("v"), cx = table.Column("x"), cy = table.Column("y");
  const bool has_label = table.HasColumn("label"), has_system = table.HasColumn("system");
  std::vector<ControlPoint> points;
  for (size_t row = 0; row < table.rows(); ++row) {
    ControlPoint point;
    const std::string line = "line " + std::to_string(table.LineOf(row));
    const double values[4] = {table.Number(row, cu), table.Number(row, cv), table.Number(row, cx), table.Number(row, cy)};
    const char* names[4] = {"u", "v", "x", "y"};
    for (int i = 0; i < 4; ++i)
      if (!std::isfinite(values[i]))
        throw InputError(name, line + ", column '" + names[i] + "'", "is empty or not a number",
                         "every control point needs u,v (px) and x,y (m)");
    point.pixel = {values[0], values[1]};
    point.position = {values[2], values[3]};
    point.label = has_label ? table.Cell(row, table.Column("label")) : "";
    if (point.label.empty()) point.label = "line" + std::to_string(table.LineOf(row));
    if (has_system) {
      const std::string system = table.Cell(row, table.Column("system"));
      if (system == "world" || system.empty())
        point.system = PointSystem::kWorld;
      else if (system == "frame")
        point.system = PointSystem::kFrame;
      else
        throw InputError(name, line + ", column 'system'", "is '" + system + "'",
                         "use 'world' (take-off frame, origin at the edge) or 'frame' (the 2 m frame's own axes)");
    }
    points.push_back(point);
  }
  if (points.empty()) throw InputError(name, "", "has no control points", "add rows u,v,x,y");
  return points;
}

std::vector<ControlPoint> ReadControlPoints(const std::filesystem::path& path) {
  if (!std::filesystem::is_regular_file(path))
    throw InputError(path.string(), "", "cannot be read", "check the path of the points file");
  return ParseControlPoints(ReadCsvText(path.string()), path.string());
}

}  // namespace skjump
