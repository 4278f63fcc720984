#pragma once
// Numbered still images as a clip: a folder of them (every TIFF/PNG/BMP/JPEG whose name ends in a
// number, in number order) or a printf pattern such as frames/img_%05d.tif. 8- or 16-bit, grey or
// colour, read with cv::imread; all must share the first image's size and type. The numbers
// must run without gaps: a missing number is a dropped frame, refused unless allow_gaps, which
// repeats the image before it (so that frame numbers stay times) and reports it.
#include <filesystem>
#include <memory>
#include <vector>

#include "vision/camera_file_source.h"

namespace skjump {

// Whether `path`'s file name holds a printf number conversion (%d, %05d).
bool IsSequencePattern(const std::filesystem::path& path);

// The numbered images of a folder or pattern, in number order (empty when none).
std::vector<std::filesystem::path> SequenceImages(const std::filesystem::path& path);

std::unique_ptr<CameraFileSource> OpenImageSequence(const std::filesystem::path& path, const CameraFileOptions& options);

}  // namespace skjump
