#pragma once
// Writing landmark files (docs/file_formats.md §4): `frame,<name>_u,<name>_v,<name>_q` in pixels and, when a
// calibration is given, `<name>_x,<name>_y` in metres in the athlete's plane (through
// WorldLandmarks of calib/world_landmarks.h), in one file that core/landmarks.h reads in either unit.
#include <string>

#include "calib/plane_calibration.h"
#include "core/landmarks.h"

namespace skjump {

// CSV text of a pixel series, with metre columns when `calibration` is not null.
std::string LandmarkFileText(const LandmarkSeries& pixels, const PlaneCalibration* calibration);

}  // namespace skjump
