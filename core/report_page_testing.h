#pragma once
// For tests of report pages: reads back what a page built by core/report_page.h carries.
#include <string>

#include "core/json_file.h"

namespace skjump {

// The JSON after "const <name> = " in the page's data script; null when the page has none.
inline Json ScriptValue(const std::string& html, const std::string& name) {
  const std::string key = "const " + name + " = ";
  const size_t at = html.rfind(key);
  if (at == std::string::npos) return Json();
  const size_t begin = at + key.size();
  return Json::parse(html.substr(begin, html.find(";\n", begin) - begin));
}

}  // namespace skjump
