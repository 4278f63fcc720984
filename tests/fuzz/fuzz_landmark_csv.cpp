// The landmark CSV of kinematics (core/landmarks), pixels and metres.
#include "core/landmarks.h"
#include "tests/fuzz/fuzz_input.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const std::string path = skjump::fuzz::WriteInput(data, size, "landmarks.csv");
  skjump::fuzz::ExpectAcceptedOrInputError([&] { skjump::ReadLandmarkCsv(path, skjump::LandmarkUnit::kPixels); });
  return 0;
}
