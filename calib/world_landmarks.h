#pragma once
// Landmarks from pixels to the world frame (metres) through the plane calibration (docs/calibration.md).
#include <string>

#include "calib/plane_calibration.h"
#include "core/landmarks.h"

namespace skjump {

// Every point through PlaneCalibration::ToWorld (missing points stay missing; quality is kept).
LandmarkSeries WorldLandmarks(const LandmarkSeries& pixels, const PlaneCalibration& calibration);

// Throws InputError naming `source` when a landmark lies outside the image the calibration was
// made for (more than a pixel beyond its edges): landmarks from a video of another size, or the
// wrong calibration. A complement to PlaneCalibration::CheckImageSize when the video is at hand.
void CheckLandmarksInsideImage(const LandmarkSeries& pixels, const PlaneCalibration& calibration,
                               const std::string& source);

}  // namespace skjump
