#include "calib/plane_fit.h"

#include <algorithm>
#include <cmath>
#include <memory>
#include <stdexcept>
#include <utility>

#include <Eigen/Eigenvalues>
#include <Eigen/LU>
#include <Eigen/SVD>
#include <boost/math/distributions/fisher_f.hpp>
#include <ceres/ceres.h>

#include "core/error.h"

namespace skjump {
namespace {

// Similarity that moves the points' centroid to 0 and their mean distance to sqrt(2).
Eigen::Matrix3d Normaliser(const std::vector<Eigen::Vector2d>& points) {
  Eigen::Vector2d mean = Eigen::Vector2d::Zero();
  for (const auto& p : points) mean += p;
  mean /= static_cast<double>(points.size());
  double distance = 0;
  for (const auto& p : points) distance += (p - mean).norm();
  distance /= static_cast<double>(points.size());
  const double s = distance > 0 ? std::sqrt(2.0) / distance : 1.0;
  Eigen::Matrix3d t;
  t << s, 0, -s * mean.x(), 0, s, -s * mean.y(), 0, 0, 1;
  return t;
}

Eigen::Vector2d Apply(const Eigen::Matrix3d& h, const Eigen::Vector2d& p) {
  const Eigen::Vector3d q = h * Eigen::Vector3d(p.x(), p.y(), 1.0);
  return q.head<2>() / q.z();
}

// Smallest singular value ratio of the centred points: 0 for collinear points.
double Spread(const std::vector<Eigen::Vector2d>& points) {
  Eigen::Vector2d mean = Eigen::Vector2d::Zero();
  for (const auto& p : points) mean += p;
  mean /= static_cast<double>(points.size());
  Eigen::Matrix2d scatter = Eigen::Matrix2d::Zero();
  for (const auto& p : points) scatter += (p - mean) * (p - mean).transpose();
  Eigen::SelfAdjointEigenSolver<Eigen::Matrix2d> solver(scatter);
  const double big = solver.eigenvalues()(1);
  return big > 0 ? std::sqrt(std::max(0.0, solver.eigenvalues()(0)) / big) : 0;
}

// Pixel residual of one control point; parameters in normalised coordinates so that Ceres works
// on numbers of order one.
struct PointResidual {
  Eigen::Vector2d plane_n;     // normalised plane point
  Eigen::Vector2d observed;    // px
  Eigen::Matrix3d pixel_denormaliser;
  double scale;

