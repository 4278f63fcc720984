#pragma once
// Landmark time series: named 2-D points per video frame, with missing values (NaN) and a
// per-point quality in [0, 1] (NaN when not known). Units are pixels (u right, v down, pixel
// centres at integer coordinates) or metres in the world frame, as `unit` says.
#include <array>
#include <string>
#include <string_view>
#include <vector>

#include <Eigen/Core>

namespace skjump {

// The seven right-side landmarks of docs/landmarks.md §1, in this order.
inline constexpr std::array<std::string_view, 7> kLandmarkNames = {
    "shoulder", "hip", "knee", "ankle", "toe", "ski_tip", "ski_tail"};

enum class LandmarkUnit { kPixels, kMetres };

struct LandmarkSeries {
  LandmarkUnit unit = LandmarkUnit::kPixels;
  std::vector<std::string> names;                  // landmark names, column order
  std::vector<int> frames;                         // video frame numbers, strictly increasing
  std::vector<std::vector<Eigen::Vector2d>> points;  // [landmark][row], NaN where missing
  std::vector<std::vector<double>> quality;        // [landmark][row], NaN where not known

  size_t rows() const { return frames.size(); }
  // Index of a landmark name, or -1.
  int IndexOf(std::string_view name) const;
  // Index of a landmark name; throws InputError naming `source` when absent.
  int Require(std::string_view name, const std::string& source) const;
  // An empty series with the given names and frames, all points missing.
  static LandmarkSeries Empty(std::vector<std::string> names, std::vector<int> frames, LandmarkUnit unit);
};

bool IsStandardLandmark(std::string_view name);

// Reads a landmark file of docs/file_formats.md §4: `frame,<name>_u,<name>_v[,<name>_q]` in pixels,
// or `<name>_x,<name>_y` in metres (`unit` chooses which columns are read). Unknown landmark
// names are refused unless `allow_any_names`; frames must be strictly increasing.
LandmarkSeries ReadLandmarkCsv(const std::string& path, LandmarkUnit unit, bool allow_any_names = false);
// Which units a landmark file holds (px columns, m columns or both).
bool LandmarkCsvHasUnit(const std::string& path, LandmarkUnit unit);

// Writes the series as CSV text (px: _u,_v,_q; m: _x,_y,_q).
std::string LandmarkCsvText(const LandmarkSeries& series);

}  // namespace skjump
