#pragma once
// The calibration's predicted error where the athlete was (issue 16): the error field of the
// calibration report (calib/error_map.h) read along the tracked hip at world X = -5, 0, +5 m,
// and calib_error.png with the hip and ankle paths drawn.
#include <optional>
#include <string>
#include <vector>

#include "calib/error_map.h"

namespace skjump {

struct TrialAnalysis;

struct CalibrationErrorAtAthlete {
  ErrorField field;
  std::vector<AthleteError> at;          // X = -5, 0, +5 m along the hip (Y 1 m without a track)
  std::vector<ErrorMapPath> paths;       // hip and ankle, pixels
};

// std::nullopt when the calibration has no error field (e.g. a calib.json of an older version).
std::optional<CalibrationErrorAtAthlete> CalibrationErrorOf(const TrialAnalysis& analysis);

// The PNG of calib_error.png.
std::string CalibrationErrorPng(const TrialAnalysis& analysis, const CalibrationErrorAtAthlete& error);

}  // namespace skjump
