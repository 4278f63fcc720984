// skjump: the single executable; every sub-command is a thin wrapper over library calls.
// Exit codes (README, "Usage"): 0 success, 2 bad usage or bad input, 1 internal error.
#include <cstdlib>
#include <iostream>
#include <string>

#include <CLI/CLI.hpp>
#include <opencv2/core/utils/logger.hpp>

#include "apps/commands.h"
#include "apps/option_parsing.h"
#include "core/data_path.h"
#include "core/error.h"
#include "core/report_page.h"
#include "vision/click_points.h"

namespace {

// The video decoders' own diagnostics (FFmpeg's "moov atom not found", GStreamer's assertion text)
// precede our message naming the file and the fix; SKJUMP_VERBOSE=1 keeps them. Set before
// OpenCV reads them; a user's own setting wins.
void QuietVideoDecoders() {
  const char* verbose = std::getenv("SKJUMP_VERBOSE");
  if (verbose && *verbose && std::string(verbose) != "0") return;
  ::setenv("OPENCV_LOG_LEVEL", "SILENT", 0);
  ::setenv("OPENCV_FFMPEG_LOGLEVEL", "-8", 0);  // AV_LOG_QUIET
  ::setenv("OPENCV_VIDEOIO_PRIORITY_GSTREAMER", "0", 0);  // FFmpeg reads every video skjump takes
  // OpenCV has read its environment when the library was loaded, before main.
  if (!std::getenv("OPENCV_LOG_LEVEL") || std::string(std::getenv("OPENCV_LOG_LEVEL")) == "SILENT")
    cv::utils::logging::setLogLevel(cv::utils::logging::LOG_LEVEL_SILENT);
}

}  // namespace

int main(int argc, char** argv) {
  QuietVideoDecoders();
  CLI::App app{"skjump " + skjump::SoftwareVersion() +
               ": ski-jumping take-off and early-flight analysis from video and force-plate data.\n"
               "Run 'skjump <command> --help' for the options of a command."};
  app.require_subcommand(0, 1);
  // The folders in use are part of the version: an installed copy shows it uses its own files.
  app.set_version_flag("--version", [] {
    return "skjump " + skjump::SoftwareVersion() + "\ndata: " + skjump::DataDirectory().string() +
           "\nplotting libraries: " + skjump::JavaScriptLibraryDirectory().string();
  });
  auto* help = app.add_subcommand("help", "Show the list of commands");
  // app.help() would describe the selected subcommand (this one): ask the formatter for the top level.
  help->callback([&app] {
    std::cout << app.get_formatter()->make_help(&app, app.get_name(), CLI::AppFormatMode::Normal);
  });

  skjump::apps::AddSegmentsCommand(app);
  skjump::apps::AddAthleteCommand(app);
  skjump::apps::AddSynthCommand(app);
  skjump::apps::AddAeroCommand(app);
  skjump::apps::AddAeroFitCommand(app);
  skjump::apps::AddSimulateCommand(app);
  skjump::apps::AddCalibrateCommand(app);
  skjump::apps::AddForceCommand(app);
  skjump::apps::AddKinematicsCommand(app);
  skjump::apps::AddTrackCommand(app);
  skjump::apps::AddDigitizeCommand(app);
  skjump::apps::AddImportLandmarksCommand(app);
  skjump::apps::AddStudyCommand(app);
  skjump::apps::AddDbCommand(app);
  skjump::apps::AddAnalyzeCommand(app);
  skjump::apps::AddDemoCommand(app);
  skjump::apps::AddOverlayCommand(app);
  skjump::apps::AddCompareCommand(app);
  skjump::apps::RequireFiniteNumbers(app);

  try {
    app.parse(argc, argv);
    if (app.get_subcommands().empty()) {
      std::cout << app.help();
      return 0;
    }
  } catch (const CLI::CallForHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForAllHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForVersion& e) {
    return app.exit(e);
  } catch (const CLI::ParseError& e) {
    app.exit(e);
    return 2;
  } catch (const skjump::DigitizingCancelled& e) {  // the user's choice, not a mistake: no usage hint
    std::cerr << "skjump: " << e.what() << "\n";
    return 2;
  } catch (const skjump::InputError& e) {
    std::cerr << "skjump: error: " << e.what() << "\n";
    return 2;
  } catch (const skjump::UsageError& e) {
    std::cerr << "skjump: error: " << e.what() << "\nRun with --help for the options.\n";
    return 2;
  } catch (const std::exception& e) {
    std::cerr << "skjump: internal error: " << e.what() << "\n";
    return 1;
  }
  return 0;
}
