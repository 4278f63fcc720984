// calib.json (calib/plane_calibration): homography, distortion, image size, camera.
#include "calib/plane_calibration.h"
#include "tests/fuzz/fuzz_input.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const std::string path = skjump::fuzz::WriteInput(data, size, "calib.json");
  skjump::fuzz::ExpectAcceptedOrInputError([&] { skjump::PlaneCalibration::Load(path); });
  return 0;
}
