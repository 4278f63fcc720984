#include "core/json_file.h"

#include <cmath>
#include <fstream>
#include <sstream>

#include "core/error.h"

namespace skjump {

Json ReadJsonFile(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InputError(path.string(), "", "cannot open the file", "check the path");
  std::error_code ec;
  if (std::filesystem::is_directory(path, ec)) throw InputError(path.string(), "", "is a folder, not a file", "give the JSON file in it");
  std::stringstream buffer;
  buffer << in.rdbuf();
  std::string text = buffer.str();
  if (text.compare(0, 3, "\xEF\xBB\xBF") == 0) text.erase(0, 3);  // a UTF-8 byte-order mark
  if (text.find_first_not_of(" \t\r\n") == std::string::npos)
    throw InputError(path.string(), "", "the file is empty", "expected a JSON document; was the file written completely?");
  try {
    return Json::parse(text);
  } catch (const Json::parse_error& e) {
    throw InputError(path.string(), "byte " + std::to_string(e.byte), "is not valid JSON: " + JsonErrorText(e),
                     "fix the syntax at that position");
  } catch (const Json::exception& e) {  // out_of_range 406: a number beyond the range of double
    throw InputError(path.string(), "", JsonErrorText(e), "write the number within +-1.8e308 (in the unit of the field)");
  }
}

std::string JsonErrorText(const std::exception& error) {
  std::string text = error.what();
  if (text.compare(0, 16, "[json.exception.") == 0 && text.find("] ") != std::string::npos)
    text.erase(0, text.find("] ") + 2);
  if (text.compare(0, 20, "parse error at line ") == 0 && text.find(": ") != std::string::npos)
    text = "at line " + text.substr(20);
  return text;
}

InputError InputErrorFromJson(const std::string& file, const std::string& where, const std::exception& error) {
  return InputError(file, where, (where.empty() ? "a field has" : "has") + std::string(" the wrong type or size: ") + JsonErrorText(error),
                    "compare the file with the examples in docs/ (numbers unquoted, names in quotes)");
}

std::string OptionalString(const Json& object, const std::string& field, const std::string& fallback,
                           const std::string& file) {
  if (!object.is_object() || !object.contains(field) || object.at(field).is_null()) return fallback;
  return RequireString(object, field, file);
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
