// athlete.json and its equipment list (core/athlete).
#include "core/athlete.h"
#include "tests/fuzz/fuzz_input.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const std::string path = skjump::fuzz::WriteInput(data, size, "athlete.json");
  skjump::fuzz::ExpectAcceptedOrInputError([&] { skjump::LoadAthlete(path); });
  return 0;
}
