#include "core/json_file.h"

#include <cmath>
#include <fstream>
#include <sstream>

#include "core/error.h"

namespace skjump {

Json ReadJsonFile(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InputError(path.string(), "", "cannot open the file", "check the path");
  std::stringstream buffer;
  buffer << in.rdbuf();
  try {
    return Json::parse(buffer.str());
  } catch (const Json::parse_error& e) {
    throw InputError(path.string(), "byte " + std::to_string(e.byte), "is not valid JSON: " + std::string(e.what()),
                     "fix the syntax at that position");
  }
}

std::string DumpJson(const Json& value) { return value.dump(2) + "\n"; }

double RequireNumber(const Json& object, const std::string& field, const std::string& file) {
  if (!object.is_object() || !object.contains(field))
    throw InputError(file, "field '" + field + "'", "is missing", "add it (a number)");
  const Json& value = object.at(field);
  if (!value.is_number())
    throw InputError(file, "field '" + field + "'", "must be a number, not " + value.dump());
  const double number = value.get<double>();
  if (!std::isfinite(number)) throw InputError(file, "field '" + field + "'", "is not finite");
  return number;
}

std::string RequireString(const Json& object, const std::string& field, const std::string& file) {
  if (!object.is_object() || !object.contains(field))
    throw InputError(file, "field '" + field + "'", "is missing", "add it (a string)");
  const Json& value = object.at(field);
  if (!value.is_string()) throw InputError(file, "field '" + field + "'", "must be a string, not " + value.dump());
  return value.get<std::string>();
}

double OptionalNumber(const Json& object, const std::string& field, double fallback, const std::string& file) {
  if (!object.is_object() || !object.contains(field) || object.at(field).is_null()) return fallback;
  return RequireNumber(object, field, file);
}

}  // namespace skjump
