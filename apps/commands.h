#pragma once
// One function per `skjump` sub-command, each in its own file (cmd_<name>.cpp): it declares the
// command's options on `app` and a callback that calls the library. Errors are thrown;
// main.cpp turns them into exit codes.
#include <CLI/CLI.hpp>

namespace skjump::apps {

void AddSegmentsCommand(CLI::App& app);

}  // namespace skjump::apps
