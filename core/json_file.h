#pragma once
// JSON files read with the file's name in every error, and typed field access that names the
// field that is missing or has the wrong type.
#include <filesystem>
#include <string>

#include <nlohmann/json.hpp>

namespace skjump {

using Json = nlohmann::json;

// Reads and parses a JSON file; InputError with the line/column of a syntax error.
Json ReadJsonFile(const std::filesystem::path& path);

// Dumps with 2-space indentation and a final newline.
std::string DumpJson(const Json& value);

// A required number / string field of `object`; `file` names the source in errors.
double RequireNumber(const Json& object, const std::string& field, const std::string& file);
std::string RequireString(const Json& object, const std::string& field, const std::string& file);
// An optional number, `fallback` when absent; still an error when present with the wrong type.
double OptionalNumber(const Json& object, const std::string& field, double fallback, const std::string& file);

}  // namespace skjump
