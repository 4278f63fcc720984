#pragma once
// The headers of a Phantom CINE file, from Vision Research's published description (docs/camera_files.md):
// CINEFILEHEADER (44 bytes), BITMAPINFOHEADER (40 bytes), the SETUP block (frame rate, real bit
// depth, colour filter array) and the table of 64-bit image offsets. Little-endian throughout.
#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

namespace skjump {

struct CineHeader {
  int compression = 0;       // CINEFILEHEADER.Compression: 0 grey/colour, 1 JPEG, 2 raw Bayer (uninterpolated)
  int first_image_no = 0;    // number of the first saved image relative to the trigger (negative: pre-trigger)
  uint32_t image_count = 0;
  uint32_t off_image_header = 0, off_setup = 0, off_image_offsets = 0;
  int width = 0, height = 0;
  bool bottom_up = true;     // biHeight > 0: rows stored from the bottom (as a Windows DIB)
  int bit_count = 8;         // biBitCount
  uint32_t bi_compression = 0;  // 0 = BI_RGB, 256 = 10-bit packed, 1024 = 12-bit packed
  double fps = 0;            // SETUP.FrameRate (or FrameRate16 in a short SETUP)
  int real_bpp = 0;          // SETUP.RealBPP (0 when the SETUP is too short to hold it)
  uint32_t cfa = 0;          // SETUP.CFA: 0 grey, 3 Bayer GB/RG, 4 Bayer RG/GB
  std::vector<int64_t> image_offsets;  // file offset of each image's annotation

  int SampleBits() const;    // bits per stored sample (8, 10, 12, 16)
  int Channels() const;      // 1, or 3 for interleaved BGR (biBitCount 24/48)
  uint64_t ImageBytes() const;
  int SignificantBits() const;  // real bit depth of the samples
};

// Bytes at the start of the file that ParseCineHeader needs (header, SETUP and the offsets table),
// from its first 44 bytes; 0 when those are not a CINEFILEHEADER.
uint64_t CineHeaderBytes(std::string_view first44);

// Parses and checks the headers from the file's first bytes (at least CineHeaderBytes) and its
// size. InputError naming `file` for a wrong signature, an unsupported compression or bit depth,
// offsets outside the file, or images the file is too short to hold (truncated).
CineHeader ParseCineHeader(std::string_view bytes, uint64_t file_size, const std::string& file);

// The bytes of a whole CINE file's headers for `h` (the writer of the synthetic trial); the
// images follow at h.image_offsets (each an 8-byte annotation: size 8, image size).
std::string CineHeaderBlob(const CineHeader& h);
// Where the first image starts when `count` images follow the headers written by CineHeaderBlob.
uint64_t CineFirstImageOffset(uint32_t count);

}  // namespace skjump
