#pragma once
// skjump calibrate's whole-field path (calib/field_calibration.h): a clip of the frame carried
// through the field, or an image with --lines; writes calib.json and the error map.
#include <filesystem>
#include <optional>
#include <string>

#include "calib/calibrate.h"

namespace skjump::apps {

struct FieldCalibrateCli {
  std::filesystem::path input, out;
  std::string lines;             // lines file, or "auto"
  std::string points;            // world control points file
  std::optional<int> pose;       // --pose N
  std::filesystem::path error_map, debug_image;
  bool json = false, force = false;
};

// True when calibrate should take the whole-field path: a clip, or lines given.
bool UsesFieldCalibration(const std::string& input, const std::string& lines);

void RunFieldCalibration(const FieldCalibrateCli& cli, const CalibrateOptions& options);

// calib_error.png of a single-image (or points) calibration: its report's error field.
void WriteErrorMapOfResult(const CalibrationResult& result, const std::filesystem::path& out, bool force);
// The console line of the predicted error at the athlete (-5, 0, +5 m, Y 1 m), empty without a field.
std::string AthleteErrorLine(const CalibrationResult& result);

}  // namespace skjump::apps
