#pragma once
// The per-trial HTML report (report.html): one self-contained page (plotting libraries and the
// overlay video inlined) that a coach opens offline. Plots are Vega-Lite specifications rendered
// by the vega libraries (core/report_page.h builds the page); this file only arranges data and
// text, all of it HTML-escaped.
#include <optional>
#include <string>
#include <vector>

#include "core/html_escape.h"
#include "core/json_file.h"
#include "core/report_page.h"  // the page builder; also Base64OfFile for the video

namespace skjump {

// What the report shows. `results` is results.json; `series` holds the per-frame and
// per-sample data of the plots:
//   "frames":      [{"t", "distance" (ankle X), "hip", "knee", "epsilon", "theta", "alpha", "gamma",
//                    "tau", "kappa", "Vx", "Vy", "beta", "DCGy"}, ...]
//   "force_curve": [{"t", "F" (N/kg), "v" (m/s), "DCG" (m)}, ...]   (optional)
//   "photocells":  [{"name", "t"}, ...]                             (optional)
//   "sticks":      [{"distance", "segment", "x", "y", "x2", "y2"}, ...] (early-flight stick figures)
//   "video":       {"frame0_time" (s, trial clock), "fps", "playback_fps", "frames"} of overlay.mp4
//                  (optional; without it the video is not linked to the plots)
// analyze writes the series as plot_data.json beside report.html, for `skjump compare`.
struct TrialReportInput {
  Json results;
  Json series;
  std::string overlay_video_base64;  // empty: no video element
  // PNG of the calibration image with the world origin and axes drawn (calib/debug_image.h);
  // empty: no such figure.
  std::string calibration_image_base64;
  // PNG of calib_error.png (the predicted calibration error over the picture); empty: none.
  std::string calibration_error_base64;
};

// How the kinematics were obtained, from results.json's "kinematics" part: the filter in one
// sentence, then one per completed landmark ("" without that part). The values taken from the
// document (landmark names, methods) go through `quote` (EscapeHtml in the report; as they are
// in analyze's summary).
std::string KinematicsMethodText(const Json& kinematics, std::string (*quote)(const std::string&) = nullptr);

// The page as text. Throws InputError when the plotting libraries are missing (run
// scripts/install-deps.sh).
std::string RenderTrialReport(const TrialReportInput& input);

// The instant the reports' time axis starts from, on the trial clock: the take-off (results'
// takeoff_posture.t); 0 (the 0 m photocell, or the video's take-off without a force file) when
// the take-off posture is missing.
double ReportTimeZero(const Json& results);

// The overlay video's frames on the reports' time axis (series "video" shifted by `t_zero`);
// nullopt without a usable "video" entry.
std::optional<VideoTimeline> ReportVideoTimeline(const Json& series, double t_zero);

// The posture keys the reports show, in order (the study's chapter-4 angles first,
// docs/kinematic_quantities.md).
const std::vector<std::string>& ReportPostureKeys();

}  // namespace skjump
