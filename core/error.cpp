#include "core/error.h"

namespace skjump {

std::string FormatInputError(const std::string& file, const std::string& where,
                             const std::string& problem, const std::string& fix) {
  std::string message = file.empty() ? std::string() : file;
  if (!where.empty()) message += (message.empty() ? "" : ":") + where;
  if (!message.empty()) message += ": ";
  message += problem;
  if (!fix.empty()) message += " (" + fix + ")";
  return message;
}

InputError::InputError(std::string file, std::string where, std::string problem, std::string fix)
    : std::runtime_error(FormatInputError(file, where, problem, fix)),
      file_(std::move(file)),
      where_(std::move(where)),
      problem_(std::move(problem)),
      fix_(std::move(fix)) {}

}  // namespace skjump
