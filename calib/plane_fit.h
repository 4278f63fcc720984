#pragma once
// Fitting the image <-> plane mapping to control points: a normalised DLT homography (Hartley),
// then a Ceres refinement of the homography together with optional radial distortion
// (PixelDistortion of plane_calibration.h) under a robust (Huber) loss on the pixel residuals.
#include <cmath>
#include <optional>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "calib/plane_calibration.h"

namespace skjump {

// kAuto asks for the model the control points support (ChooseDistortion below); it is resolved
// to one of the others before a fit (FitPlaneMapping refuses it).
enum class DistortionModel { kNone, kK1, kK1K2, kAuto };
const char* DistortionModelName(DistortionModel model);
// "auto", "none", "k1", "k1k2"; throws UsageError otherwise.
DistortionModel ParseDistortionModel(const std::string& text);

enum class CentreMode { kAuto, kFixed, kFree };

// The perspective terms of the homography (h31, h32). A camera whose optical axis is
// perpendicular to the plane images it affinely; fitting perspective terms the points do not
// support turns corner noise into errors that grow quadratically away from the frame (about 1 px
// 5 m beyond a 2 m frame). kAuto keeps them only when an F-test on the residuals says they are
// significant (p < 0.01); with 4 points (no residual to test) the homography is exact.
enum class PerspectiveMode { kAuto, kOn, kOff };
const char* PerspectiveModeName(PerspectiveMode mode);
// "auto", "on", "off"; throws UsageError otherwise.
PerspectiveMode ParsePerspectiveMode(const std::string& text);

struct PlaneFitOptions {
  DistortionModel distortion = DistortionModel::kNone;
  // Distortion centre: fixed at the image centre unless kFree, or kAuto and there are at least
  // 30 points covering 60 % of the image in both directions (else it is not identifiable).
  CentreMode centre = CentreMode::kAuto;
  PerspectiveMode perspective = PerspectiveMode::kAuto;
  double robust_px = 1.0;  // Huber scale: residuals beyond it count linearly (a misclicked point)
  int width = 0, height = 0;  // image size (px)
};

struct PlaneFit {
  Eigen::Matrix3d world_to_pixel = Eigen::Matrix3d::Identity();  // plane (m) -> undistorted px
  PixelDistortion distortion;
  bool centre_fitted = false;
  bool perspective_fitted = true;  // false: an affine mapping (h31 = h32 = 0)
  double perspective_p = NAN;      // kAuto's F-test p-value (NaN when not tested)
  int iterations = 0;
  bool converged = false;
  // 1-sigma uncertainty model for the report: covariance of the parameters [h (8), k1, k2, cx, cy]
  // (only the fitted ones, in that order) scaled by the residual variance; empty if not available.
  Eigen::MatrixXd covariance;
  std::vector<int> fitted;  // parameter indices (0..11) that `covariance` rows refer to
  double sigma_px = 0;      // residual standard deviation (px), from the fit's degrees of freedom
  // The normalised parameterisation the covariance refers to.
  Eigen::Matrix3d normalised_plane = Eigen::Matrix3d::Identity();
  Eigen::Matrix3d pixel_denormaliser = Eigen::Matrix3d::Identity();
  double normalised_h[8] = {1, 0, 0, 0, 1, 0, 0, 0};
};

// The homography (3x3, H(2,2) = 1 where possible) mapping plane points to pixels by the
// normalised DLT. Throws InputError(source, ...) for fewer than 4 points or a degenerate
// (collinear) configuration.
Eigen::Matrix3d NormalisedDlt(const std::vector<Eigen::Vector2d>& plane, const std::vector<Eigen::Vector2d>& pixels,
                              const std::string& source);

// The full fit. `plane` in metres, `pixels` observed (distorted) pixels.
PlaneFit FitPlaneMapping(const std::vector<Eigen::Vector2d>& plane, const std::vector<Eigen::Vector2d>& pixels,
                         const PlaneFitOptions& options, const std::string& source);

// World point of a pixel under a fit's parameters perturbed by `delta` (same layout as
// PlaneFit::fitted), used to propagate the covariance to world errors.
Eigen::Vector2d PlaneFitToWorld(const PlaneFit& fit, const Eigen::VectorXd& delta, const Eigen::Vector2d& pixel);

// Upper-tail p-value of the F-test of `extra` parameters added to a least-squares fit: the
// residual sum of squares drops from `reduced` to `full`, which has `dof` degrees of freedom left
// (NaN without any). `f_statistic` receives F.
double NestedFTestP(double reduced, double full, int extra, int dof, double* f_statistic);

// The evidence of --distortion auto: nested fits none -> k1 -> k1k2 of the same points (the
// distortion centre fixed at the image centre, the perspective terms as the distortion-free fit
// chose them), each added term kept only when an F-test of the residuals finds it significant
// (p < kDistortionAlpha): radial distortion is then chosen as the perspective terms are. A term
// the points do not support is not fitted, so noise is not turned into a distortion.
inline constexpr double kDistortionAlpha = 0.001;
struct DistortionChoice {
  DistortionModel chosen = DistortionModel::kNone;
  int points = 0;
  double rms_none_px = NAN, rms_k1_px = NAN, rms_k1k2_px = NAN;  // plain residual RMS of each fit (NaN: not fitted)
  double f_k1 = NAN, p_k1 = NAN;  // F statistic and p-value of k1 against none (1 and dof_k1 degrees of freedom)
  double f_k2 = NAN, p_k2 = NAN;  // of k2 against k1 alone (tested only when k1 is significant)
  int dof_k1 = 0, dof_k1k2 = 0;
  double k1 = NAN, k1_sigma = NAN;  // the k1 fit's estimate and its 1-sigma (covariance)
  double k2 = NAN, k2_sigma = NAN;  // the k1k2 fit's k2
  // How far the pixel -> plane mappings of the distortion-free fit and the k1 fit part (m, largest
  // over a 21 x 21 grid of the whole image): what fitting k1 changes in world positions.
  double k1_field_difference_m = NAN;
  double k1k2_field_difference_m = NAN;  // the same for the k1k2 fit against the k1 fit
  double significance() const { return k1_sigma > 0 ? std::abs(k1) / k1_sigma : NAN; }
};

// The test above. `options.distortion` is ignored; fewer than 6 points are too few to judge
// (kNone, nothing tested).
DistortionChoice ChooseDistortion(const std::vector<Eigen::Vector2d>& plane, const std::vector<Eigen::Vector2d>& pixels,
                                  const PlaneFitOptions& options, const std::string& source);

// 1-sigma world position uncertainty (m, major semi-axis) of a pixel's world point from the
// fit's covariance; NaN when there is no covariance. With `anchor` (the origin pixel that places
// the world) the uncertainty of the point relative to the anchor's, which is what a world placed
// by that pixel inherits (0 at the anchor).
double PlaneFitWorldSigma(const PlaneFit& fit, const Eigen::Vector2d& pixel,
                          const std::optional<Eigen::Vector2d>& anchor = std::nullopt);

}  // namespace skjump
