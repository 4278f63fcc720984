#pragma once
// Picking one point in a window: the take-off edge (the world origin) on the calibration image,
// instead of guessing its pixel for --origin U,V. The image is shown at up to 2x, zoomable
// around the cursor (+ - 0) with a magnifier, so the click lands to a fraction of a pixel; a
// second click moves the point, Enter confirms, Esc cancels (vision/click_points.h).
#include <filesystem>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "calib/field_fit.h"

namespace skjump {

struct PickPointOptions {
  std::filesystem::path image;     // still image, or a video / clip (then its frame `frame`)
  int frame = 0;
  std::string what = "take-off edge";  // prompted as "click the take-off edge"
  double scale = 0;                // display scale; 0 = fit about 1280 x 960
  std::string window_name = "skjump pick point";
};

// The sub-pixel image point the user clicked and confirmed. Prints "pick: picked WHAT at (u, v)"
// on stderr. Throws UsageError without a display, DigitizingCancelled when the user cancels,
// InputError when the file is neither an image nor a readable video (or lacks the frame).
// Needs nothing but the options: callable with an image path.
Eigen::Vector2d PickPoint(const PickPointOptions& options);

// Picking lines straight in the world (in-run edges, rails, posts, the horizon) for the field
// calibration (calib/field_fit.h): polylines clicked on the image (or the clip's frame `frame`),
// at least 3 points each spread along the line; n ends a line, Enter accepts. Named "line 1",
// "line 2", ... with source "digitiser". Prints "pick: picked N line(s)" on stderr. Throws as
// PickPoint does.
std::vector<PixelPolyline> PickLines(const PickPointOptions& options);

// The message for a missing display (shared by the commands offering --pick-origin).
inline constexpr const char* kNoDisplayForPick =
    "no display: --pick-origin needs a window (set DISPLAY or run under xvfb-run); give --origin U,V instead";
inline constexpr const char* kNoDisplayForPickLines =
    "no display: --pick-lines needs a window (set DISPLAY or run under xvfb-run); give --lines FILE (CSV label,u,v) instead";

}  // namespace skjump
