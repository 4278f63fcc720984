// DeepLabCut CSV of import-landmarks (vision/landmark_import), single- and multi-animal.
#include "tests/fuzz/fuzz_input.h"
#include "vision/landmark_import.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const std::string path = skjump::fuzz::WriteInput(data, size, "dlc.csv");
  skjump::fuzz::ExpectAcceptedOrInputError([&] { skjump::ReadDeepLabCutCsv(path, {{"hipR", "hip"}}); });
  return 0;
}
