#include "vision/packed_pixels.h"

#include <stdexcept>
#include <string>

namespace skjump {

size_t PackedBytes(size_t count, int bits) {
  if (bits != 8 && bits != 10 && bits != 12 && bits != 16)
    throw std::invalid_argument("PackedBytes: unsupported bit depth " + std::to_string(bits));
  return (count * static_cast<size_t>(bits) + 7) / 8;
}

void UnpackSamples(const uint8_t* in, size_t count, int bits, uint16_t* out) {
  if (bits == 8) {
    for (size_t i = 0; i < count; ++i) out[i] = in[i];
  } else if (bits == 16) {
    for (size_t i = 0; i < count; ++i) out[i] = static_cast<uint16_t>(in[2 * i] | (in[2 * i + 1] << 8));
  } else if (bits == 12) {
    size_t i = 0;
    for (; i + 1 < count; i += 2, in += 3) {
      out[i] = static_cast<uint16_t>((in[0] << 4) | (in[1] >> 4));
      out[i + 1] = static_cast<uint16_t>(((in[1] & 0x0f) << 8) | in[2]);
    }
    if (i < count) out[i] = static_cast<uint16_t>((in[0] << 4) | (in[1] >> 4));
  } else {
    // A general bit stream, most significant bit first (10 bits: 4 samples in 5 bytes).
    uint32_t acc = 0;
    int have = 0;
    size_t byte = 0;
    const uint32_t mask = (1u << bits) - 1;
    for (size_t i = 0; i < count; ++i) {
      while (have < bits) acc = (acc << 8) | in[byte++], have += 8;
      out[i] = static_cast<uint16_t>((acc >> (have - bits)) & mask);
      have -= bits;
    }
  }
}

void PackSamples(const uint16_t* in, size_t count, int bits, uint8_t* out) {
  if (bits == 8) {
    for (size_t i = 0; i < count; ++i) out[i] = static_cast<uint8_t>(in[i]);
    return;
  }
  if (bits == 16) {
    for (size_t i = 0; i < count; ++i) out[2 * i] = static_cast<uint8_t>(in[i] & 0xff), out[2 * i + 1] = static_cast<uint8_t>(in[i] >> 8);
    return;
  }
  uint32_t acc = 0;
  int have = 0;
  size_t byte = 0;
  const uint32_t mask = (1u << bits) - 1;
  for (size_t i = 0; i < count; ++i) {
    acc = (acc << bits) | (in[i] & mask);
    have += bits;
    while (have >= 8) out[byte++] = static_cast<uint8_t>(acc >> (have - 8)), have -= 8;
  }
  if (have > 0) out[byte] = static_cast<uint8_t>(acc << (8 - have));
}

}  // namespace skjump
