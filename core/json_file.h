#pragma once
// JSON files read with the file's name in every error, and typed field access that names the
// field that is missing or has the wrong type.
#include <filesystem>
#include <string>

#include <nlohmann/json.hpp>

#include "core/error.h"

namespace skjump {

using Json = nlohmann::json;

InputError InputErrorFromJson(const std::string& file, const std::string& where, const std::exception& error);

// Reads and parses a JSON file (a UTF-8 byte-order mark skipped); InputError with the byte of a
// syntax error, and for a number out of range (1e400).
Json ReadJsonFile(const std::filesystem::path& path);

// nlohmann's message without its "[json.exception.type_error.302] " prefix.
std::string JsonErrorText(const std::exception& error);

// Runs `read` (which reads fields of the JSON of `file`); a wrong type or size met by nlohmann's
// own accessors (get<>, value(), at()) becomes an InputError naming the file.
// `where` names the field(s) read, "" when unknown.
template <typename Read>
auto WithJsonFileContext(const std::string& file, const std::string& where, Read&& read) -> decltype(read()) {
  try {
    return read();
  } catch (const nlohmann::json::exception& e) {
    throw InputErrorFromJson(file, where, e);
  }
}

// Dumps with 2-space indentation and a final newline.
std::string DumpJson(const Json& value);

// A required number / string field of `object`; `file` names the source in errors.
std::string OptionalString(const Json& object, const std::string& field, const std::string& fallback,
                           const std::string& file);
double RequireNumber(const Json& object, const std::string& field, const std::string& file);
std::string RequireString(const Json& object, const std::string& field, const std::string& file);
// An optional number, `fallback` when absent; still an error when present with the wrong type.
double OptionalNumber(const Json& object, const std::string& field, double fallback, const std::string& file);

}  // namespace skjump
