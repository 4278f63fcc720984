#pragma once
// Where the calibration's error is (issue 16): the predicted 1-sigma world position error over
// the picture, sampled on a grid of pixels (stored in calib.json's report as "error_field", so
// analyze can draw it for a loaded calibration too), drawn as calib_error.png (a colour map over
// the picture with contours labelled in mm and the athlete's path), and read at the athlete's
// positions 5 m before the edge, at the edge and 5 m after it.
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include <Eigen/Core>
#include <opencv2/core.hpp>

#include "calib/plane_calibration.h"
#include "core/json_file.h"

namespace skjump {

// The error grid: node (i, j) at pixel (i * (width - 1) / (cols - 1), j * (height - 1) / (rows - 1)).
struct ErrorField {
  int width = 0, height = 0, cols = 0, rows = 0;
  std::vector<double> sigma_m;  // row-major, rows x cols; NaN where unknown
  std::string source;           // what predicted it: "joint field fit", "plane fit covariance"

  bool empty() const { return sigma_m.empty(); }
  // Bilinear between the nodes (NaN outside the image or without a field).
  double At(const Eigen::Vector2d& pixel) const;
  Json ToJson() const;  // {"width", "height", "cols", "rows", "sigma_mm": [[...]], "source"}
  // std::nullopt when `json` has no usable field.
  static std::optional<ErrorField> FromJson(const Json& json);
};

// Samples `sigma_m` (pixel -> predicted 1-sigma error, m) on a cols x rows grid.
ErrorField SampleErrorField(int width, int height, const std::function<double(const Eigen::Vector2d&)>& sigma_m,
                            const std::string& source, int cols = 33, int rows = 25);

// The predicted error where the athlete is at world X = -5, 0, +5 m.
struct AthleteError {
  double x_m = 0;                       // world X of the position
  Eigen::Vector2d world = Eigen::Vector2d::Zero();  // m, the athlete's point used
  Eigen::Vector2d pixel = Eigen::Vector2d::Zero();
  double sigma_mm = NAN;                // NaN: outside the picture or no field
};
inline constexpr double kAthleteErrorWarnMm = 10.0;  // a predicted error above this at -5/0/+5 m warns
// The athlete's point at each of `xs`: from `path` (world points, m, e.g. the tracked hip) the one
// nearest in X, or (empty path) the point (x, default_y).
std::vector<AthleteError> AthleteErrors(const ErrorField& field, const PlaneCalibration& calibration,
                                        const std::vector<Eigen::Vector2d>& path, const std::vector<double>& xs = {-5, 0, 5},
                                        double default_y = 1.0);
// "predicted 1-sigma error at the athlete: 3.1 mm at X -5 m, 1.2 mm at 0 m, 4.0 mm at +5 m".
std::string AthleteErrorText(const std::vector<AthleteError>& errors);

// calib_error.png: the field as colours over `picture` (BGR or grey; empty: a grey canvas), contours
// at 1, 2, 5, 10, 20, 50, 100 mm labelled, each path (pixels) drawn as a line with its label, the
// athlete positions marked with their errors, and a legend.
struct ErrorMapPath {
  std::string label;
  std::vector<Eigen::Vector2d> pixels;
};
cv::Mat DrawErrorMap(const cv::Mat& picture, const ErrorField& field, const std::vector<ErrorMapPath>& paths,
                     const std::vector<AthleteError>& marks);

// The path drawn by calibrate alone: where the athlete will be, world Y = `y` m from X -7 to +5 m.
ErrorMapPath AthleteBand(const PlaneCalibration& calibration, double y = 1.0);

}  // namespace skjump
