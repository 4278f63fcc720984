#pragma once
// Automatic tracking of the seven landmarks through a clip from seed points on one frame.
//
// Per landmark and frame step (forward or backward in time):
//  1. prediction: the last position plus the last per-frame motion (on the first step, the
//     median motion of all landmarks found by a wide search, since the whole athlete moves
//     together at about 5 px/frame in the default 640x480 view);
//  2. search: normalised cross-correlation of an adaptive template (the landmark's look in the
//     previous frame) around the prediction, peak refined by a parabola fit;
//  3. refinement: Lucas-Kanade on the adaptive template, then a drift correction that aligns
//     the seed-frame template (accepted when it matches well and lands within 1 px);
//  4. checks: forward-backward consistency (the new look searched for in the previous frame must
//     land where the point was), the adaptive and seed-template NCC, whether the neighbourhood
//     looks like the empty scene (hidden behind the barrier, off the body), and segment
//     lengths (shoulder-hip, hip-knee, knee-ankle, ankle-toe, ski tip-tail) against the seed
//     frame's, within what an in-plane side view allows.
// Every point and frame gets a quality q in [0, 1] (1 = all checks clean). q < 0.5 is
// "flagged": reported, not trusted. A point that fails hard is lost: its coordinates are
// missing (NaN, q = 0) rather than guessed, and it is re-acquired with its seed template when it
// reappears near where its neighbours say it should be.
//
// When most seeds sit on joint markers (a bright disc in a dark ring, a white disc, concentric
// rings), the clip is treated as marked: a seed that is not on a marker is a bad seed (all its q
// capped at 0.3), a seed a pixel or two off its marker is moved onto the marker's centre
// (reported), and a hidden marker is lost until it reappears. A marker is matched on its own
// extent only (where the seeds' looks agree: disc and ring), so the scene passing behind it (a
// banner's stripes, fence posts, the table's end) neither pulls nor fails the match; its search
// stays within 0.6 of the way to the nearest other landmark and takes the nearest good peak
// (markers look alike). The empty-scene comparisons divide out each frame's light (flicker,
// a passing cloud: SceneGain).
//
// Without markers the limbs are uniform and a patch has nothing to lock onto: when all seven
// points are seeded cleanly on the body, they come from fitting an articulated model of the
// athlete to every frame instead (vision/limb_model_fit.h); otherwise from the steps above.
#include <functional>
#include <string>
#include <utility>
#include <vector>

#include <Eigen/Core>
#include <opencv2/core.hpp>

#include "core/landmarks.h"

namespace skjump {

enum class TrackDirection { kForward, kBackward, kBoth };
enum class MarkerMode { kAuto, kOn, kOff };

struct TrackerOptions {
  TrackDirection direction = TrackDirection::kBoth;
  MarkerMode markers = MarkerMode::kAuto;
  int first_frame = 0;      // track within [first_frame, last_frame]
  int last_frame = -1;      // -1 = the clip's last frame
  int template_half = 0;    // px, half-size of the templates; 0 = automatic (6 at 640 px width)
  int search_radius = 0;    // px, search around the prediction; 0 = automatic
  double length_tolerance = 0.12;  // relative change of a segment's pixel length still plausible
  bool use_background = true;      // build the empty-scene model (fixed camera) for hidden points
  std::vector<std::pair<std::string, std::string>> segments = {
      {"shoulder", "hip"}, {"hip", "knee"}, {"knee", "ankle"}, {"ankle", "toe"}, {"ski_tip", "ski_tail"}};
};

// Frame n of the clip (grey or BGR). The tracker keeps (reference-counted) cv::Mat headers of
// grey frames while it runs, so a source must not write into the pixels of a frame it has
// returned (VideoReader and a clip held in memory do not).
using FrameSource = std::function<const cv::Mat&(int)>;
// Called with (frames done, frames to do) for progress reports.
using TrackProgress = std::function<void(int, int)>;

struct PointTrackReport {
  std::string name;
  Eigen::Vector2d seed = Eigen::Vector2d::Zero();   // as given
  Eigen::Vector2d used = Eigen::Vector2d::Zero();   // after snapping onto a marker
  bool on_marker = false;
  double seed_quality = 1;      // cap on every q of this point
  std::string seed_problem;     // empty when the seed looks right
  int frames_tracked = 0;       // frames with coordinates
  int frames_flagged = 0;       // of those, q < 0.5
  int frames_lost = 0;          // frames without coordinates
  double mean_quality = 0;      // over frames with coordinates
};

struct TrackResult {
  LandmarkSeries series;                 // pixels, rows = every frame of [first, last]
  std::vector<PointTrackReport> points;  // one per seeded landmark
  bool marked = false;                   // the clip was treated as having joint markers
  std::vector<std::string> warnings;
};

// Quality below which a point is flagged.
inline constexpr double kFlaggedQuality = 0.5;

// Tracks the landmarks of `seeds` (one frame: seed_frame; NaN points are not tracked) through
// frames [options.first_frame, last] of `frames` (frame_count frames in all). Seeds must lie
// inside the image. Throws std::invalid_argument on inconsistent arguments; the caller
// validates user input first.
TrackResult TrackLandmarks(const FrameSource& frames, int frame_count, int seed_frame,
                           const std::vector<std::string>& names, const std::vector<Eigen::Vector2d>& seeds,
                           const TrackerOptions& options, const TrackProgress& progress = {});

}  // namespace skjump
