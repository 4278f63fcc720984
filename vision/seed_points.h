#pragma once
// Seed points for the tracker: the landmarks' pixels on one frame, read from a landmark file
// (docs/file_formats.md §4) and checked against the video they are for.
#include <filesystem>
#include <string>
#include <vector>

#include <Eigen/Core>

namespace skjump {

struct SeedPoints {
  int frame = 0;
  std::vector<std::string> names;
  std::vector<Eigen::Vector2d> points;  // NaN: that landmark is not seeded
};

// The seeds on `seed_frame` (or, when it is negative, on the first row holding any point) of a
// landmark file. Throws InputError naming the file, frame and landmark for: no seed point,
// a seed frame outside the video's `frames`, a point outside the `width` x `height` image, an
// unknown landmark name (from ReadLandmarkCsv).
SeedPoints ReadSeedPoints(const std::filesystem::path& path, int seed_frame, int width, int height, int frames);

}  // namespace skjump
