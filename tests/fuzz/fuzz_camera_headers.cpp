// Camera file headers (vision/cih_header, vision/cine_header): the same bytes as a Photron .cih,
// a .cihx and a Phantom CINE file's headers.
#include "tests/fuzz/fuzz_input.h"
#include "vision/cih_header.h"
#include "vision/cine_header.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const std::string bytes(reinterpret_cast<const char*>(data), size);
  skjump::fuzz::ExpectAcceptedOrInputError([&] { skjump::ParseCih(bytes, "video.cih"); });
  skjump::fuzz::ExpectAcceptedOrInputError([&] { skjump::ParseCihx(bytes, "video.cihx"); });
  skjump::fuzz::ExpectAcceptedOrInputError([&] { skjump::ParseCineHeader(bytes, size, "video.cine"); });
  return 0;
}
