// skjump digitize: the GUI digitiser (vision/digitizer.h) on one video.
#include <memory>

#include "apps/commands.h"
#include "vision/digitizer.h"

namespace skjump::apps {

void AddDigitizeCommand(CLI::App& app) {
  auto* cmd = app.add_subcommand("digitize", "Place, correct and track landmarks in a window (needs a display)");
  auto o = std::make_shared<DigitizerOptions>();
  auto video = std::make_shared<std::string>();
  auto out = std::make_shared<std::string>();
  auto landmarks = std::make_shared<std::string>();
  cmd->add_option("video", *video, "Video file, or a camera file: NAME.mraw, NAME.cine, a folder or pattern of numbered images (docs/camera_files.md)")->required();
  cmd->add_option("--out", *out, "Landmark file written by the 's' key (default: VIDEO.landmarks.csv); "
                                 "OUT.autosave.csv and OUT.session.json keep the work between runs");
  cmd->add_option("--landmarks", *landmarks, "Landmark file to start from (e.g. the output of skjump track)");
  cmd->add_option("--fps", o->fps, "Frame rate of the camera, overriding the container's")->check(CLI::PositiveNumber);
  cmd->add_option("--scale", o->scale, "Display scale of the frame (default: fit about 1280x960)")->check(CLI::PositiveNumber);
  cmd->add_flag("--force", o->force, "Start afresh even if OUT exists (it is replaced on save)");
  cmd->add_flag("--allow-gaps", o->allow_gaps, "An image-sequence video with missing numbers: repeat the image before each gap");
  cmd->footer("Keys:\n  " + [] {
    std::string text;
    for (const auto& line : DigitizerKeyHelp()) text += line + "\n  ";
    return text;
  }());
  cmd->callback([o, video, out, landmarks] {
    o->video = *video;
    o->out = out->empty() ? *video + ".landmarks.csv" : *out;
    o->landmarks = *landmarks;
    RunDigitizer(*o);
  });
}

}  // namespace skjump::apps
