#pragma once
// Locating the project's data/ folder (hills, Winter's table, aerodynamic tables).
#include <filesystem>
#include <string>

namespace skjump {

// The data folder: $SKJUMP_DATA if set, else the source tree's data/ compiled in at build time.
std::filesystem::path DataDirectory();

// `name_or_path` as given if it names an existing file, else DataDirectory()/subfolder/name(.json).
// Throws InputError listing what was tried.
std::filesystem::path ResolveDataFile(const std::string& name_or_path, const std::string& subfolder,
                                      const std::string& extension = ".json");

// The software version (CMake project version).
std::string SoftwareVersion();

}  // namespace skjump
