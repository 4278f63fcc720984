// force.csv (sync/analog_recording): channels, units in the header, photocells, the rate check.
#include "sync/analog_recording.h"
#include "tests/fuzz/fuzz_input.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const std::string path = skjump::fuzz::WriteInput(data, size, "force.csv");
  skjump::fuzz::ExpectAcceptedOrInputError([&] { skjump::ReadAnalogRecording(path, skjump::AnalogImport{}); });
  return 0;
}
