// trial.json (core/trial): every field, the inline athlete, the force and calibration objects.
#include "core/trial.h"
#include "tests/fuzz/fuzz_input.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const std::string path = skjump::fuzz::WriteInput(data, size, "trial.json");
  skjump::fuzz::ExpectAcceptedOrInputError([&] { skjump::LoadTrial(path); });
  return 0;
}
