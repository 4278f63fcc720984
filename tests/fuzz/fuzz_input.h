#pragma once
// Shared by the libFuzzer targets of the input parsers (tests/fuzz/README.md): the fuzzer's bytes
// as a file (the readers take paths, as the commands do), and the rule every target checks:
// a parser either accepts its input or throws InputError/UsageError (exit 2 in apps/); any other
// exception would be an "internal error" (exit 1) and is reported as a crash.
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <exception>
#include <filesystem>
#include <fstream>
#include <string>
#include <unistd.h>

#include "core/error.h"

namespace skjump::fuzz {

// Writes the bytes to a file of this process (one per target) in the temporary folder.
inline std::string WriteInput(const uint8_t* data, size_t size, const std::string& name) {
  const std::filesystem::path dir =
      std::filesystem::temp_directory_path() / ("skjump-fuzz-" + std::to_string(::getpid()));
  std::filesystem::create_directories(dir);
  const std::filesystem::path path = dir / name;
  std::ofstream out(path, std::ios::binary | std::ios::trunc);
  out.write(reinterpret_cast<const char*>(data), static_cast<std::streamsize>(size));
  return path.string();
}

template <typename Parse>
void ExpectAcceptedOrInputError(Parse&& parse) {
  try {
    parse();
  } catch (const InputError&) {
  } catch (const UsageError&) {
  } catch (const std::exception& e) {
    std::fprintf(stderr, "fuzz: not an InputError: %s\n", e.what());
    std::abort();
  }
}

}  // namespace skjump::fuzz
