#include "core/data_path.h"

#include <cstdlib>

#include "core/error.h"

namespace skjump {

std::filesystem::path DataDirectory() {
  if (const char* env = std::getenv("SKJUMP_DATA"); env && *env) return env;
  return SKJUMP_DATA_DIR;
}

std::filesystem::path ResolveDataFile(const std::string& name_or_path, const std::string& subfolder,
                                      const std::string& extension) {
  const std::filesystem::path given(name_or_path);
  if (std::filesystem::is_regular_file(given)) return given;
  std::filesystem::path candidate = DataDirectory() / subfolder / name_or_path;
  if (std::filesystem::is_regular_file(candidate)) return candidate;
  candidate += extension;
  if (std::filesystem::is_regular_file(candidate)) return candidate;
  throw InputError(name_or_path, "", "no such file, nor " + (DataDirectory() / subfolder).string() + "/" + name_or_path + extension,
                   "give a path or the name of a file in data/" + subfolder);
}

std::string SoftwareVersion() { return SKJUMP_VERSION; }

}  // namespace skjump
