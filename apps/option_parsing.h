#pragma once
// Small parsers of command-line values shared by the commands (force, analyze).
#include <string>
#include <utility>

#include <CLI/CLI.hpp>
#include <Eigen/Core>

namespace skjump::apps {

// "NAME=VALUE" -> (NAME, VALUE); UsageError naming `option` otherwise.
std::pair<std::string, std::string> SplitAssignment(const std::string& text, const std::string& option);

// A finite number, all of `text`; UsageError naming `option` otherwise.
double ParseNumber(const std::string& text, const std::string& option);

// "A<separator>B", two finite numbers and nothing else; UsageError(`usage`) otherwise.
Eigen::Vector2d ParseNumberPair(const std::string& text, char separator, const std::string& usage);

// Adds to every floating-point option of `app` and its sub-commands (CLI11 type FLOAT) a check
// that the value is finite: "nan" and "inf" parse as numbers but no option means them.
void RequireFiniteNumbers(CLI::App& app);

}  // namespace skjump::apps
