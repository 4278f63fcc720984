#include "vision/seed_points.h"

#include "core/error.h"
#include "core/landmarks.h"

namespace skjump {

SeedPoints ReadSeedPoints(const std::filesystem::path& path, int seed_frame, int width, int height, int frames) {
  const std::string file = path.string();
  const LandmarkSeries seed_file = ReadLandmarkCsv(file, LandmarkUnit::kPixels);
  int row = -1;
  for (size_t r = 0; r < seed_file.rows() && row < 0; ++r) {
    if (seed_frame >= 0 && seed_file.frames[r] != seed_frame) continue;
    for (size_t i = 0; i < seed_file.names.size(); ++i)
      if (seed_file.points[i][r].allFinite()) row = static_cast<int>(r);
  }
  if (row < 0)
    throw InputError(file, seed_frame >= 0 ? "frame " + std::to_string(seed_frame) : "", "no seed point in the file",
                     "give at least one landmark's u,v on the seed frame");
  SeedPoints seeds;
  seeds.frame = seed_file.frames[row];
  if (seeds.frame < 0 || seeds.frame >= frames)
    throw InputError(file, "frame " + std::to_string(seeds.frame),
                     "the seed frame is not in the video (" + std::to_string(frames) + " frames)");
  seeds.names = seed_file.names;
  for (size_t i = 0; i < seeds.names.size(); ++i) {
    const Eigen::Vector2d p = seed_file.points[i][row];
    if (p.allFinite() && (p.x() < -0.5 || p.y() < -0.5 || p.x() > width - 0.5 || p.y() > height - 0.5))
      throw InputError(file, "frame " + std::to_string(seeds.frame) + ", landmark '" + seeds.names[i] + "'",
                       "seed (" + std::to_string(p.x()) + ", " + std::to_string(p.y()) + ") is outside the " +
                           std::to_string(width) + "x" + std::to_string(height) + " image",
                       "seeds are pixels (u right, v down) of the video's frames");
    seeds.points.push_back(p);
  }
  return seeds;
}

}  // namespace skjump
