#pragma once
// Seed points without hand work: the frame of a clip where the seven joint markers are all seen
// and can be named, found by scanning the clip (coarse to fine), with the markers' centres as
// the tracker's seeds. Only for clips with joint markers (vision/marker_detector.h); a clip
// without them needs seeds from a file or the digitiser.
//
// Blobs found at the same place on a third or more of a dozen frames spread over the clip belong
// to the static scene (bright clouds, snow texture: a fixed camera) and are set aside. A frame
// qualifies when at least seven and at most `max_blobs` marker-like blobs remain (more means
// clutter a wrong seven could be taken from), the seven strongest stand out in contrast from
// the rest (painted markers against a limb's edge or glint), AssignMarkersWithCost names seven of them with body-like proportions, none lies within
// `border` px of the image edge (a marker cut by the edge has a biased centre), and the frames
// just before and after name them again where a moving athlete can be. Among
// qualifying frames the one with the lowest misfit (then the fewest blobs) is chosen.
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "vision/landmark_tracker.h"
#include "vision/marker_detector.h"

namespace skjump {

struct SeedSearchOptions {
  int background_frames = 12;  // frames spread over the clip that tell the static scene's blobs
  int coarse_frames = 24;   // frames examined evenly over the clip in the first pass
  int max_blobs = 12;       // more marker-like blobs than this: the frame is too cluttered
  double min_contrast = 100;  // grey levels, disc minus ring: painted markers (limbs' edges, glint: < 100)
  double stand_out = 1.3;   // the 7th strongest blob's contrast at least this times the 8th's
  double border = 3;        // px at 640 px width: markers this near the edge are not trusted
  double max_step = 0.25;   // the most a marker may move between neighbouring frames (x ski length)
  // Where the jump goes in the image (e.g. from the calibration's world X); auto: each frame's
  // markers named the more body-like way (marker_detector.h).
  JumpSide jump_side = JumpSide::kAuto;
};

struct AutoSeeds {
  int frame = -1;
  std::vector<std::string> names;       // kLandmarkNames
  std::vector<Eigen::Vector2d> points;  // px, the markers' centres on `frame`
  double cost = 0;                      // misfit of the proportions (AssignMarkersWithCost)
  int blobs = 0;                        // marker-like blobs on `frame`
  JumpSide side = JumpSide::kRight;     // where the ski tip points (the jump direction in the image)
};

struct SeedFrameSearch {
  std::optional<AutoSeeds> seeds;
  int frames_examined = 0;  // as seed frames (besides those sampled for the static scene)
  std::string problem;  // why no frame qualified (empty when seeds were found)
};

// Called with (frames searched for blobs, frames planned so far).
using SeedSearchProgress = std::function<void(int, int)>;

// Scans frames [0, frame_count) of `frames` for the seed frame. `first`/`last` (>= 0) restrict
// the scan to that range (e.g. a frame the user chose: first = last = that frame).
SeedFrameSearch FindSeedFrame(const FrameSource& frames, int frame_count, const SeedSearchOptions& options = {},
                              const SeedSearchProgress& progress = {}, int first = -1, int last = -1);

}  // namespace skjump
