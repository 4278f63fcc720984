#pragma once
// SHA-256 (FIPS 180-4) of files recorded with results (inputs of an analysis, files of the study database), as lowercase hex.
#include <filesystem>
#include <string>

namespace skjump {

std::string Sha256Hex(const std::string& data);
// Streams the file; throws InputError when it cannot be read.
std::string Sha256OfFile(const std::filesystem::path& path);

}  // namespace skjump
