#pragma once
// Phantom CINE (vision/cine_header.h): each image at the offset its table gives, after its
// annotation; grey or interleaved BGR at 8/16 bits, 10/12-bit packed, or raw Bayer.
#include <filesystem>
#include <memory>

#include "vision/camera_file_source.h"

namespace skjump {

std::unique_ptr<CameraFileSource> OpenCine(const std::filesystem::path& path);

}  // namespace skjump
