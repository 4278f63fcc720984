#pragma once
// printf-style formatting into a std::string, for messages and reports that quote numbers.
#include <string>

namespace skjump {

// The text std::snprintf would write for `format` and the arguments (any length).
std::string StringPrintf(const char* format, ...) __attribute__((format(printf, 1, 2)));

}  // namespace skjump
