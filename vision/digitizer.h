#pragma once
// The landmark digitiser: an OpenCV (Qt) window to place, correct and track the seven
// landmarks frame by frame.
//
// The window shows the frame (scaled to fit, zoomable around the cursor with + and -), the
// points of the current frame with their names, their trajectories, a magnifier around the
// cursor with a cross-hair at the exact sub-pixel position, and the landmark list. Every edit
// is autosaved to a sidecar next to the output (`OUT.autosave.csv` with the points and
// `OUT.session.json` with the frame and landmark in use), so quitting and starting again
// resumes where the user stopped. `s` writes OUT itself. Esc, closing the window, SIGTERM and
// SIGINT all end the session the same way: the autosave and the session are flushed first.
//
// Keys: OpenCV's Qt window keeps the arrow keys for itself, so stepping uses letters (d a, e q).
// Its key queue can also lose keys typed ahead while the program is busy, so a script must not:
// with SKJUMP_DIGITIZE_LOG=1 every handled event (key, click, move, drop, quit) is acknowledged
// on stderr as "digitize: event N: ...", after its work (autosave included) is done, so a
// script can send one event, wait for its acknowledgement, and send the next.
//
// Display window: i k raise / lower the brightness, l j raise / lower the contrast (about mid
// grey), r resets; the frames of a 10-16 bit camera file arrive through the clip's automatic
// contrast window already (vision/contrast_window.h), these keys adjust what is shown only.
//
// Coordinates: the view maps image pixel centres (integers) to canvas pixel centres by
// X = (u - origin_u + 0.5) * S - 0.5 with S = display scale x zoom; clicks are mapped back
// by the inverse, so a click lands on the sub-pixel point under the mouse (1/S px steps).
#include <filesystem>
#include <string>
#include <vector>

namespace skjump {

struct DigitizerOptions {
  std::filesystem::path video;
  std::filesystem::path out;        // the landmark file written by `s`
  std::filesystem::path landmarks;  // optional starting points (landmark file)
  double fps = 0;                   // override of the container's frame rate
  double scale = 0;                 // display scale of the frame; 0 = fit about 1280x960
  bool force = false;               // allow replacing an existing OUT that is not this session's
  bool allow_gaps = false;          // an image-sequence video with missing numbers: bridge the gaps (vision/image_sequence_source.h)
  std::string window_name = "skjump digitize";
};

// The help text of the keys (also drawn as the help overlay).
std::vector<std::string> DigitizerKeyHelp();

// Runs the window until the user quits (Esc or closing the window). Throws InputError for bad
// input (unreadable video, unreadable landmark file, OUT exists without a session or --force)
// and UsageError when there is no display.
void RunDigitizer(const DigitizerOptions& options);

}  // namespace skjump
