#pragma once
// A calibration clip that is a camera file (MRAW, CINE, an image folder or pattern;
// docs/camera_files.md) as the frame source calib's still-pose scan reads (calib/still_poses.h),
// which cannot include vision/. `skjump calibrate CLIP` and analyze's clip calibration use it.
#include <filesystem>
#include <memory>
#include <optional>

#include "calib/still_poses.h"
#include "vision/video_reader.h"

namespace skjump {

struct CameraClip {
  std::shared_ptr<VideoReader> reader;  // grey frames, 8 bit through the clip's contrast window
  ClipFrames frames;                    // frame 0, 1, ... in order; holds the reader
};

// The camera-file clip at `path`, or nullopt when `path` is not a camera file (a container or an
// image: calib reads those itself). Throws InputError naming the file (truncated, bad header).
std::optional<CameraClip> OpenCameraClip(const std::filesystem::path& path, const CameraFileOptions& options = {});

// Whether `path` is a calibration clip: a camera file, or an existing file that is not an image
// OpenCV reads (a single TIFF or PNG is an image; a folder or pattern of them is a clip).
bool IsCalibrationClipInput(const std::filesystem::path& path);

}  // namespace skjump
