#pragma once
// Lines straight in the world (the in-run's edges, the table's lip, fence rails, the horizon) as
// pixel polylines, for the plumb-line part of the field fit (field_fit.h).
//
// Lines file (CSV, header row `label,u,v`, '#' comment lines, the dialects of core/csv.h): one
// row per picked pixel, u right, v down (px, pixel centres at integers). Rows with the same label
// form one line, in the order given; a line needs at least 3 pixels spanning at least
// kMinLineSpanPx, all inside the image. Example:
//   label,u,v
//   in-run edge,12.0,301.5
//   in-run edge,180.4,322.0
//   in-run edge,350.2,341.8
#include <filesystem>
#include <string>
#include <vector>

#include "calib/field_fit.h"

namespace skjump {

inline constexpr int kMinLinePixels = 3;
inline constexpr double kMinLineSpanPx = 20;  // shorter lines show no curvature worth fitting

// Reads a lines file (format above) for an image of width x height. Throws InputError naming the
// file and line (and the line's label) for anything malformed.
std::vector<PixelPolyline> ReadPixelLines(const std::filesystem::path& path, int width, int height);
std::vector<PixelPolyline> ParsePixelLines(const std::string& text, const std::string& name, int width, int height);

// The lines file text of `lines` (label,u,v rows).
std::string PixelLinesCsv(const std::vector<PixelPolyline>& lines);

}  // namespace skjump
