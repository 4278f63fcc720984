#pragma once
// Photron MRAW: the frames back to back without gaps, each width x height samples packed at the
// header's Color Bit (8, 10, 12 MSB-first packed, or 16 little-endian), described by NAME.cihx
// or NAME.cih beside NAME.mraw (vision/cih_header.h). Frame n is at n x frame bytes.
#include <filesystem>
#include <memory>

#include "vision/camera_file_source.h"

namespace skjump {

// `path` is the .mraw, or its .cih/.cihx. InputError when the header is missing or bad, or the
// .mraw's size is not the header's frames times the frame size (truncated, or the wrong header).
std::unique_ptr<CameraFileSource> OpenMraw(const std::filesystem::path& path);

}  // namespace skjump
