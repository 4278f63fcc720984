#pragma once
// The calibration drawn on its image (`skjump calibrate --debug-image`): detected tags (outline
// and id), control points, their residual vectors (magnified), a 1 m world grid and the world
// axes at the take-off edge, so a wrong corner, id or origin is seen at a glance.
#include <opencv2/core.hpp>

#include "calib/calibrate.h"

namespace skjump {

// `image` may be empty (a points-only calibration): a grey canvas of the calibration's size is
// used. Residual vectors are drawn `magnify` times their length. Returns a BGR image.
cv::Mat DrawCalibrationDebugImage(const cv::Mat& image, const CalibrationResult& result, double magnify = 50);

}  // namespace skjump
