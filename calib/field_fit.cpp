#include "calib/field_fit.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <map>
#include <memory>

#include <Eigen/Cholesky>
#include <Eigen/Eigenvalues>
#include <Eigen/Geometry>
#include <Eigen/LU>
#include <boost/math/distributions/fisher_f.hpp>
#include <ceres/ceres.h>
#include <ceres/rotation.h>

#include "calib/camera_estimation.h"
#include "core/error.h"
#include "core/string_printf.h"

namespace skjump {
namespace {

constexpr double kDefaultCameraDistance = 10.0;  // m, the study's set-up
// f counts as determined when its standard error is below 10 % (the plane offset's scale
// correction is then good to a tenth of itself: 0.5 % at 0.5 m from a camera 10 m away).
constexpr double kMaxFocalRelativeSigma = 0.1;
// A line whose points move by less than this (px RMS from their best line) when k1 changes by
// kLineProbeK1 carries no information on the distortion (through the centre, or too short).
constexpr double kLineProbeK1 = 0.05, kMinLineBendPx = 0.05;

using Block6 = std::array<double, 6>;
using Block2 = std::array<double, 2>;

// World -> pixel through the camera parameters (CameraModel's radial model, square pixels).
template <typename T>
void ProjectWorld(const T* focal, const T* centre, const T* k, const T* camera, const T* world, T* pixel) {
  T p[3];
  ceres::AngleAxisRotatePoint(camera, world, p);
  for (int i = 0; i < 3; ++i) p[i] += camera[3 + i];
  const T x = p[0] / p[2], y = p[1] / p[2];
  const T r2 = x * x + y * y;
  const T d = T(1.0) + k[0] * r2 + k[1] * r2 * r2;
  pixel[0] = focal[0] * x * d + centre[0];
  pixel[1] = focal[0] * y * d + centre[1];
}

// A point at `position` in its pose's plane (x, y, 0); the pose maps that plane into the world.
struct CornerResidual {
  Eigen::Vector2d position, observed;
  template <typename T>
  bool operator()(const T* focal, const T* centre, const T* k, const T* camera, const T* pose, T* residual) const {
    const T local[3] = {T(position.x()), T(position.y()), T(0.0)};
    T world[3], pixel[2];
    ceres::AngleAxisRotatePoint(pose, local, world);
    for (int i = 0; i < 3; ++i) world[i] += pose[3 + i];
    ProjectWorld(focal, centre, k, camera, world, pixel);
    residual[0] = pixel[0] - T(observed.x());
    residual[1] = pixel[1] - T(observed.y());
    return true;
  }
};

// Plumb line: distance (px) of the undistorted pixel from the line (theta, rho) in normalised
// undistorted coordinates.
struct LineResidual {
  Eigen::Vector2d observed;
  template <typename T>
  bool operator()(const T* focal, const T* centre, const T* k, const T* line, T* residual) const {
    const T xd = (T(observed.x()) - centre[0]) / focal[0], yd = (T(observed.y()) - centre[1]) / focal[0];
    T x = xd, y = yd;
    for (int i = 0; i < 20; ++i) {  // fixed point of the radial model: converges fast for real lenses
      const T r2 = x * x + y * y;
      const T d = T(1.0) + k[0] * r2 + k[1] * r2 * r2;
      x = xd / d;
      y = yd / d;
    }
    residual[0] = focal[0] * (cos(line[0]) * x + sin(line[0]) * y - line[1]);
    return true;
  }
};

enum class PoseKind { kFree, kFixed, kInPlane };

struct Model {
  bool focal = true;
  int distortion = 0;  // 0 none, 1 k1, 2 k1 k2
  bool centre = false;
  double held_k1 = 0;  // k1's value when not fitted (0, or a limit for the error bound)
};

struct State {
  double focal[1] = {0}, centre[2] = {0, 0}, k[2] = {0, 0};
  double camera[6] = {0, 0, 0, 0, 0, 0};  // world -> camera, angle-axis + translation
  std::vector<Block6> poses;              // frame -> world
  Block6 identity = {0, 0, 0, 0, 0, 0};   // the world itself, for world points
  std::vector<Block2> lines;              // theta, rho
};

// A source of residuals: a pose's corners, the world points, one line.
struct Source {
  std::string name, group;  // group: the share's source ("tags pose 2", "points", "lines")
  std::vector<ceres::ResidualBlockId> blocks;
  std::vector<std::vector<double*>> parameters;
  int residual_size = 0;
};

// A solved problem. The problem refers to the state's arrays, which therefore live on the heap.
struct Solved {
  std::unique_ptr<State> state;
  std::unique_ptr<ceres::Problem> problem;
  std::vector<Source> sources;
  Model model;
  ceres::Solver::Summary summary;
  double sum_squares = 0;
  int residuals = 0, parameters = 0;
  int dof() const { return residuals - parameters; }
  double sigma() const { return dof() > 0 ? std::sqrt(sum_squares / dof()) : 0; }
};

std::string PoseName(const FieldFitInput& input, size_t i) {
  return input.poses[i].label.empty() ? "pose " + std::to_string(i + 1) : input.poses[i].label;
}

std::vector<PoseKind> PoseKinds(const FieldFitInput& input, const std::string& source) {
  std::vector<PoseKind> kinds;
  int placed = 0;
  for (size_t i = 0; i < input.poses.size(); ++i) {
    const FramePose& pose = input.poses[i];
    if (pose.corners.size() < 4)
      throw InputError(source, PoseName(input, i), "has " + std::to_string(pose.corners.size()) + " corners; a pose needs at least 4",
                       "use poses where at least one tag of the frame is found");
    const bool world = pose.corners.front().system == PointSystem::kWorld;
    for (const auto& c : pose.corners)
      if ((c.system == PointSystem::kWorld) != world)
        throw InputError(source, PoseName(input, i), "mixes frame- and world-system corners", "give one system per pose");
    if (world && !pose.placed)
      throw InputError(source, PoseName(input, i), "has world-system corners but is not the placed pose",
                       "only the pose that defines the world can be given in world coordinates");
    placed += pose.placed;
    if (!pose.placed) kinds.push_back(PoseKind::kFree);
    else if (world || (input.origin_px && input.world_points.empty())) kinds.push_back(PoseKind::kFixed);
    else kinds.push_back(PoseKind::kInPlane);
  }
  if (placed > 1) throw InputError(source, "", "has " + std::to_string(placed) + " placed poses", "mark one pose as the one in the athlete's plane");
  const bool world_placed = input.world_points.size() >= 4;
  for (size_t i = 0; i < kinds.size(); ++i)
    if (kinds[i] == PoseKind::kInPlane && !world_placed)
      throw UsageError("the world origin is unknown: give --origin U,V (the take-off edge's pixel) or --frame-position X,Y, "
                       "or at least 4 control points in world coordinates");
  if (placed == 0 && !world_placed)
    throw InputError(source, "", "has no placed pose and " + std::to_string(input.world_points.size()) +
                                     " world points: nothing places the world",
                     "mark the pose standing at the take-off edge as placed, or give at least 4 points in world coordinates");
  for (const auto& line : input.lines)
    if (line.pixels.size() < 3)
      throw InputError(line.source.empty() ? source : line.source, "line '" + line.label + "'",
                       "has " + std::to_string(line.pixels.size()) + " pixels; a line needs at least 3 along it",
                       "give at least 3 points spread along each straight line");
  return kinds;
}

Eigen::Matrix3d Rotation(const double* angle_axis) {
  Eigen::Matrix3d r;
  ceres::AngleAxisToRotationMatrix(angle_axis, r.data());  // column-major, as Eigen stores it
  return r;
}

void SetRotation(const Eigen::Matrix3d& r, double* angle_axis) { ceres::RotationMatrixToAngleAxis(r.data(), angle_axis); }

Eigen::Vector3d Translation(const double* block) { return {block[3], block[4], block[5]}; }

CameraModel CameraOf(const State& s, int width, int height) {
  CameraModel camera;
  camera.fx = camera.fy = s.focal[0];
  camera.cx = s.centre[0];
  camera.cy = s.centre[1];
  camera.k1 = s.k[0];
  camera.k2 = s.k[1];
  camera.R = Rotation(s.camera);
  camera.t = Translation(s.camera);
  camera.width = width;
  camera.height = height;
  return camera;
}

std::vector<Eigen::Vector2d> Positions(const std::vector<ControlPoint>& points) {
  std::vector<Eigen::Vector2d> out;
  for (const auto& p : points) out.push_back(p.position);
  return out;
}

std::vector<Eigen::Vector2d> Pixels(const std::vector<ControlPoint>& points) {
  std::vector<Eigen::Vector2d> out;
  for (const auto& p : points) out.push_back(p.pixel);
  return out;
}

// 1 / f^2 from the homographies by Zhang's orthogonality constraints with the principal point at
// the image centre and square pixels; NaN when the views do not determine it (all parallel).
double ZhangFocal(const std::vector<Eigen::Matrix3d>& homographies, int width, int height) {
  Eigen::Matrix3d shift;
  shift << 1, 0, -(width - 1) / 2.0, 0, 1, -(height - 1) / 2.0, 0, 0, 1;
  double ab = 0, aa = 0;
  for (const auto& hw : homographies) {
    const Eigen::Matrix3d h = shift * hw;
    const double n = h.col(0).head<2>().norm();
    const Eigen::Vector3d h1 = h.col(0) / n, h2 = h.col(1) / n;
    const double a1 = h1.x() * h2.x() + h1.y() * h2.y(), b1 = h1.z() * h2.z();
    const double a2 = h1.head<2>().squaredNorm() - h2.head<2>().squaredNorm(), b2 = h1.z() * h1.z() - h2.z() * h2.z();
    ab += a1 * b1 + a2 * b2;
    aa += a1 * a1 + a2 * a2;
  }
  const double inverse_f2 = aa > 0 ? -ab / aa : NAN;
  return inverse_f2 > 0 ? 1 / std::sqrt(inverse_f2) : NAN;
}

// The plane (m) -> pixel homography that fixes the camera: the fixed placed pose's corners, else
// the world points.
Eigen::Matrix3d ReferenceHomography(const FieldFitInput& input, const std::vector<PoseKind>& kinds, const std::string& source) {
  for (size_t i = 0; i < kinds.size(); ++i)
    if (kinds[i] == PoseKind::kFixed) return NormalisedDlt(Positions(input.poses[i].corners), Pixels(input.poses[i].corners), source);
  return NormalisedDlt(Positions(input.world_points), Pixels(input.world_points), source);
}

// The in-plane placement (angle-axis about Z, translation in Z = 0) of a placed pose's frame
// points from the world homography: a 2-D rigid fit of their mapped pixels.
Block6 InPlanePose(const std::vector<ControlPoint>& corners, const Eigen::Matrix3d& world_to_pixel) {
  const Eigen::Matrix3d inverse = world_to_pixel.inverse();
  Eigen::Vector2d mean_frame = Eigen::Vector2d::Zero(), mean_world = Eigen::Vector2d::Zero();
  std::vector<Eigen::Vector2d> world;
  for (const auto& c : corners) {
    const Eigen::Vector3d q = inverse * Eigen::Vector3d(c.pixel.x(), c.pixel.y(), 1);
    world.push_back(q.head<2>() / q.z());
    mean_frame += c.position;
    mean_world += world.back();
  }
  mean_frame /= corners.size();
  mean_world /= corners.size();
  double s = 0, c = 0;
  for (size_t i = 0; i < corners.size(); ++i) {
    const Eigen::Vector2d a = corners[i].position - mean_frame, b = world[i] - mean_world;
    c += a.dot(b);
    s += a.x() * b.y() - a.y() * b.x();
  }
  const double angle = std::atan2(s, c);
  const Eigen::Vector2d t = mean_world - Eigen::Rotation2Dd(angle) * mean_frame;
  return {0, 0, angle, t.x(), t.y(), 0};
}

// Total-least-squares line (theta, rho) through points.
Block2 FitLine(const std::vector<Eigen::Vector2d>& points) {
  Eigen::Vector2d mean = Eigen::Vector2d::Zero();
  for (const auto& p : points) mean += p;
  mean /= points.size();
  Eigen::Matrix2d scatter = Eigen::Matrix2d::Zero();
  for (const auto& p : points) scatter += (p - mean) * (p - mean).transpose();
  Eigen::SelfAdjointEigenSolver<Eigen::Matrix2d> solver(scatter);
  const Eigen::Vector2d normal = solver.eigenvectors().col(0);
  return {std::atan2(normal.y(), normal.x()), normal.dot(mean)};
}

// RMS distance (same units as the points) of points from their best line.
double Straightness(const std::vector<Eigen::Vector2d>& points) {
  const Block2 line = FitLine(points);
  double sum = 0;
  for (const auto& p : points) {
    const double d = std::cos(line[0]) * p.x() + std::sin(line[0]) * p.y() - line[1];
    sum += d * d;
  }
  return std::sqrt(sum / points.size());
}

// The starting state: the camera from the reference homography with focal length `focal`,
// each free pose from its own homography, the lines through their pixels.
State Initialise(const FieldFitInput& input, const std::vector<PoseKind>& kinds, double focal, const std::string& source) {
  State s;
  s.focal[0] = focal;
  s.centre[0] = (input.width - 1) / 2.0;
  s.centre[1] = (input.height - 1) / 2.0;
  CameraModel intrinsics;
  intrinsics.fx = intrinsics.fy = focal;
  intrinsics.cx = s.centre[0];
  intrinsics.cy = s.centre[1];
  const CameraModel camera = PoseFromHomography(intrinsics, ReferenceHomography(input, kinds, source));
  SetRotation(camera.R, s.camera);
  for (int i = 0; i < 3; ++i) s.camera[3 + i] = camera.t(i);
  s.poses.resize(input.poses.size(), Block6{0, 0, 0, 0, 0, 0});
  for (size_t i = 0; i < kinds.size(); ++i) {
    const auto& corners = input.poses[i].corners;
    if (kinds[i] == PoseKind::kInPlane)
      s.poses[i] = InPlanePose(corners, NormalisedDlt(Positions(input.world_points), Pixels(input.world_points), source));
    if (kinds[i] != PoseKind::kFree) continue;
    const CameraModel view = PoseFromHomography(intrinsics, NormalisedDlt(Positions(corners), Pixels(corners), source));
    const Eigen::Matrix3d r = camera.R.transpose() * view.R;
    const Eigen::Vector3d t = camera.R.transpose() * (view.t - camera.t);
    SetRotation(r, s.poses[i].data());
    for (int j = 0; j < 3; ++j) s.poses[i][3 + j] = t(j);
  }
  for (const auto& line : input.lines) {
    std::vector<Eigen::Vector2d> normalised;
    for (const auto& p : line.pixels) normalised.push_back((p - Eigen::Vector2d(s.centre[0], s.centre[1])) / focal);
    s.lines.push_back(FitLine(normalised));
  }
  return s;
}


// Tangent size of each free parameter block (Ceres' jacobians are in tangent coordinates: a
// block with held coordinates has only its free ones), for the information split.
using FreeMap = std::map<const double*, int>;

Solved Solve(const FieldFitInput& input, const std::vector<PoseKind>& kinds, const Model& model, const State& start,
             const FieldFitOptions& options, int max_iterations = 100) {
  Solved r;
  r.state = std::make_unique<State>(start);
  r.model = model;
  r.problem = std::make_unique<ceres::Problem>();
  State& s = *r.state;
  ceres::Problem& problem = *r.problem;
  if (model.distortion < 2) s.k[1] = 0;
  if (model.distortion < 1) s.k[0] = model.held_k1;
  auto add_points = [&](Source source, const std::vector<ControlPoint>& points, double* pose) {
    for (const auto& p : points) {
      auto* cost = new ceres::AutoDiffCostFunction<CornerResidual, 2, 1, 2, 2, 6, 6>(new CornerResidual{p.position, p.pixel});
      source.blocks.push_back(problem.AddResidualBlock(cost, new ceres::HuberLoss(options.robust_px), s.focal, s.centre, s.k, s.camera, pose));
      source.parameters.push_back({s.focal, s.centre, s.k, s.camera, pose});
      source.residual_size += 2;
    }
    r.sources.push_back(source);
  };
  for (size_t i = 0; i < input.poses.size(); ++i) {
    const std::string name = "tags " + PoseName(input, i);
    add_points(Source{name, name, {}, {}, 0}, input.poses[i].corners, s.poses[i].data());
    if (kinds[i] == PoseKind::kFixed) problem.SetParameterBlockConstant(s.poses[i].data());
    if (kinds[i] == PoseKind::kInPlane) problem.SetManifold(s.poses[i].data(), new ceres::SubsetManifold(6, {0, 1, 5}));
  }
  if (!input.world_points.empty()) {
    add_points(Source{"points", "points", {}, {}, 0}, input.world_points, s.identity.data());
    problem.SetParameterBlockConstant(s.identity.data());
  }
  for (size_t j = 0; j < input.lines.size(); ++j) {
    Source source{"line '" + input.lines[j].label + "'", "lines", {}, {}, 0};
    for (const auto& pixel : input.lines[j].pixels) {
      auto* cost = new ceres::AutoDiffCostFunction<LineResidual, 1, 1, 2, 2, 2>(new LineResidual{pixel});
      source.blocks.push_back(problem.AddResidualBlock(cost, new ceres::HuberLoss(options.robust_px), s.focal, s.centre, s.k, s.lines[j].data()));
      source.parameters.push_back({s.focal, s.centre, s.k, s.lines[j].data()});
      source.residual_size += 1;
    }
    r.sources.push_back(source);
  }
  if (!model.focal) problem.SetParameterBlockConstant(s.focal);
  if (!model.centre) problem.SetParameterBlockConstant(s.centre);
  if (model.distortion == 0) problem.SetParameterBlockConstant(s.k);
  if (model.distortion == 1) problem.SetManifold(s.k, new ceres::SubsetManifold(2, {1}));
  ceres::Solver::Options solver_options;
  solver_options.linear_solver_type = ceres::DENSE_QR;
  solver_options.max_num_iterations = max_iterations;
  solver_options.function_tolerance = 1e-12;
  solver_options.parameter_tolerance = 1e-12;
  solver_options.gradient_tolerance = 1e-14;
  solver_options.num_threads = 1;
  ceres::Solve(solver_options, &problem, &r.summary);
  for (const auto& source : r.sources) {
    for (const auto id : source.blocks) {
      double cost = 0, residual[2] = {0, 0};
      problem.EvaluateResidualBlock(id, false, &cost, residual, nullptr);
      r.sum_squares += 2 * cost;
    }
    r.residuals += source.residual_size;
  }
  std::vector<double*> blocks;
  problem.GetParameterBlocks(&blocks);
  for (double* block : blocks)
    if (!problem.IsParameterBlockConstant(block)) r.parameters += problem.ParameterBlockTangentSize(block);
  return r;
}

// The free parameter blocks of a solved problem and their tangent sizes.
FreeMap FreeCoordinates(const Solved& r) {
  FreeMap free;
  std::vector<double*> blocks;
  r.problem->GetParameterBlocks(&blocks);
  for (double* block : blocks)
    if (!r.problem->IsParameterBlockConstant(block)) free[block] = r.problem->ParameterBlockTangentSize(block);
  return free;
}

// True when the fit's information matrix is too near singular for ceres::Covariance (which
// would print its own complaint on stderr and fail): the fit then reports the standard errors
// as not determined itself.
bool NearRankDeficient(const Solved& r);

// Covariance (ambient coordinates, zero where held constant) of [f, cx, cy, k1, k2, camera (6)],
// scaled by the residual variance; false when the problem does not determine them.
bool CameraCovariance(const Solved& r, Eigen::Matrix<double, 11, 11>* covariance) {
  if (r.dof() <= 0 || NearRankDeficient(r)) return false;
  ceres::Covariance::Options options;
  options.algorithm_type = ceres::DENSE_SVD;
  options.null_space_rank = 0;
  ceres::Covariance engine(options);
  State& s = *r.state;
  const std::vector<const double*> blocks = {s.focal, s.centre, s.k, s.camera};
  std::vector<std::pair<const double*, const double*>> pairs;
  for (size_t i = 0; i < blocks.size(); ++i)
    for (size_t j = i; j < blocks.size(); ++j) pairs.emplace_back(blocks[i], blocks[j]);
  if (!engine.Compute(pairs, r.problem.get())) return false;
  Eigen::Matrix<double, 11, 11, Eigen::RowMajor> values;
  if (!engine.GetCovarianceMatrix(blocks, values.data())) return false;
  *covariance = values * (r.sigma() * r.sigma());
  return covariance->allFinite();
}

// Each source group's share of the information on parameter columns: the drop of the
// parameter's variance when the group is left out, normalised over the groups.
struct InformationMatrix {
  Eigen::MatrixXd total;
  std::map<std::string, Eigen::MatrixXd> by_group;
  std::map<const double*, int> offset;  // column of each free block's first free coordinate
};

InformationMatrix Information(const Solved& r, const FreeMap& free) {
  InformationMatrix info;
  int columns = 0;
  for (const auto& [block, size] : free) info.offset[block] = columns, columns += size;
  info.total = Eigen::MatrixXd::Zero(columns, columns);
  for (const auto& source : r.sources) {
    Eigen::MatrixXd& group = info.by_group.try_emplace(source.group, Eigen::MatrixXd::Zero(columns, columns)).first->second;
    for (size_t b = 0; b < source.blocks.size(); ++b) {
      const auto& parameters = source.parameters[b];
      const int rows = source.residual_size / static_cast<int>(source.blocks.size());
      std::vector<std::vector<double>> storage(parameters.size());
      std::vector<double*> jacobians(parameters.size(), nullptr);
      for (size_t p = 0; p < parameters.size(); ++p)
        if (free.count(parameters[p])) storage[p].resize(rows * free.at(parameters[p])), jacobians[p] = storage[p].data();
      double cost = 0, residual[2];
      r.problem->EvaluateResidualBlock(source.blocks[b], true, &cost, residual, jacobians.data());
      Eigen::MatrixXd j = Eigen::MatrixXd::Zero(rows, columns);
      for (size_t p = 0; p < parameters.size(); ++p) {
        if (!jacobians[p]) continue;
        const int size = free.at(parameters[p]);
        for (int c = 0; c < size; ++c)
          for (int row = 0; row < rows; ++row) j(row, info.offset[parameters[p]] + c) = storage[p][row * size + c];
      }
      group += j.transpose() * j;
    }
    info.total += group;
  }
  return info;
}

bool NearRankDeficient(const Solved& r) {
  const Eigen::MatrixXd total = Information(r, FreeCoordinates(r)).total;
  if (total.rows() == 0) return false;
  const Eigen::VectorXd eigen = Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd>(total, Eigen::EigenvaluesOnly).eigenvalues();
  // ceres::Covariance's default min_reciprocal_condition_number is 1e-14; a margin of 10.
  return !(eigen.minCoeff() > 1e-13 * eigen.maxCoeff());
}

double MarginalInformation(const Eigen::MatrixXd& information, const Eigen::VectorXd& ridge, int column) {
  Eigen::MatrixXd m = information;
  m.diagonal() += ridge;
  const Eigen::VectorXd e = Eigen::VectorXd::Unit(m.rows(), column);
  const double variance = m.ldlt().solve(e)(column);
  return variance > 0 ? 1 / variance : 0;
}

std::vector<std::pair<std::string, double>> Shares(const InformationMatrix& info, int column) {
  Eigen::VectorXd ridge = info.total.diagonal().cwiseAbs() * 1e-9;
  for (int i = 0; i < ridge.size(); ++i) ridge(i) = std::max(ridge(i), 1e-300);
  const double all = MarginalInformation(info.total, ridge, column);
  std::vector<std::pair<std::string, double>> shares;
  double sum = 0;
  for (const auto& [group, matrix] : info.by_group) {
    const double gain = std::max(0.0, all - MarginalInformation(info.total - matrix, ridge, column));
    shares.emplace_back(group, gain);
    sum += gain;
  }
  // Every source redundant (each alone determines it): split by the diagonal information.
  if (!(sum > 0)) {
    sum = 0;
    for (auto& [group, share] : shares) sum += share = info.by_group.at(group)(column, column);
  }
  for (auto& [group, share] : shares) share = sum > 0 ? share / sum : 0;
  std::sort(shares.begin(), shares.end(), [](const auto& a, const auto& b) { return a.second > b.second; });
  return shares;
}


// The model the data support, with the evidence. `requested` kAuto tests k1, k2 and the centre
// by nested F-tests; f was decided before (start.focal, model.focal).
struct Selection {
  Solved fit;
  Json evidence = Json::object();
  std::string k1_note, k2_note, centre_note;
  // k1 not significant: the smallest |k1| the F-test would have found in 95 % of fits, for the
  // bound on the undetermined distortion's error.
  double k1_limit = 0;
};

Json FitSummary(const Solved& r) {
  return {{"rms_px", r.residuals > 0 ? std::sqrt(r.sum_squares / r.residuals) : 0.0}, {"sum_squares_px2", r.sum_squares},
          {"dof", r.dof()}};
}

// Adds `extra` parameters (k1, k2 or the centre) when the F-test of the richer fit says so.
bool Significant(const Solved& reduced, const Solved& full, int extra, Json& evidence, const std::string& name,
                 std::string& note) {
  double f = NAN;
  const double p = NestedFTestP(reduced.sum_squares, full.sum_squares, extra, full.dof(), &f);
  evidence[name] = {{"f", std::isfinite(f) ? Json(f) : Json()}, {"p", std::isfinite(p) ? Json(p) : Json()},
                    {"with", FitSummary(full)}, {"without", FitSummary(reduced)}};
  const bool keep = p < kDistortionAlpha;
  note = std::isfinite(p) ? StringPrintf("F-test p = %.2g (%s at p < %g)", p, keep ? "significant" : "not significant", kDistortionAlpha)
                          : "no residual degrees of freedom to test it";
  return keep;
}

// The smallest |k1| the F-test finds in 95 % of fits (the minimum detectable effect: the test's
// critical value plus 1.645 standard errors): a larger k1 would have been found.
double DetectionLimit(const Solved& k1_fit, int coordinate) {
  if (k1_fit.dof() <= 0) return 0;
  const FreeMap free = FreeCoordinates(k1_fit);
  if (!free.count(k1_fit.state->k)) return 0;
  const InformationMatrix info = Information(k1_fit, free);
  Eigen::VectorXd ridge = info.total.diagonal().cwiseAbs() * 1e-12;
  for (int i = 0; i < ridge.size(); ++i) ridge(i) = std::max(ridge(i), 1e-300);
  const double information = MarginalInformation(info.total, ridge, info.offset.at(k1_fit.state->k) + coordinate);
  const double critical = boost::math::quantile(boost::math::complement(boost::math::fisher_f(1, k1_fit.dof()), kDistortionAlpha));
  return information > 0 ? (std::sqrt(critical) + 1.645) * k1_fit.sigma() / std::sqrt(information) : 0;
}

Selection SelectModel(const FieldFitInput& input, const std::vector<PoseKind>& kinds, const FieldFitOptions& options,
                      Model model, const State& start) {
  Selection out;
  const DistortionModel requested = options.distortion;
  if (requested != DistortionModel::kAuto) {
    model.distortion = requested == DistortionModel::kNone ? 0 : requested == DistortionModel::kK1 ? 1 : 2;
    out.k1_note = out.k2_note = "--distortion " + std::string(DistortionModelName(requested));
  } else {
    model.distortion = 0;
  }
  model.centre = false;
  out.fit = Solve(input, kinds, model, start, options);
  if (requested == DistortionModel::kAuto) {
    model.distortion = 1;
    Solved k1 = Solve(input, kinds, model, *out.fit.state, options);
    if (Significant(out.fit, k1, 1, out.evidence, "k1", out.k1_note)) {
      out.fit = std::move(k1);
      model.distortion = 2;
      Solved k2 = Solve(input, kinds, model, *out.fit.state, options);
      if (out.fit.dof() >= 3 && Significant(out.fit, k2, 1, out.evidence, "k2", out.k2_note)) out.fit = std::move(k2);
      else if (out.fit.dof() < 3) out.k2_note = "too few residuals left to test it";
    } else {
      out.k2_note = "not tested (k1 not significant)";
      out.k1_limit = DetectionLimit(k1, 0);
    }
  }
  model = out.fit.model;
  if (options.centre == CentreMode::kFree || (options.centre == CentreMode::kAuto && model.distortion > 0)) {
    model.centre = true;
    Solved centred = Solve(input, kinds, model, *out.fit.state, options);
    if (options.centre == CentreMode::kFree) {
      out.fit = std::move(centred);
      out.centre_note = "--centre free";
    } else if (Significant(out.fit, centred, 2, out.evidence, "centre", out.centre_note)) {
      out.fit = std::move(centred);
    }
  } else {
    out.centre_note = options.centre == CentreMode::kFixed ? "fixed at the image centre (requested)"
                                                           : "fixed at the image centre (no distortion fitted)";
  }
  return out;
}

// Moves the fit's world (the placed pose's frame system) to the world the origin pixel and the
// frame's tilt define: world = [half turn when the jump goes left] R(rotation) frame + T with the
// origin pixel's point at 0.
void PlaceByOrigin(const FieldFitInput& input, const std::vector<PoseKind>& kinds, State& s) {
  size_t placed = kinds.size();
  for (size_t i = 0; i < kinds.size(); ++i)
    if (kinds[i] == PoseKind::kFixed && input.poses[i].corners.front().system == PointSystem::kFrame) placed = i;
  if (placed == kinds.size() || !input.origin_px) return;
  const CameraModel camera = CameraOf(s, input.width, input.height);
  const Eigen::Vector3d origin = camera.BackProjectToPlane(*input.origin_px, 0);
  const double angle = input.rotation_deg * M_PI / 180;
  const Eigen::Matrix3d turn = input.jump_left ? Eigen::Matrix3d(Eigen::Vector3d(-1, 1, -1).asDiagonal()) : Eigen::Matrix3d::Identity();
  const Eigen::Matrix3d rz = turn * Eigen::AngleAxisd(angle, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  const Eigen::Vector3d t = -rz * Eigen::Vector3d(origin.x(), origin.y(), 0);
  const Eigen::Matrix3d rc = camera.R * rz.transpose();
  SetRotation(rc, s.camera);
  const Eigen::Vector3d tc = camera.t - rc * t;
  for (int i = 0; i < 3; ++i) s.camera[3 + i] = tc(i);
  for (size_t i = 0; i < kinds.size(); ++i) {
    const Eigen::Matrix3d r = rz * Rotation(s.poses[i].data());
    const Eigen::Vector3d p = rz * Translation(s.poses[i].data()) + t;
    SetRotation(r, s.poses[i].data());
    for (int j = 0; j < 3; ++j) s.poses[i][3 + j] = p(j);
  }
}


// The focal length's relative standard error in a fit with f free (infinite when not determined),
// from the information matrix (a rank-deficient one, poses parallel to the image, gives a huge
// variance through the ridge).
double FocalRelativeSigma(const Solved& r) {
  if (r.dof() <= 0) return INFINITY;
  const FreeMap free = FreeCoordinates(r);
  if (!free.count(r.state->focal)) return INFINITY;
  const InformationMatrix info = Information(r, free);
  Eigen::VectorXd ridge = info.total.diagonal().cwiseAbs() * 1e-12;
  for (int i = 0; i < ridge.size(); ++i) ridge(i) = std::max(ridge(i), 1e-300);
  const double information = MarginalInformation(info.total, ridge, info.offset.at(r.state->focal));
  return information > 0 ? r.sigma() / std::sqrt(information) / r.state->focal[0] : INFINITY;
}

// Warnings for inputs that do not show what they are meant to.
void DegenerateInputWarnings(const FieldFitInput& input, double focal, std::vector<std::string>& warnings) {
  if (input.poses.size() == 1 && input.lines.empty() && input.world_points.empty())
    warnings.push_back("one pose of the frame only: the focal length and the lens distortion are judged from its corners alone "
                       "(the single-image calibration); carry the frame to three or more places along the in-run and past the edge, "
                       "or add straight lines (--lines) or control points (--points)");
  if (input.poses.size() >= 2) {
    std::vector<Eigen::Vector2d> centres;
    double size = 0;
    for (const auto& pose : input.poses) {
      Eigen::Vector2d mean = Eigen::Vector2d::Zero(), low = pose.corners.front().pixel, high = low;
      for (const auto& c : pose.corners) mean += c.pixel, low = low.cwiseMin(c.pixel), high = high.cwiseMax(c.pixel);
      centres.push_back(mean / pose.corners.size());
      size += (high - low).norm() / input.poses.size();
    }
    double spread = 0;
    for (const auto& a : centres)
      for (const auto& b : centres) spread = std::max(spread, (a - b).norm());
    if (spread < size)
      warnings.push_back(StringPrintf("the %zu poses all stand at one place (their centres within %.0f px, the frame is %.0f px across): "
                                      "they do not show the distortion across the field; carry the frame to three or more places "
                                      "along the in-run and past the edge",
                                      input.poses.size(), spread, size));
  }
  const Eigen::Vector2d centre((input.width - 1) / 2.0, (input.height - 1) / 2.0);
  for (const auto& line : input.lines) {
    // The line's pixels moved onto their best straight line, then undistorted by a probe k1:
    // how far that bends them is what the line can show.
    std::vector<Eigen::Vector2d> normalised, bent;
    for (const auto& p : line.pixels) normalised.push_back((p - centre) / focal);
    const Block2 best = FitLine(normalised);
    const Eigen::Vector2d n(std::cos(best[0]), std::sin(best[0]));
    for (const auto& p : normalised) {
      const Eigen::Vector2d on = p - n * (n.dot(p) - best[1]);
      bent.push_back(on / (1 + kLineProbeK1 * on.squaredNorm()));
    }
    const double bend = Straightness(bent) * focal;
    if (bend < kMinLineBendPx)
      warnings.push_back(StringPrintf("line '%s' (%s) does not show the distortion (it runs through the image centre or is too short: "
                                      "k1 = %.2f would bend it by %.3f px RMS); it does not determine k1",
                                      line.label.c_str(), line.source.c_str(), kLineProbeK1, bend));
  }
}

std::vector<SourceResidual> Residuals(const Solved& r) {
  std::vector<SourceResidual> out;
  for (const auto& source : r.sources) {
    SourceResidual s;
    s.source = source.name;
    double sum = 0;
    for (const auto id : source.blocks) {
      double cost = 0, residual[2] = {0, 0};
      r.problem->EvaluateResidualBlock(id, false, &cost, residual, nullptr);
      const double e = std::sqrt(2 * cost);
      sum += e * e;
      s.max_px = std::max(s.max_px, e);
      ++s.count;
    }
    s.rms_px = s.count > 0 ? std::sqrt(sum / s.count) : 0;
    out.push_back(s);
  }
  return out;
}

std::vector<PoseEstimate> Poses(const FieldFitInput& input, const State& s, const std::vector<SourceResidual>& residuals, double side) {
  std::vector<PoseEstimate> out;
  for (size_t i = 0; i < input.poses.size(); ++i) {
    const FramePose& pose = input.poses[i];
    Eigen::Vector2d mean = Eigen::Vector2d::Zero();
    for (const auto& c : pose.corners) mean += c.position;
    mean /= pose.corners.size();
    const Eigen::Matrix3d r = Rotation(s.poses[i].data());
    const Eigen::Vector3d centre = r * Eigen::Vector3d(mean.x(), mean.y(), 0) + Translation(s.poses[i].data());
    PoseEstimate e;
    e.label = PoseName(input, i);
    e.dx = centre.x();
    e.dy = centre.y();
    e.dz = side * centre.z();
    e.tilt_deg = std::acos(std::min(1.0, std::abs(r(2, 2)))) * 180 / M_PI;
    e.rotation_deg = std::atan2(r(1, 0), r(0, 0)) * 180 / M_PI;
    e.rms_px = residuals[i].rms_px;
    e.corners = static_cast<int>(pose.corners.size());
    e.first_frame = pose.first_frame;
    e.last_frame = pose.last_frame;
    out.push_back(e);
  }
  return out;
}

// The plane mapping equal to the camera on Z = 0: H = K [r1 r2 t], the radial terms in pixel
// units (PixelDistortion's scale = image width).
PlaneCalibration PlaneMapping(const CameraModel& camera) {
  Eigen::Matrix3d k;
  k << camera.fx, 0, camera.cx, 0, camera.fx, camera.cy, 0, 0, 1;
  Eigen::Matrix3d rt;
  rt << camera.R.col(0), camera.R.col(1), camera.t;
  Eigen::Matrix3d h = k * rt;
  h /= h(2, 2);
  PixelDistortion distortion;
  distortion.scale = camera.width;
  distortion.centre = {camera.cx, camera.cy};
  const double ratio2 = std::pow(camera.width / camera.fx, 2);
  distortion.k1 = camera.k1 * ratio2;
  distortion.k2 = camera.k2 * ratio2 * ratio2;
  return PlaneCalibration(h, distortion, camera.width, camera.height);
}

Eigen::Matrix<double, 11, 1> ParametersOf(const CameraModel& camera) {
  Eigen::Matrix<double, 11, 1> p;
  double aa[3];
  SetRotation(camera.R, aa);
  p << camera.fx, camera.cx, camera.cy, camera.k1, camera.k2, aa[0], aa[1], aa[2], camera.t.x(), camera.t.y(), camera.t.z();
  return p;
}

CameraModel CameraFromParameters(const Eigen::Matrix<double, 11, 1>& p, int width, int height) {
  CameraModel camera;
  camera.fx = camera.fy = p(0);
  camera.cx = p(1);
  camera.cy = p(2);
  camera.k1 = p(3);
  camera.k2 = p(4);
  const double aa[3] = {p(5), p(6), p(7)};
  camera.R = Rotation(aa);
  camera.t = p.tail<3>();
  camera.width = width;
  camera.height = height;
  return camera;
}

// Jacobian of a function of the camera parameters (R values) by central differences, steps a
// thousandth of each parameter's standard error (0 for fixed ones).
template <int R, typename F>
Eigen::Matrix<double, R, 11> NumericJacobian(const Eigen::Matrix<double, 11, 1>& p, const Eigen::Matrix<double, 11, 11>& covariance,
                                            F function) {
  Eigen::Matrix<double, R, 11> j = Eigen::Matrix<double, R, 11>::Zero();
  for (int i = 0; i < 11; ++i) {
    const double step = 1e-3 * std::sqrt(std::max(0.0, covariance(i, i)));
    if (!(step > 0)) continue;
    Eigen::Matrix<double, 11, 1> plus = p, minus = p;
    plus(i) += step;
    minus(i) -= step;
    j.col(i) = (function(plus) - function(minus)) / (2 * step);
  }
  return j;
}

// 1-sigma of a scalar function of the camera parameters.
template <typename F>
double PropagatedSigma(const Eigen::Matrix<double, 11, 1>& p, const Eigen::Matrix<double, 11, 11>& covariance, F function) {
  const auto j = NumericJacobian<1>(p, covariance, [&](const Eigen::Matrix<double, 11, 1>& q) { return Eigen::Matrix<double, 1, 1>(function(q)); });
  return std::sqrt(std::max(0.0, (j * covariance * j.transpose())(0, 0)));
}

}  // namespace
}  // namespace skjump

namespace skjump {

void FieldFitOptions::Check() const {
  if (!(robust_px > 0)) throw UsageError("the robust scale must be a positive number of pixels");
  if (!std::isfinite(plane_offset)) throw UsageError("--plane-offset must be a finite number of metres");
  if (camera_distance && !(*camera_distance > std::abs(plane_offset) && std::isfinite(*camera_distance)))
    throw UsageError("--camera-distance must be a finite distance (m) beyond the plane offset");
}

namespace {

ParameterEstimate Estimate(const std::string& name, double value, double sigma, bool determined, const std::string& note,
                           const InformationMatrix& info, const double* block, int coordinate, const FreeMap& free) {
  ParameterEstimate e{name, value, determined ? sigma : NAN, determined, note, {}};
  const auto it = free.find(block);
  if (determined && it != free.end() && coordinate < it->second) e.share = Shares(info, info.offset.at(block) + coordinate);
  return e;
}

std::vector<ParameterEstimate> ParameterTable(const Solved& fit, const Selection& selection, const FieldFit& out,
                                              const FreeMap& free, double assumed_distance) {
  const InformationMatrix info = Information(fit, free);
  const State& s = *fit.state;
  const auto& c = out.camera_covariance;
  auto sd = [&](int i) { return std::sqrt(std::max(0.0, c(i, i))); };
  const bool k1 = fit.model.distortion >= 1, k2 = fit.model.distortion >= 2;
  std::vector<ParameterEstimate> table;
  table.push_back(Estimate("f_px", s.focal[0], sd(0), out.focal_determined,
                           out.focal_determined ? "determined by the tilted poses"
                                                : StringPrintf("not determined by the poses: fixed for a camera %.1f m from the plane", assumed_distance),
                           info, s.focal, 0, free));
  const std::string centre_note = selection.centre_note.empty() ? "fitted" : selection.centre_note;
  table.push_back(Estimate("cx_px", s.centre[0], sd(1), out.centre_fitted, centre_note, info, s.centre, 0, free));
  table.push_back(Estimate("cy_px", s.centre[1], sd(2), out.centre_fitted, centre_note, info, s.centre, 1, free));
  table.push_back(Estimate("k1", s.k[0], sd(3), k1, k1 ? selection.k1_note : "not determined (" + selection.k1_note + "): fixed at 0",
                           info, s.k, 0, free));
  table.push_back(Estimate("k2", s.k[1], sd(4), k2, k2 ? selection.k2_note : "not determined (" + selection.k2_note + "): fixed at 0",
                           info, s.k, 1, free));
  const auto distance = [&](const Eigen::Matrix<double, 11, 1>& p) {
    return std::abs(CameraFromParameters(p, out.camera.width, out.camera.height).Centre().z());
  };
  ParameterEstimate d{"camera_distance_m", distance(out.camera_parameters), NAN, out.focal_determined,
                      out.focal_determined ? "from f and the placed pose" : "assumed (--camera-distance, default 10 m)", {}};
  if (out.focal_determined && out.has_covariance) {
    d.sigma = PropagatedSigma(out.camera_parameters, out.camera_covariance, distance);
    d.share = table.front().share;
  }
  table.push_back(d);
  return table;
}

}  // namespace

FieldFit FitField(const FieldFitInput& input, const FieldFitOptions& options, const std::string& source) {
  options.Check();
  if (input.width <= 0 || input.height <= 0) throw UsageError("the image size is unknown");
  const std::vector<PoseKind> kinds = PoseKinds(input, source);
  FieldFit out;
  // f: from Zhang's constraints when the poses are tilted, else from the assumed distance; it
  // counts as determined only when a fit with it free gives a small standard error.
  const double distance = options.camera_distance.value_or(kDefaultCameraDistance);
  const Eigen::Matrix3d reference = ReferenceHomography(input, kinds, source);
  const double f_assumed = CameraAtDistance(reference, input.width, input.height, distance).fx;
  std::vector<Eigen::Matrix3d> homographies;
  for (const auto& pose : input.poses) homographies.push_back(NormalisedDlt(Positions(pose.corners), Pixels(pose.corners), source));
  const double f_zhang = ZhangFocal(homographies, input.width, input.height);
  // Determinability is judged at the assumed focal length (a fit with f free drifts where it is
  // not determined, and its covariance there means nothing), then again after fitting it.
  Model probe_model;
  probe_model.focal = false;
  probe_model.distortion = options.distortion == DistortionModel::kNone ? 0 : 1;
  const Solved fixed = Solve(input, kinds, probe_model, Initialise(input, kinds, f_assumed, source), options);
  probe_model.focal = true;
  double focal_sigma = FocalRelativeSigma(Solve(input, kinds, probe_model, *fixed.state, options, 0));
  std::optional<Solved> probe;
  if (focal_sigma < kMaxFocalRelativeSigma) {
    probe = Solve(input, kinds, probe_model, *fixed.state, options);
    focal_sigma = std::max(focal_sigma, FocalRelativeSigma(*probe));
  }
  out.focal_determined = focal_sigma < kMaxFocalRelativeSigma;
  Model model;
  model.focal = out.focal_determined;
  State start = out.focal_determined ? *probe->state : *fixed.state;
  Selection selection = SelectModel(input, kinds, options, model, start);
  selection.evidence["focal"] = {{"relative_sigma", std::isfinite(focal_sigma) ? Json(focal_sigma) : Json()},
                                 {"limit", kMaxFocalRelativeSigma}, {"zhang_px", std::isfinite(f_zhang) ? Json(f_zhang) : Json()},
                                 {"assumed_px", f_assumed}, {"assumed_distance_m", distance}};
  // The world of the origin pixel, then the final fit there.
  State placed = *selection.fit.state;
  PlaceByOrigin(input, kinds, placed);
  Solved fit = Solve(input, kinds, selection.fit.model, placed, options);
  out.distortion = fit.model.distortion == 0 ? DistortionModel::kNone : fit.model.distortion == 1 ? DistortionModel::kK1 : DistortionModel::kK1K2;
  out.centre_fitted = fit.model.centre;
  out.camera = CameraOf(*fit.state, input.width, input.height);
  out.camera_parameters = ParametersOf(out.camera);
  out.has_covariance = CameraCovariance(fit, &out.camera_covariance);
  out.side = out.camera.Centre().z() >= 0 ? 1 : -1;
  out.calibration = PlaneMapping(out.camera);
  if (out.focal_determined || options.camera_distance) out.calibration.SetCamera(out.camera, out.side * options.plane_offset);
  out.plane_offset = out.side * options.plane_offset;
  // The undetermined k1's bound: the fit with k1 held at +- its detection limit.
  for (const double sign : {1.0, -1.0}) {
    if (!(selection.k1_limit > 0)) break;
    Model held = fit.model;
    held.held_k1 = sign * selection.k1_limit;
    out.bound_cameras.push_back(CameraOf(*Solve(input, kinds, held, *fit.state, options).state, input.width, input.height));
  }
  out.k1_limit = selection.k1_limit;
  out.residuals = Residuals(fit);
  out.poses = Poses(input, *fit.state, out.residuals, out.side);
  for (const auto& pose : fit.state->poses) {
    Eigen::Matrix<double, 3, 4> m;
    m << Rotation(pose.data()), Translation(pose.data());
    out.pose_to_world.push_back(m);
  }
  out.rms_px = fit.residuals > 0 ? std::sqrt(fit.sum_squares / (fit.residuals)) : 0;
  out.sigma_px = fit.sigma();
  out.iterations = static_cast<int>(fit.summary.iterations.size());
  out.evidence = selection.evidence;
  out.parameters = ParameterTable(fit, selection, out, FreeCoordinates(fit), distance);
  if (!out.focal_determined)
    out.warnings.push_back(StringPrintf("the focal length is not determined by the poses (relative standard error %s, the limit %.0f %%): "
                                        "fixed for a camera %.1f m from the plane%s; the poses' offsets from the plane scale with it; "
                                        "tilt the frame in some poses to measure it",
                                        std::isfinite(focal_sigma) ? StringPrintf("%.0f %%", focal_sigma * 100).c_str() : "unbounded",
                                        kMaxFocalRelativeSigma * 100, distance,
                                        options.camera_distance ? " (--camera-distance)" : " (assumed; give --camera-distance)"));
  if (options.plane_offset != 0 && !out.focal_determined && !options.camera_distance)
    out.warnings.push_back("the athlete's plane offset is not mapped: without a determined focal length the camera distance is unknown");
  if (options.distortion == DistortionModel::kAuto && fit.model.distortion == 0)
    out.warnings.push_back("lens distortion not determined (k1 " + selection.k1_note + "): fixed at 0; positions far from the "
                           "calibration's points are extrapolated");
  DegenerateInputWarnings(input, out.camera.fx, out.warnings);
  if (!out.has_covariance && fit.dof() > 0)
    out.warnings.push_back("the data cannot determine every fitted parameter together (the fit's information matrix is singular): "
                           "no standard errors and no error map; add poses at other places, lines or control points");
  if (fit.summary.termination_type != ceres::CONVERGENCE) out.warnings.push_back("the joint fit did not converge; the result may be inaccurate");
  return out;
}

double FieldFit::WorldSigmaAt(const Eigen::Vector2d& pixel) const {
  if (!has_covariance) return NAN;
  auto world = [&](const Eigen::Matrix<double, 11, 1>& p) -> Eigen::Vector2d {
    return CameraFromParameters(p, camera.width, camera.height).BackProjectToPlane(pixel, plane_offset).head<2>();
  };
  const Eigen::Matrix<double, 2, 11> j = NumericJacobian<2>(camera_parameters, camera_covariance, world);
  const Eigen::Matrix2d world_covariance = j * camera_covariance * j.transpose();
  Eigen::SelfAdjointEigenSolver<Eigen::Matrix2d> solver(world_covariance);
  return std::sqrt(std::max(0.0, solver.eigenvalues()(1)));
}

Eigen::Vector2d FieldFit::WorldAtPerturbed(const Eigen::Vector2d& pixel, const Eigen::Matrix<double, 11, 1>& delta) const {
  return CameraFromParameters(camera_parameters + delta, camera.width, camera.height).BackProjectToPlane(pixel, plane_offset).head<2>();
}

double FieldFit::UndeterminedErrorAt(const Eigen::Vector2d& pixel) const {
  double worst = 0;
  const Eigen::Vector2d fitted = camera.BackProjectToPlane(pixel, plane_offset).head<2>();
  for (const auto& bound : bound_cameras) {
    const double d = (bound.BackProjectToPlane(pixel, plane_offset).head<2>() - fitted).norm();
    if (std::isfinite(d)) worst = std::max(worst, d);
  }
  return worst;
}

namespace {

Json NumberOrNull(double value) { return std::isfinite(value) ? Json(value) : Json(nullptr); }

}  // namespace

Json ParameterTableJson(const std::vector<ParameterEstimate>& parameters) {
  Json rows = Json::array();
  for (const auto& p : parameters) {
    Json share = Json::object();
    for (const auto& [source, fraction] : p.share) share[source] = fraction;
    rows.push_back({{"name", p.name}, {"value", p.value}, {"sigma", NumberOrNull(p.sigma)}, {"determined", p.determined},
                    {"note", p.note}, {"sources", share}});
  }
  return rows;
}

Json PoseTableJson(const std::vector<PoseEstimate>& poses) {
  Json rows = Json::array();
  for (const auto& p : poses)
    rows.push_back({{"label", p.label}, {"x_m", p.dx}, {"y_m", p.dy}, {"offset_m", p.dz}, {"tilt_deg", p.tilt_deg},
                    {"rotation_deg", p.rotation_deg}, {"rms_px", p.rms_px}, {"corners", p.corners},
                    {"first_frame", p.first_frame}, {"last_frame", p.last_frame}});
  return rows;
}

Json FieldFit::ToJson() const {
  Json residual_rows = Json::array();
  for (const auto& r : residuals)
    residual_rows.push_back({{"source", r.source}, {"count", r.count}, {"rms_px", r.rms_px}, {"max_px", r.max_px}});
  return {{"model", {{"distortion", DistortionModelName(distortion)}, {"focal_determined", focal_determined},
                     {"centre_fitted", centre_fitted}}},
          {"parameters", ParameterTableJson(parameters)}, {"poses", PoseTableJson(poses)}, {"sources", residual_rows},
          {"rms_px", rms_px}, {"sigma_px", sigma_px}, {"iterations", iterations}, {"camera", camera.ToJson()},
          {"evidence", evidence}, {"warnings", warnings}};
}

}  // namespace skjump
