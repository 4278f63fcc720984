#pragma once
// The calibration drawn on its image (`skjump calibrate --debug-image`): detected tags (outline
// and id), control points, their residual vectors (magnified), a 1 m world grid, the world origin
// (the take-off edge: ring, cross and label) and the X/Y axes 1 m long (ticks every 0.25 m,
// labelled), so a wrong corner, id or origin is seen at a glance. Also the report's figure
// "Calibration: origin and axes".
#include <opencv2/core.hpp>

#include "calib/calibrate.h"

namespace skjump {

// `image` may be empty (a points-only calibration): a grey canvas of the calibration's size is
// used. Residual vectors are drawn `magnify` times their length. Returns a BGR image.
cv::Mat DrawCalibrationDebugImage(const cv::Mat& image, const CalibrationResult& result, double magnify = 50);

}  // namespace skjump
