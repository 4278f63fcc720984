#include "apps/option_parsing.h"

#include <cmath>

#include "core/error.h"

namespace skjump::apps {

std::pair<std::string, std::string> SplitAssignment(const std::string& text, const std::string& option) {
  const auto eq = text.find('=');
  if (eq == std::string::npos || eq == 0 || eq + 1 == text.size())
    throw UsageError(option + " expects NAME=VALUE, got '" + text + "'");
  return {text.substr(0, eq), text.substr(eq + 1)};
}

double ParseNumber(const std::string& text, const std::string& option) {
  try {
    size_t used = 0;
    const double value = std::stod(text, &used);
    if (used == text.size() && std::isfinite(value)) return value;
  } catch (...) {
  }
  throw UsageError(option + ": '" + text + "' is not a number");
}

Eigen::Vector2d ParseNumberPair(const std::string& text, char separator, const std::string& usage) {
  const size_t at = text.find(separator);
  if (at == std::string::npos) throw UsageError(usage);
  try {
    size_t used_a = 0, used_b = 0;
    const double a = std::stod(text.substr(0, at), &used_a);
    const double b = std::stod(text.substr(at + 1), &used_b);
    if (used_a == at && used_b == text.size() - at - 1 && std::isfinite(a) && std::isfinite(b)) return {a, b};
  } catch (const std::exception&) {
  }
  throw UsageError(usage);
}

void RequireFiniteNumbers(CLI::App& app) {
  static const CLI::Validator finite(
      [](std::string& text) -> std::string {
        char* end = nullptr;
        const double value = std::strtod(text.c_str(), &end);
        if (end != text.c_str() && !std::isfinite(value)) return "'" + text + "' is not a finite number";
        return "";
      },
      "FINITE", "finite");
  for (CLI::Option* option : app.get_options())
    if (option->get_type_name().find("FLOAT") != std::string::npos) option->check(finite);
  for (CLI::App* command : app.get_subcommands({})) RequireFiniteNumbers(*command);
}

}  // namespace skjump::apps
