// The control points file of calibrate --points (calib/control_points).
#include "calib/control_points.h"
#include "tests/fuzz/fuzz_input.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  skjump::fuzz::ExpectAcceptedOrInputError([&] { skjump::ParseControlPoints(text, "points.csv"); });
  return 0;
}
