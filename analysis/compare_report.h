#pragma once
// `skjump compare`: two or more analysed jumps on one self-contained page. Their videos play
// together, synchronised at the take-off instant (the time axis of every report: seconds from the
// take-off); the posture and force values side by side with each jump's difference from the
// first; the same plots with one colour per jump; one cursor drives every video and plot
// (core/report_page.h's linked player).
#include <filesystem>
#include <string>
#include <vector>

#include "core/json_file.h"

namespace skjump {

// One analysed jump: the files `skjump analyze --out DIR` wrote.
struct ComparedJump {
  std::string folder;        // as given
  std::string label;         // the trial's label, else the athlete's name and the folder's name
  Json results;              // results.json
  Json series;               // plot_data.json (analysis/report_html.h)
  std::string video_base64;  // overlay.mp4; empty when the folder has none (analyze --no-overlay)
};

// DIR's results.json, plot_data.json and overlay.mp4. InputError naming the folder and the fix
// when DIR is not a folder analyze wrote (or one of an older skjump without plot_data.json).
ComparedJump LoadComparedJump(const std::filesystem::path& dir);

// The page. std::invalid_argument for fewer than two jumps. Labels that repeat get " (2)", ...
std::string RenderComparisonReport(std::vector<ComparedJump> jumps);

}  // namespace skjump
