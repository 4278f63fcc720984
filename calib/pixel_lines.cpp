#include "calib/pixel_lines.h"

#include <cmath>
#include <map>

#include "core/csv.h"
#include "core/error.h"
#include "core/string_printf.h"

namespace skjump {

std::vector<PixelPolyline> ParsePixelLines(const std::string& text, const std::string& name, int width, int height) {
  const CsvTable table = CsvTable::Parse(text, name);
  for (const char* column : {"label", "u", "v"})
    if (!table.HasColumn(column))
      throw InputError(name, "header", std::string("has no column '") + column + "'",
                       "start the file with the header label,u,v (one row per pixel picked along a straight line)");
  const size_t cl = table.Column("label"), cu = table.Column("u"), cv = table.Column("v");
  std::vector<PixelPolyline> lines;
  std::map<std::string, size_t> index;
  std::map<std::string, int> first_line;
  for (size_t row = 0; row < table.rows(); ++row) {
    const std::string where = "line " + std::to_string(table.LineOf(row));
    const std::string label = table.Cell(row, cl);
    if (label.empty()) throw InputError(name, where + ", column 'label'", "is empty", "name the line each pixel belongs to");
    const double u = table.Number(row, cu), v = table.Number(row, cv);
    if (!std::isfinite(u) || !std::isfinite(v))
      throw InputError(name, where, "has no pixel u,v", "give u and v in pixels (u right, v down)");
    if (u < -0.5 || v < -0.5 || u > width - 0.5 || v > height - 0.5)
      throw InputError(name, where, StringPrintf("pixel (%.1f, %.1f) is outside the %dx%d image", u, v, width, height),
                       "give pixels of the calibration image (or the video)");
    auto [it, added] = index.emplace(label, lines.size());
    if (added) {
      lines.push_back({label, name + ":" + std::to_string(table.LineOf(row)), {}});
      first_line[label] = table.LineOf(row);
    }
    lines[it->second].pixels.emplace_back(u, v);
  }
  if (lines.empty()) throw InputError(name, "", "has no lines", "add rows label,u,v along straight edges");
  for (const auto& line : lines) {
    const std::string where = "line " + std::to_string(first_line[line.label]) + " (line '" + line.label + "')";
    if (static_cast<int>(line.pixels.size()) < kMinLinePixels)
      throw InputError(name, where, "has " + std::to_string(line.pixels.size()) + " pixel(s)",
                       "give at least " + std::to_string(kMinLinePixels) + " pixels along each straight line, spread over its length");
    double span = 0;
    for (const auto& p : line.pixels)
      for (const auto& q : line.pixels) span = std::max(span, (p - q).norm());
    if (span < kMinLineSpanPx)
      throw InputError(name, where, StringPrintf("spans only %.1f px", span),
                       StringPrintf("pick pixels at least %.0f px apart along the line (its ends and middle)", kMinLineSpanPx));
  }
  return lines;
}

std::vector<PixelPolyline> ReadPixelLines(const std::filesystem::path& path, int width, int height) {
  if (!std::filesystem::is_regular_file(path))
    throw InputError(path.string(), "", "cannot be read", "check the path of the lines file (--lines)");
  return ParsePixelLines(ReadCsvText(path.string()), path.string(), width, height);
}

std::string PixelLinesCsv(const std::vector<PixelPolyline>& lines) {
  std::string out = "label,u,v\n";
  for (const auto& line : lines)
    for (const auto& p : line.pixels) out += line.label + "," + FormatNumber(p.x()) + "," + FormatNumber(p.y()) + "\n";
  return out;
}

}  // namespace skjump
