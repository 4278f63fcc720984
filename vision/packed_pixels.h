#pragma once
// Pixels packed most significant bit first, as Photron MRAW and Phantom CINE store 10- and 12-bit
// data: 12 bits = 2 pixels in 3 bytes, 10 bits = 4 pixels in 5 bytes (docs/camera_files.md).
#include <cstddef>
#include <cstdint>

namespace skjump {

// Bytes that `count` samples of `bits` (8, 10, 12 or 16) take; 16-bit samples are little-endian.
size_t PackedBytes(size_t count, int bits);
// Unpacks `count` samples of `bits` from `in` (PackedBytes(count, bits) bytes) into `out`.
void UnpackSamples(const uint8_t* in, size_t count, int bits, uint16_t* out);
// Packs `count` samples (each < 2^bits) into `out` (PackedBytes(count, bits) bytes).
void PackSamples(const uint16_t* in, size_t count, int bits, uint8_t* out);

}  // namespace skjump
