#pragma once
// Small parsers of command-line values shared by the commands (force, analyze).
#include <string>
#include <utility>

namespace skjump::apps {

// "NAME=VALUE" -> (NAME, VALUE); UsageError naming `option` otherwise.
std::pair<std::string, std::string> SplitAssignment(const std::string& text, const std::string& option);

// A finite number, all of `text`; UsageError naming `option` otherwise.
double ParseNumber(const std::string& text, const std::string& option);

}  // namespace skjump::apps
