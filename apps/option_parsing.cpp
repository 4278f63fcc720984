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

}  // namespace skjump::apps
