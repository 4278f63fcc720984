#pragma once
// A window in which the user clicks a few named points, one after the other, on one frame of a
// clip or on a still image: what the seed digitiser (seven landmarks on a video frame) and the
// point picker (the take-off edge on the calibration image) are made of.
//
// The side panel prompts the next point by name ("click the hip"), lists the points placed so
// far with their sub-pixel coordinates and shows a magnifier around the cursor. Keys: Enter
// accepts once every point is placed; Backspace or u undoes the last step (a click or a change
// of frame); d a / e q step 1 / 10 frames (this clears the points, which belong to one frame);
// + - 0 zoom around the cursor / reset; h shows or hides the keys; Esc or closing the window
// cancels; in the polyline mode n ends a line. With SKJUMP_DIGITIZE_LOG set every handled event is acknowledged on stderr
// (GuiEventLog), each naming the prompt then shown, so a script can follow the dialogue.
#include <functional>
#include <string>
#include <vector>

#include <Eigen/Core>
#include <opencv2/core.hpp>

#include "core/error.h"

namespace skjump {

// The user cancelled a digitising window: nothing is written. A UsageError, so the apps turn it
// into exit code 2.
class DigitizingCancelled : public UsageError {
 public:
  DigitizingCancelled() : UsageError("digitising cancelled, nothing written") {}
};

struct ClickPointsRequest {
  std::string window_name;
  std::string title;                       // first line of the panel, e.g. "seed points"
  std::vector<std::string> names;          // the points, prompted in this order
  std::function<const cv::Mat&(int)> frame;  // frame n (grey or BGR, all of one size)
  int frame_count = 1;                     // 1: a still image (no stepping)
  int start_frame = 0;
  double scale = 0;                        // display scale; 0 = fit about 1280 x 960
  // With a single point: a click once it is placed moves it (instead of being refused).
  bool click_moves_last = false;
  std::vector<std::string> notes;          // extra panel lines (why this frame, ...)
  // Polylines instead of named points: every click adds a point to the current line, n starts
  // the next line (the current one needs `min_line_points`), Enter accepts once every line has
  // them; `names` is then the prefix of the lines' names ("line" -> "line 1", "line 2", ...).
  bool polylines = false;
  int min_line_points = 3;
};

struct ClickedPoints {
  int frame = 0;
  std::vector<Eigen::Vector2d> points;  // one per name, image pixels (sub-pixel)
  std::vector<int> line_of;             // polylines: each point's line (0-based)
};

// The keys, for --help texts and the help box.
std::vector<std::string> ClickPointsKeyHelp(bool frames, bool polylines = false);

// Runs the window until the user accepts (returns the points) or cancels (throws
// DigitizingCancelled). The caller checks for a display first (RequireDisplay).
ClickedPoints ClickPoints(const ClickPointsRequest& request);

}  // namespace skjump