  template <typename T>
  bool operator()(const T* h, const T* k, const T* c, T* residual) const {
    const T x = T(plane_n.x()), y = T(plane_n.y());
    const T qx = h[0] * x + h[1] * y + h[2];
    const T qy = h[3] * x + h[4] * y + h[5];
    const T qz = h[6] * x + h[7] * y + T(1.0);
    const T nx = qx / qz, ny = qy / qz;
    const Eigen::Matrix3d& d = pixel_denormaliser;
    const T px = d(0, 0) * nx + d(0, 1) * ny + d(0, 2);
    const T py = d(1, 0) * nx + d(1, 1) * ny + d(1, 2);
    const T dx = px - c[0], dy = py - c[1];
    const T r2 = (dx * dx + dy * dy) / (scale * scale);
    const T f = T(1.0) + k[0] * r2 + k[1] * r2 * r2;
    residual[0] = c[0] + dx * f - T(observed.x());
    residual[1] = c[1] + dy * f - T(observed.y());
    return true;
  }
};

struct FitState {
  Eigen::Matrix3d tw, tp_inv;  // plane normaliser, pixel denormaliser
  double h[8];
  double k[2];
  double c[2];
  double scale;
};

Eigen::Matrix3d HomographyFromState(const FitState& s) {
  Eigen::Matrix3d hn;
  hn << s.h[0], s.h[1], s.h[2], s.h[3], s.h[4], s.h[5], s.h[6], s.h[7], 1.0;
  Eigen::Matrix3d h = s.tp_inv * hn * s.tw;
  return h / h(2, 2);
}

struct Refinement {
  std::unique_ptr<ceres::Problem> problem;
  ceres::Solver::Summary summary;
};

// Refines `s` on the control points with Ceres; with `affine` the perspective terms stay 0
// (the normalisers are similarities, so h6 = h7 = 0 is an affine map in metres and pixels too).
Refinement Refine(FitState& s, const std::vector<Eigen::Vector2d>& plane, const std::vector<Eigen::Vector2d>& pixels,
                  const PlaneFitOptions& options, int n_distortion, bool free_centre, bool affine) {
  Refinement r;
  r.problem = std::make_unique<ceres::Problem>();
  ceres::Problem& problem = *r.problem;
  for (size_t i = 0; i < plane.size(); ++i) {
    auto* functor = new PointResidual{Apply(s.tw, plane[i]), pixels[i], s.tp_inv, s.scale};
    auto* cost = new ceres::AutoDiffCostFunction<PointResidual, 2, 8, 2, 2>(functor);
    problem.AddResidualBlock(cost, new ceres::HuberLoss(options.robust_px), s.h, s.k, s.c);
  }
  if (affine) s.h[6] = s.h[7] = 0, problem.SetManifold(s.h, new ceres::SubsetManifold(8, {6, 7}));
  if (n_distortion == 0) problem.SetParameterBlockConstant(s.k);
  if (n_distortion == 1) problem.SetManifold(s.k, new ceres::SubsetManifold(2, {1}));
  if (!free_centre) problem.SetParameterBlockConstant(s.c);
  ceres::Solver::Options solver_options;
  solver_options.linear_solver_type = ceres::DENSE_QR;
  solver_options.max_num_iterations = 200;
  solver_options.function_tolerance = 1e-14;
  solver_options.parameter_tolerance = 1e-14;
  solver_options.gradient_tolerance = 1e-16;
  solver_options.num_threads = 1;
  ceres::Solve(solver_options, &problem, &r.summary);
  return r;
}

// Plain squared pixel residuals of a state (the robust loss only guards the fit).
double SumOfSquares(const FitState& s, const std::vector<Eigen::Vector2d>& plane, const std::vector<Eigen::Vector2d>& pixels) {
  const Eigen::Matrix3d h = HomographyFromState(s);
  const PixelDistortion distortion{s.k[0], s.k[1], {s.c[0], s.c[1]}, s.scale};
  double sum2 = 0;
  for (size_t i = 0; i < plane.size(); ++i) sum2 += (distortion.Distort(Apply(h, plane[i])) - pixels[i]).squaredNorm();
  return sum2;
}

}  // namespace

const char* PerspectiveModeName(PerspectiveMode mode) {
  switch (mode) {
    case PerspectiveMode::kAuto: return "auto";
    case PerspectiveMode::kOn: return "on";
    case PerspectiveMode::kOff: return "off";
  }
  return "?";
}

PerspectiveMode ParsePerspectiveMode(const std::string& text) {
  if (text == "auto") return PerspectiveMode::kAuto;
  if (text == "on") return PerspectiveMode::kOn;
  if (text == "off") return PerspectiveMode::kOff;
  throw UsageError("--perspective must be auto, on or off, not '" + text + "'");
}

const char* DistortionModelName(DistortionModel model) {
  switch (model) {
    case DistortionModel::kNone: return "none";
    case DistortionModel::kK1: return "k1";
    case DistortionModel::kK1K2: return "k1k2";
    case DistortionModel::kAuto: return "auto";
  }
  return "none";
}

DistortionModel ParseDistortionModel(const std::string& text) {
  if (text == "none") return DistortionModel::kNone;
  if (text == "k1") return DistortionModel::kK1;
  if (text == "k1k2") return DistortionModel::kK1K2;
  if (text == "auto") return DistortionModel::kAuto;
  throw UsageError("--distortion must be auto, none, k1 or k1k2, not '" + text + "'");
}

Eigen::Matrix3d NormalisedDlt(const std::vector<Eigen::Vector2d>& plane, const std::vector<Eigen::Vector2d>& pixels,
                              const std::string& source) {
  const size_t n = plane.size();
  if (n < 4)
    throw InputError(source, "", "has " + std::to_string(n) + " control point" + (n == 1 ? "" : "s") +
                                     ", a plane calibration needs at least 4",
                     "give the four frame corners (or more points) with known coordinates");
  if (Spread(plane) < 1e-3)
    throw InputError(source, "", "the control points' plane coordinates are collinear",
                     "use points spread over the plane, e.g. the four frame corners");
  if (Spread(pixels) < 1e-3)
    throw InputError(source, "", "the control points' pixels are collinear", "check the clicked positions");
  const Eigen::Matrix3d tw = Normaliser(plane), tp = Normaliser(pixels);
  Eigen::MatrixXd a(2 * n, 9);
  for (size_t i = 0; i < n; ++i) {
    const Eigen::Vector2d w = Apply(tw, plane[i]), p = Apply(tp, pixels[i]);
    a.row(2 * i) << -w.x(), -w.y(), -1, 0, 0, 0, p.x() * w.x(), p.x() * w.y(), p.x();
    a.row(2 * i + 1) << 0, 0, 0, -w.x(), -w.y(), -1, p.y() * w.x(), p.y() * w.y(), p.y();
  }
  Eigen::JacobiSVD<Eigen::MatrixXd> svd(a, Eigen::ComputeFullV);
  const Eigen::VectorXd sv = svd.singularValues();
  // With exactly 4 points the null space is one-dimensional unless three of them are collinear.
  if (sv.size() >= 8 && sv(7) < 1e-9 * sv(0))
    throw InputError(source, "", "the control points are degenerate (three or more of four on one line)",
                     "add points off that line");
  const Eigen::VectorXd v = svd.matrixV().col(8);
  Eigen::Matrix3d hn;
  hn << v(0), v(1), v(2), v(3), v(4), v(5), v(6), v(7), v(8);
  Eigen::Matrix3d h = tp.inverse() * hn * tw;
  if (std::abs(h(2, 2)) < 1e-12)
    throw InputError(source, "", "the control points map the plane's origin to infinity", "check the points");
  return h / h(2, 2);
}

PlaneFit FitPlaneMapping(const std::vector<Eigen::Vector2d>& plane, const std::vector<Eigen::Vector2d>& pixels,
                         const PlaneFitOptions& options, const std::string& source) {
  if (options.distortion == DistortionModel::kAuto)
    throw std::invalid_argument("FitPlaneMapping: resolve --distortion auto with ChooseDistortion first");
  const Eigen::Matrix3d h0 = NormalisedDlt(plane, pixels, source);
  const size_t n = plane.size();
  const int n_distortion = options.distortion == DistortionModel::kNone ? 0 : options.distortion == DistortionModel::kK1 ? 1 : 2;
  // Is the distortion centre identifiable? Only with many points over most of the image.
  double umin = 1e18, umax = -1e18, vmin = 1e18, vmax = -1e18;
  for (const auto& p : pixels) {
    umin = std::min(umin, p.x()), umax = std::max(umax, p.x());
    vmin = std::min(vmin, p.y()), vmax = std::max(vmax, p.y());
  }
  const bool spread = options.width > 0 && (umax - umin) >= 0.6 * options.width && (vmax - vmin) >= 0.6 * options.height;
  const bool free_centre = n_distortion > 0 && (options.centre == CentreMode::kFree ||
                                                (options.centre == CentreMode::kAuto && n >= 30 && spread));
  const int n_params = 8 + n_distortion + (free_centre ? 2 : 0);
  // Without distortion 4 points determine the homography exactly (no residual left to judge it
  // by, but a valid calibration); each distortion term needs points beyond that.
  if (n_distortion > 0 && static_cast<int>(2 * n) < n_params + 2)
    throw InputError(source, "", "has " + std::to_string(n) + " control points, too few to fit distortion '" +
                                     DistortionModelName(options.distortion) + "' as well",
                     "use --distortion none or add control points");

  FitState s;
  s.tw = Normaliser(plane);
  const Eigen::Matrix3d tp = Normaliser(pixels);
  s.tp_inv = tp.inverse();
  Eigen::Matrix3d hn = tp * h0 * s.tw.inverse();
  hn /= hn(2, 2);
  for (int i = 0; i < 8; ++i) s.h[i] = hn(i / 3, i % 3);
  s.k[0] = s.k[1] = 0;
  s.c[0] = options.width > 0 ? (options.width - 1) / 2.0 : 0;
  s.c[1] = options.height > 0 ? (options.height - 1) / 2.0 : 0;
  s.scale = options.width > 0 ? options.width : 1;

  FitState affine_state = s;  // the problems refer to their state's arrays: keep both in place
  const int projective_dof = static_cast<int>(2 * n) - n_params;
  bool affine = options.perspective == PerspectiveMode::kOff;
  double p_value = NAN;
  // The projective refinement is needed unless the mapping is affine by request.
  Refinement refinement;
  if (!affine) refinement = Refine(s, plane, pixels, options, n_distortion, free_centre, false);
  if (options.perspective != PerspectiveMode::kOn && (affine || projective_dof > 0)) {
    Refinement affine_refinement = Refine(affine_state, plane, pixels, options, n_distortion, free_centre, true);
    if (!affine) {
      // F-test of the two extra parameters against the projective fit's residual variance.
      const double ss_projective = SumOfSquares(s, plane, pixels);
      const double ss_affine = SumOfSquares(affine_state, plane, pixels);
      const double gain = ss_affine - ss_projective;
      if (gain <= 1e-9 * ss_affine + 1e-18) {
        p_value = 1;
      } else if (ss_projective > 0) {
        const double f = (gain / 2) / (ss_projective / projective_dof);
        p_value = boost::math::cdf(boost::math::complement(boost::math::fisher_f(2, projective_dof), f));
      } else {
        p_value = 0;
      }
      affine = p_value >= 0.01;
    }
    if (affine) refinement = std::move(affine_refinement);
  }
  const FitState& fitted = affine ? affine_state : s;
  ceres::Problem& problem = *refinement.problem;
  const ceres::Solver::Summary& summary = refinement.summary;

  PlaneFit fit;
  fit.world_to_pixel = HomographyFromState(fitted);
  fit.distortion.k1 = fitted.k[0];
  fit.distortion.k2 = fitted.k[1];
  fit.distortion.centre = {fitted.c[0], fitted.c[1]};
  fit.distortion.scale = fitted.scale;
  fit.centre_fitted = free_centre;
  fit.perspective_fitted = !affine;
  fit.perspective_p = p_value;
  fit.iterations = static_cast<int>(summary.iterations.size());
  fit.converged = summary.termination_type == ceres::CONVERGENCE;

  const int dof = projective_dof + (affine ? 2 : 0);
  fit.sigma_px = dof > 0 ? std::sqrt(SumOfSquares(fitted, plane, pixels) / dof) : 0;

  // Parameter covariance (in the layout h0..h7, k1, k2, cx, cy of the fitted ones).
  fit.fitted.clear();
  for (int i = 0; i < (affine ? 6 : 8); ++i) fit.fitted.push_back(i);
  for (int i = 0; i < n_distortion; ++i) fit.fitted.push_back(8 + i);
  if (free_centre) fit.fitted.push_back(10), fit.fitted.push_back(11);
  if (dof > 0) {
    ceres::Covariance::Options covariance_options;
    covariance_options.algorithm_type = ceres::DENSE_SVD;
    covariance_options.null_space_rank = -1;
    ceres::Covariance covariance(covariance_options);
    std::vector<const double*> blocks = {fitted.h};
    if (n_distortion > 0) blocks.push_back(fitted.k);
    if (free_centre) blocks.push_back(fitted.c);
    if (covariance.Compute(blocks, &problem)) {
      // GetCovarianceMatrixInTangentSpace gives the fitted (tangent) parameters only.
      const int size = static_cast<int>(fit.fitted.size());
      std::vector<double> values(size * size);
      if (covariance.GetCovarianceMatrixInTangentSpace(blocks, values.data())) {
        fit.covariance = Eigen::Map<Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>>(values.data(), size, size);
        fit.covariance *= fit.sigma_px * fit.sigma_px;
      }
    }
  }
  // Keep what the perturbation helper needs to rebuild the normalised parameters.
  fit.normalised_plane = fitted.tw;
  fit.pixel_denormaliser = fitted.tp_inv;
  for (int i = 0; i < 8; ++i) fit.normalised_h[i] = fitted.h[i];
  return fit;
}

Eigen::Vector2d PlaneFitToWorld(const PlaneFit& fit, const Eigen::VectorXd& delta, const Eigen::Vector2d& pixel) {
  double p[12];
  for (int i = 0; i < 8; ++i) p[i] = fit.normalised_h[i];
  p[8] = fit.distortion.k1;
  p[9] = fit.distortion.k2;
  p[10] = fit.distortion.centre.x();
  p[11] = fit.distortion.centre.y();
  for (size_t i = 0; i < fit.fitted.size() && i < static_cast<size_t>(delta.size()); ++i) p[fit.fitted[i]] += delta(i);
  Eigen::Matrix3d hn;
  hn << p[0], p[1], p[2], p[3], p[4], p[5], p[6], p[7], 1.0;
  const Eigen::Matrix3d h = fit.pixel_denormaliser * hn * fit.normalised_plane;
  PixelDistortion distortion{p[8], p[9], {p[10], p[11]}, fit.distortion.scale};
  return Apply(h.inverse(), distortion.Undistort(pixel));
}

double NestedFTestP(double reduced, double full, int extra, int dof, double* f_out) {
  const double gain = reduced - full;
  if (dof <= 0) return *f_out = NAN, NAN;
  if (gain <= 1e-12 * reduced + 1e-18) return *f_out = 0, 1.0;
  if (full <= 0) return *f_out = INFINITY, 0.0;
  const double f = (gain / extra) / (full / dof);
  *f_out = f;
  return boost::math::cdf(boost::math::complement(boost::math::fisher_f(extra, dof), f));
}

namespace {

// Plain residual sum of squares and degrees of freedom of a fit (sigma_px is their ratio's root).
std::pair<double, int> ResidualSum(const PlaneFit& fit, size_t n) {
  const int dof = static_cast<int>(2 * n) - static_cast<int>(fit.fitted.size());
  return {dof > 0 ? fit.sigma_px * fit.sigma_px * dof : 0.0, dof};
}


// Largest distance (m) between two fits' plane points over a 21 x 21 grid of the image.
double FieldDifference(const PlaneFit& a, const PlaneFit& b, int width, int height) {
  double worst = 0;
  const Eigen::VectorXd none;
  for (int i = 0; i <= 20; ++i)
    for (int j = 0; j <= 20; ++j) {
      const Eigen::Vector2d pixel(i * (width - 1) / 20.0, j * (height - 1) / 20.0);
      const double d = (PlaneFitToWorld(a, none, pixel) - PlaneFitToWorld(b, none, pixel)).norm();
      if (std::isfinite(d)) worst = std::max(worst, d);
    }
  return worst;
}

double ParameterSigma(const PlaneFit& fit, int parameter) {
  const auto at = std::find(fit.fitted.begin(), fit.fitted.end(), parameter) - fit.fitted.begin();
  return at < fit.covariance.rows() ? std::sqrt(std::max(0.0, fit.covariance(at, at))) : NAN;
}

}  // namespace

DistortionChoice ChooseDistortion(const std::vector<Eigen::Vector2d>& plane, const std::vector<Eigen::Vector2d>& pixels,
                                  const PlaneFitOptions& options, const std::string& source) {
  DistortionChoice choice;
  const size_t n = plane.size();
  choice.points = static_cast<int>(n);
  PlaneFitOptions o = options;
  o.distortion = DistortionModel::kNone;
  if (n < 6) {
    const auto [ss, dof] = ResidualSum(FitPlaneMapping(plane, pixels, o, source), n);
    choice.rms_none_px = std::sqrt(ss / std::max<size_t>(1, n));
    return choice;
  }
  // The mapping family (affine or projective) is the one the k1 fit chooses: unmodelled
  // distortion can pass for perspective terms, which would then hide it. Within that family the
  // models are nested, so the F-test applies.
  o.centre = CentreMode::kFixed;
  o.distortion = DistortionModel::kK1;
  const PlaneFit k1 = FitPlaneMapping(plane, pixels, o, source);
  o.perspective = k1.perspective_fitted ? PerspectiveMode::kOn : PerspectiveMode::kOff;
  o.distortion = DistortionModel::kNone;
  const PlaneFit none = FitPlaneMapping(plane, pixels, o, source);
  const auto [ss_none, dof_none] = ResidualSum(none, n);
  choice.rms_none_px = std::sqrt(ss_none / n);
  const auto [ss_k1, dof_k1] = ResidualSum(k1, n);
  choice.dof_k1 = dof_k1;
  choice.rms_k1_px = std::sqrt(ss_k1 / n);
  choice.k1 = k1.distortion.k1;
  choice.k1_sigma = ParameterSigma(k1, 8);
  choice.k1_field_difference_m = FieldDifference(none, k1, options.width, options.height);
  choice.p_k1 = NestedFTestP(ss_none, ss_k1, 1, dof_k1, &choice.f_k1);
  if (!(choice.p_k1 < kDistortionAlpha)) return choice;
  choice.chosen = DistortionModel::kK1;
  if (dof_k1 < 3) return choice;  // no residual left to judge k2 by
  o.distortion = DistortionModel::kK1K2;
  const PlaneFit k1k2 = FitPlaneMapping(plane, pixels, o, source);
  const auto [ss_k1k2, dof_k1k2] = ResidualSum(k1k2, n);
  choice.dof_k1k2 = dof_k1k2;
  choice.rms_k1k2_px = std::sqrt(ss_k1k2 / n);
  choice.k2 = k1k2.distortion.k2;
  choice.k2_sigma = ParameterSigma(k1k2, 9);
  choice.k1k2_field_difference_m = FieldDifference(k1, k1k2, options.width, options.height);
  choice.p_k2 = NestedFTestP(ss_k1, ss_k1k2, 1, dof_k1k2, &choice.f_k2);
  if (choice.p_k2 < kDistortionAlpha) choice.chosen = DistortionModel::kK1K2;
  return choice;
}

double PlaneFitWorldSigma(const PlaneFit& fit, const Eigen::Vector2d& pixel, const std::optional<Eigen::Vector2d>& anchor) {
  const int m = static_cast<int>(fit.covariance.rows());
  if (m == 0 || m != static_cast<int>(fit.fitted.size())) return NAN;
  Eigen::MatrixXd jacobian(2, m);
  for (int i = 0; i < m; ++i) {
    const double step = std::max(1e-7, 1e-3 * std::sqrt(std::max(fit.covariance(i, i), 0.0)));
    Eigen::VectorXd delta = Eigen::VectorXd::Zero(m);
    delta(i) = step;
    auto world = [&](const Eigen::VectorXd& d) -> Eigen::Vector2d {
      return anchor ? Eigen::Vector2d(PlaneFitToWorld(fit, d, pixel) - PlaneFitToWorld(fit, d, *anchor)) : PlaneFitToWorld(fit, d, pixel);
    };
    const Eigen::Vector2d plus = world(delta);
    delta(i) = -step;
    const Eigen::Vector2d minus = world(delta);
    jacobian.col(i) = (plus - minus) / (2 * step);
  }
  const Eigen::Matrix2d world_covariance = jacobian * fit.covariance * jacobian.transpose();
  Eigen::SelfAdjointEigenSolver<Eigen::Matrix2d> solver(world_covariance);
  return std::sqrt(std::max(0.0, solver.eigenvalues()(1)));
}

}  // namespace skjump
