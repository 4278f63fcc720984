#include "core/data_path.h"

#include <cstdlib>

#include "core/error.h"

namespace skjump {

std::filesystem::path LocateRuntimeFolder(const char* environment_value, const std::filesystem::path& executable,
                                          const std::string& installed_name, const std::filesystem::path& compiled_in) {
  if (environment_value && *environment_value) return environment_value;
  if (!executable.empty()) {
    const std::filesystem::path installed = executable.parent_path().parent_path() / "share" / "skjump" / installed_name;
    std::error_code error;
    if (std::filesystem::is_directory(installed, error)) return installed;
  }
  return compiled_in;
}

std::filesystem::path RunningExecutable() {
  std::error_code error;
  std::filesystem::path path = std::filesystem::read_symlink("/proc/self/exe", error);
  return error ? std::filesystem::path() : path;
}

std::filesystem::path DataDirectory() {
  return LocateRuntimeFolder(std::getenv("SKJUMP_DATA"), RunningExecutable(), "data", SKJUMP_DATA_DIR);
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
