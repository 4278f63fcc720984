#pragma once
// Seed points by clicking: the seven landmarks on one frame of a clip, for videos without joint
// markers (or where the automatic marker search fails). The window (vision/click_points.h)
// opens on a frame chosen automatically (ChooseSeedFrame) and prompts the landmarks by name in
// kLandmarkNames order: "click the shoulder", "click the hip", ...; d a / e q step to another
// frame if the user prefers one.
#include <filesystem>
#include <string>

#include "vision/landmark_tracker.h"
#include "vision/seed_points.h"

namespace skjump {

// Which frame to seed on, and why.
struct SeedFrameChoice {
  int frame = 0;
  bool found = false;       // false: no frame shows the athlete wholly inside; `frame` is the middle
  int first = 0, last = 0;  // the frames around the choice within 10 % of its region
  double area_px = 0;       // the athlete's foreground area on the chosen frame
  std::string reason;       // one line for the user
};

// The rule: the empty scene is the per-pixel median of frames spread over the clip
// (vision/background_model.h); on each frame (at most 400, evenly spaced) the athlete is the
// largest connected region differing from it by more than max(15, 4 x noise) grey levels. The
// choice is the frame where that region keeps 4 px from every edge of the picture and is largest:
// the whole body and skis are in view there (parts hidden behind the in-run's barrier, or cut off
// by the picture's edge, make it smaller). `first`..`last` are the frames around it whose region
// is within 10 % of it.
SeedFrameChoice ChooseSeedFrame(const FrameSource& frames, int frame_count);

struct SeedDigitizerOptions {
  std::filesystem::path video;
  double fps = 0;          // override of the container's frame rate
  int frame = -1;          // frame to open on; -1 = ChooseSeedFrame
  double scale = 0;        // display scale; 0 = fit about 1280 x 960
  std::string window_name = "skjump digitize seeds";
};

// Opens the window on the video and returns the seven clicked seeds (kLandmarkNames order) and
// their frame. Prints "digitize: seed frame N (...)" on stderr when the window opens and
// "digitize: seeds on frame N" when accepted. Throws UsageError without a display,
// DigitizingCancelled when the user cancels, InputError for an unreadable video or a --frame
// outside it. Needs nothing but the options: callable with a video path and frame rate.
SeedPoints DigitizeSeeds(const SeedDigitizerOptions& options);

// The seeds as a landmark file (one row, q = 1), what --seeds reads back.
std::string SeedPointsCsv(const SeedPoints& seeds);

// The message for a missing display (shared by the commands offering --digitize).
inline constexpr const char* kNoDisplayForDigitize =
    "no display: --digitize needs a window (set DISPLAY or run under xvfb-run); give --seeds FILE instead";

}  // namespace skjump
