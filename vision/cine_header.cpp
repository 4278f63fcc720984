#include "vision/cine_header.h"

#include <cmath>
#include <cstring>

#include "core/error.h"
#include "vision/packed_pixels.h"

namespace skjump {
namespace {

constexpr uint64_t kFileHeaderSize = 44, kBitmapSize = 40;
// Offsets inside SETUP (packed at 1 byte, as the format description lays it out).
constexpr uint64_t kSetupLength = 142, kFrameRate16 = 0, kFrameRate = 768, kRealBpp = 896, kCfa = 808;
constexpr uint64_t kSetupWritten = 904;  // the SETUP the writer produces: up to RealBPP

template <typename T>
T Get(std::string_view b, uint64_t at) {
  T v;
  std::memcpy(&v, b.data() + at, sizeof v);
  return v;
}
template <typename T>
void Put(std::string& b, uint64_t at, T v) {
  std::memcpy(b.data() + at, &v, sizeof v);
}

void Require(bool ok, const std::string& file, const std::string& where, const std::string& problem,
             const std::string& fix = "the file is damaged or not a Phantom CINE; copy it again from the camera") {
  if (!ok) throw InputError(file, where, problem, fix);
}

}  // namespace

int CineHeader::SampleBits() const {
  if (bi_compression == 256) return 10;
  if (bi_compression == 1024) return 12;
  return bit_count == 16 || bit_count == 48 ? 16 : 8;
}
int CineHeader::Channels() const { return bi_compression == 0 && (bit_count == 24 || bit_count == 48) ? 3 : 1; }
uint64_t CineHeader::ImageBytes() const {
  return PackedBytes(static_cast<size_t>(width) * static_cast<size_t>(height) * Channels(), SampleBits());
}
int CineHeader::SignificantBits() const {
  const int stored = SampleBits();
  return real_bpp > 0 && real_bpp <= stored && stored > 8 ? real_bpp : stored;
}

uint64_t CineHeaderBytes(std::string_view first) {
  if (first.size() < kFileHeaderSize || first[0] != 'C' || first[1] != 'I') return 0;
  const uint64_t table = Get<uint32_t>(first, 32);
  const uint64_t count = Get<uint32_t>(first, 20);
  return std::max<uint64_t>(table + 8 * count, kFileHeaderSize + kBitmapSize);
}

CineHeader ParseCineHeader(std::string_view b, uint64_t file_size, const std::string& file) {
  Require(b.size() >= kFileHeaderSize && b[0] == 'C' && b[1] == 'I', file, "CINEFILEHEADER", "does not start with the 'CI' signature");
  CineHeader h;
  Require(Get<uint16_t>(b, 2) == kFileHeaderSize, file, "CINEFILEHEADER.Headersize", "is not 44");
  h.compression = Get<uint16_t>(b, 4);
  h.first_image_no = Get<int32_t>(b, 16);
  h.image_count = Get<uint32_t>(b, 20);
  h.off_image_header = Get<uint32_t>(b, 24);
  h.off_setup = Get<uint32_t>(b, 28);
  h.off_image_offsets = Get<uint32_t>(b, 32);
  Require(h.compression == 0 || h.compression == 2, file, "CINEFILEHEADER.Compression",
          "JPEG-compressed CINE files are not read", "save the cine uncompressed (raw or 16-bit) in the camera software");
  Require(h.image_count >= 1 && h.image_count <= 100000000, file, "CINEFILEHEADER.ImageCount", "holds no images");
  Require(std::abs(static_cast<long long>(h.first_image_no)) <= 1000000000, file, "CINEFILEHEADER.FirstImageNo", "out of range");
  Require(uint64_t(h.off_image_header) + kBitmapSize <= b.size(), file, "CINEFILEHEADER.OffImageHeader", "points outside the file");
  Require(uint64_t(h.off_image_offsets) + 8ULL * h.image_count <= b.size(), file, "CINEFILEHEADER.OffImageOffsets",
          "the image offsets table lies outside the file", "the file is truncated; copy it again from the camera");
  const uint64_t bi = h.off_image_header;
  const int32_t width = Get<int32_t>(b, bi + 4), height = Get<int32_t>(b, bi + 8);
  h.bit_count = Get<uint16_t>(b, bi + 14);
  h.bi_compression = Get<uint32_t>(b, bi + 16);
  Require(width > 0 && width <= 65536 && height != 0 && std::abs(static_cast<long long>(height)) <= 65536 &&
              static_cast<long long>(width) * std::abs(static_cast<long long>(height)) <= (1LL << 28),
          file, "BITMAPINFOHEADER.biWidth/biHeight", "image size out of range");
  h.width = width, h.height = static_cast<int>(std::abs(static_cast<long long>(height))), h.bottom_up = height > 0;
  const bool packed = h.bi_compression == 256 || h.bi_compression == 1024;
  Require(packed || (h.bi_compression == 0 && (h.bit_count == 8 || h.bit_count == 16 || h.bit_count == 24 || h.bit_count == 48)), file,
          "BITMAPINFOHEADER.biBitCount/biCompression",
          "bit depth " + std::to_string(h.bit_count) + " with compression " + std::to_string(h.bi_compression) +
              " is not one skjump reads (8, 16, 24, 48 bits, or 10/12-bit packed)",
          "save the cine as 8/16-bit or packed 10/12-bit in the camera software");
  Require(!(h.compression == 2 && h.Channels() == 3), file, "CINEFILEHEADER.Compression", "raw Bayer data cannot be 3-channel");
  // SETUP: the frame rate, the real bit depth and the colour filter array.
  const uint64_t s = h.off_setup;
  Require(s + kSetupLength + 2 <= b.size(), file, "CINEFILEHEADER.OffSetup", "the SETUP block lies outside the file");
  const uint64_t length = Get<uint16_t>(b, s + kSetupLength);
  auto setup_has = [&](uint64_t at, uint64_t size) { return at + size <= length && s + at + size <= b.size(); };
  if (setup_has(kFrameRate, 4)) h.fps = Get<uint32_t>(b, s + kFrameRate);
  if (!(h.fps > 0) && setup_has(kFrameRate16, 2)) h.fps = Get<uint16_t>(b, s + kFrameRate16);
  if (setup_has(kRealBpp, 4)) h.real_bpp = static_cast<int>(std::min<uint32_t>(Get<uint32_t>(b, s + kRealBpp), 64));
  if (setup_has(kCfa, 4)) h.cfa = Get<uint32_t>(b, s + kCfa) & 0xffffff;
  h.image_offsets.resize(h.image_count);
  for (uint32_t i = 0; i < h.image_count; ++i) {
    const int64_t at = Get<int64_t>(b, h.off_image_offsets + 8ULL * i);
    Require(at >= 0 && uint64_t(at) < file_size, file, "image offset " + std::to_string(i),
            "points beyond the end of the file (" + std::to_string(file_size) + " bytes)",
            "the file is truncated; copy it again from the camera");
    h.image_offsets[i] = at;
  }
  // The last image must fit: a cut copy is refused here rather than on its last frames.
  const uint64_t last = static_cast<uint64_t>(h.image_offsets.back());
  Require(last + 8 + h.ImageBytes() <= file_size, file, "image " + std::to_string(h.image_count - 1),
          "the file ends before the last image (" + std::to_string(file_size) + " bytes)",
          "the file is truncated; copy it again from the camera");
  return h;
}

uint64_t CineFirstImageOffset(uint32_t count) { return kFileHeaderSize + kBitmapSize + kSetupWritten + 8ULL * count; }

std::string CineHeaderBlob(const CineHeader& h) {
  std::string b(CineFirstImageOffset(h.image_count), '\0');
  b[0] = 'C', b[1] = 'I';
  Put<uint16_t>(b, 2, kFileHeaderSize);
  Put<uint16_t>(b, 4, static_cast<uint16_t>(h.compression));
  Put<uint16_t>(b, 6, 1);  // version
  Put<int32_t>(b, 8, h.first_image_no);
  Put<uint32_t>(b, 12, h.image_count);
  Put<int32_t>(b, 16, h.first_image_no);
  Put<uint32_t>(b, 20, h.image_count);
  Put<uint32_t>(b, 24, kFileHeaderSize);
  Put<uint32_t>(b, 28, kFileHeaderSize + kBitmapSize);
  Put<uint32_t>(b, 32, kFileHeaderSize + kBitmapSize + kSetupWritten);
  const uint64_t bi = kFileHeaderSize;
  Put<uint32_t>(b, bi, kBitmapSize);
  Put<int32_t>(b, bi + 4, h.width);
  Put<int32_t>(b, bi + 8, h.bottom_up ? h.height : -h.height);
  Put<uint16_t>(b, bi + 12, 1);
  Put<uint16_t>(b, bi + 14, static_cast<uint16_t>(h.bit_count));
  Put<uint32_t>(b, bi + 16, h.bi_compression);
  Put<uint32_t>(b, bi + 20, static_cast<uint32_t>(h.ImageBytes()));
  const uint64_t s = kFileHeaderSize + kBitmapSize;
  Put<uint16_t>(b, s + kFrameRate16, static_cast<uint16_t>(std::min(65535.0, std::round(h.fps))));
  b[s + 140] = 'S', b[s + 141] = 'T';
  Put<uint16_t>(b, s + kSetupLength, static_cast<uint16_t>(kSetupWritten));
  Put<uint32_t>(b, s + kFrameRate, static_cast<uint32_t>(std::lround(h.fps)));
  Put<uint32_t>(b, s + kCfa, h.cfa);
  Put<uint32_t>(b, s + kRealBpp, static_cast<uint32_t>(h.real_bpp));
  for (uint32_t i = 0; i < h.image_count; ++i) Put<int64_t>(b, kFileHeaderSize + kBitmapSize + kSetupWritten + 8ULL * i, h.image_offsets[i]);
  return b;
}

}  // namespace skjump
