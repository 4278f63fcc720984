#pragma once
// One function per `skjump` sub-command, each in its own file (cmd_<name>.cpp): it declares the
// command's options on `app` and a callback that calls the library. Errors are thrown;
// main.cpp turns them into exit codes.
#include <CLI/CLI.hpp>

namespace skjump::apps {

void AddSegmentsCommand(CLI::App& app);
void AddAthleteCommand(CLI::App& app);
void AddSynthCommand(CLI::App& app);
void AddAeroCommand(CLI::App& app);
void AddAeroFitCommand(CLI::App& app);
void AddSimulateCommand(CLI::App& app);
void AddCalibrateCommand(CLI::App& app);
void AddForceCommand(CLI::App& app);
void AddKinematicsCommand(CLI::App& app);
void AddTrackCommand(CLI::App& app);
void AddDigitizeCommand(CLI::App& app);
void AddImportLandmarksCommand(CLI::App& app);
void AddStudyCommand(CLI::App& app);
void AddDbCommand(CLI::App& app);
void AddAnalyzeCommand(CLI::App& app);
void AddDemoCommand(CLI::App& app);
void AddOverlayCommand(CLI::App& app);
void AddCompareCommand(CLI::App& app);

}  // namespace skjump::apps
