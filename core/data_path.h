#pragma once
// Locating the project's data/ folder (hills, Winter's table, aerodynamic tables).
#include <filesystem>
#include <string>

namespace skjump {

// Where skjump's run-time files are, in order of preference (docs/install.md):
//  1. the folder an environment variable names ($SKJUMP_DATA, $SKJUMP_JS), for tests and overrides;
//  2. beside the running executable, in the installed layout PREFIX/bin/skjump ->
//     PREFIX/share/skjump/<installed_name>, so an installed or moved copy finds its own files;
//  3. the source tree's folder compiled in at build time (a build run where it was built).
// Pure: the caller passes the variable's value (or nullptr), the executable's path and the
// compiled-in folder.
std::filesystem::path LocateRuntimeFolder(const char* environment_value, const std::filesystem::path& executable,
                                          const std::string& installed_name, const std::filesystem::path& compiled_in);

// The running executable's path (/proc/self/exe); empty when it cannot be read.
std::filesystem::path RunningExecutable();

// The data folder (hills, Winter's table, equipment, aerodynamic tables): LocateRuntimeFolder
// with $SKJUMP_DATA, "data" and the source tree's data/.
std::filesystem::path DataDirectory();

// `name_or_path` as given if it names an existing file, else DataDirectory()/subfolder/name(.json).
// Throws InputError listing what was tried.
std::filesystem::path ResolveDataFile(const std::string& name_or_path, const std::string& subfolder,
                                      const std::string& extension = ".json");

// The software version (CMake project version).
std::string SoftwareVersion();

}  // namespace skjump
