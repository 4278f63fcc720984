#pragma once
// The per-trial HTML report (report.html): one self-contained page (plotting libraries and the
// overlay video inlined) that a coach opens offline. Plots are Vega-Lite specifications rendered
// by the vega libraries (core/report_page.h builds the page); this file only arranges data and
// text, all of it HTML-escaped.
#include <string>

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

}  // namespace skjump
