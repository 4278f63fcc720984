#pragma once
// Landmark files with other column names (public biomechanics data, a walking trial with hip,
// knee, ankle and toe markers, DeepLabCut-style names): a mapping file names, for each skjump
// landmark, the columns that hold it.
//
// mapping.json:
//   {"unit": "m",                      // "m" (world, metres after scaling) or "px"
//    "scale": 0.001,                   // optional: multiplies the coordinates (e.g. mm -> m)
//    "frame": "Frame",                 // optional: the frame-number column (default "frame")
//    "landmarks": {"hip": "RGT",       // columns RGT_x, RGT_y (RGT_u, RGT_v for px)
//                  "knee": {"x": "RKNE_X", "y": "RKNE_Z"},   // or the two columns by name
//                  ...}}
// Landmarks not named are absent; quantities that need them are omitted downstream.
#include <filesystem>
#include <map>
#include <string>
#include <utility>

#include "core/landmarks.h"

namespace skjump {

struct LandmarkMapping {
  LandmarkUnit unit = LandmarkUnit::kMetres;
  double scale = 1;
  std::string frame_column = "frame";
  std::map<std::string, std::pair<std::string, std::string>> columns;  // landmark name -> (x, y) columns
};

// Throws InputError naming the file and the field (unknown landmark names, bad unit).
LandmarkMapping LoadLandmarkMapping(const std::filesystem::path& path);

// Reads a landmark CSV through a mapping; the series carries the landmark names. Frames must be
// whole numbers, strictly increasing; cells numeric or empty (InputError with file, line, column).
LandmarkSeries ReadMappedLandmarks(const std::string& csv_path, const LandmarkMapping& mapping);

}  // namespace skjump
