#pragma once
// How much the tracked landmarks depend on where the seeds were put: the seeds moved by a few
// pixels (every landmark at once, in fixed directions, several draws) and the clip re-tracked on
// a short window around the seed frame; per landmark, how far the re-tracked points lie from the
// original track. A landmark whose track follows a 2 px seed error (no marker to snap to, a
// uniform limb) is as uncertain as its seed; one that returns to the same track is not.
// Built on TrackLandmarks alone (vision/landmark_tracker.h).
#include <string>
#include <vector>

#include "core/json_file.h"
#include "vision/landmark_tracker.h"

namespace skjump {

// A landmark that moves by more than this (RMS, px) when its seed moves by 2 px keeps more than
// half of a seed error: its track depends on where the seed was put (analysis quality warning).
inline constexpr double kSeedSensitivityWarnPx = 1.0;

struct SeedSensitivityOptions {
  double shift_px = 2.0;  // how far each seed is moved, px
  int draws = 3;          // perturbed re-trackings (directions spread evenly, landmarks decorrelated)
  int half_window = 4;    // frames tracked on each side of the seed frame
};

struct LandmarkSensitivity {
  std::string name;
  double rms_px = 0;  // RMS over draws and window frames of the distance to the original track
  double max_px = 0;  // worst of those distances
  int samples = 0;    // (draw, frame) pairs with both tracks present
};

struct SeedSensitivity {
  std::vector<LandmarkSensitivity> points;  // one per seeded landmark, in the seeds' order
  double shift_px = 0;
  int draws = 0, first_frame = 0, last_frame = 0;  // the window re-tracked
  double seconds = 0;                              // wall time of the re-trackings
};

// The seeds of `base` (the track of the whole clip with `options`) moved and re-tracked on
// [seed_frame - half_window, seed_frame + half_window] inside the options' range. Perturbed seeds
// are kept inside the image. Deterministic.
SeedSensitivity MeasureSeedSensitivity(const FrameSource& frames, int frame_count, int seed_frame,
                                       const std::vector<std::string>& names, const std::vector<Eigen::Vector2d>& seeds,
                                       const TrackerOptions& options, const TrackResult& base,
                                       const SeedSensitivityOptions& sensitivity = {});

// {"shift_px", "draws", "frames": [first, last], "seconds", "warn_px", "points": [{"name", "rms_px", "max_px", "samples"}]}
Json SeedSensitivityJson(const SeedSensitivity& sensitivity);

}  // namespace skjump
