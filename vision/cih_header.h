#pragma once
// The Photron camera information header of an MRAW recording: .cih ("Key : Value" lines) or
// .cihx (XML, possibly after a binary preamble). Only the fields needed to read the frames and
// their timing are interpreted (docs/camera_files.md).
#include <optional>
#include <string>

namespace skjump {

struct CihHeader {
  double fps = 0;            // Record Rate(fps) / recordInfo.recordRate
  int width = 0, height = 0; // Image Width/Height / imageDataInfo.resolution
  int frames = 0;            // Total Frame / frameInfo.totalFrame
  std::optional<int> start_frame;  // Start Frame / frameInfo.startFrame: number of frame 0 relative to the trigger
  int color_bit = 0;         // Color Bit: bits stored per sample (8, 10, 12, 16)
  int effective_bit = 0;     // EffectiveBit Depth (0: as color_bit)
  bool effective_high = false;  // EffectiveBit Side Higher: the significant bits are the top ones
  std::string color_type = "Mono";  // Mono, or Color/Raw (Bayer mosaic)
  std::string bayer = "RGGB";       // Bayer Pattern (not a Photron key of every model; RGGB when absent)
  std::string file_format = "MRaw";
};

// Parse the header text; `file` names it in errors. InputError for missing or malformed fields
// and for a bit depth other than 8, 10, 12 or 16.
CihHeader ParseCih(const std::string& text, const std::string& file);
CihHeader ParseCihx(const std::string& text, const std::string& file);

// Header text as the writers of the synthetic trial produce it.
std::string CihText(const CihHeader& header);
std::string CihxText(const CihHeader& header);

}  // namespace skjump
