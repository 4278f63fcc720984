#include "analysis/uncertainty.h"

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <optional>
#include <random>
#include <thread>
#include <unordered_map>

#include <Eigen/Cholesky>
#include <Eigen/Eigenvalues>

#include "analysis/analyze_trial.h"
#include "analysis/stage_timer.h"
#include "calib/world_landmarks.h"
#include "core/data_path.h"
#include "core/error.h"
#include "core/inrun_profile.h"

namespace skjump {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

uint64_t SplitMix(uint64_t x) {
  x += 0x9E3779B97F4A7C15ull;
  x = (x ^ (x >> 30)) * 0xBF58476D1CE4E5B9ull;
  x = (x ^ (x >> 27)) * 0x94D049BB133111EBull;
  return x ^ (x >> 31);
}

// Each source of each draw has its own generator: a source's numbers are the same whether the
// others are on or off (the one-at-a-time draws reuse the full draws' numbers).
std::mt19937_64 SourceRng(uint64_t seed, int draw, UncertaintySource source) {
  return std::mt19937_64(SplitMix(SplitMix(seed) ^ SplitMix(uint64_t(draw) * 16 + uint64_t(source) + 1)));
}

double Normal(std::mt19937_64& rng) { return std::normal_distribution<double>(0.0, 1.0)(rng); }
double Uniform(std::mt19937_64& rng, double a, double b) { return std::uniform_real_distribution<double>(a, b)(rng); }

// A robust noise level of a sampled signal: the median absolute second difference (a smooth
// signal's second differences are near zero; white noise's have variance 6 sigma^2).
double SecondDifferenceNoise(const std::vector<double>& x) {
  std::vector<double> d;
  for (size_t i = 1; i + 1 < x.size(); ++i)
    if (std::isfinite(x[i - 1] + x[i] + x[i + 1])) d.push_back(std::abs(x[i - 1] - 2 * x[i] + x[i + 1]));
  if (d.empty()) return 0;
  std::nth_element(d.begin(), d.begin() + d.size() / 2, d.end());
  return d[d.size() / 2] / 0.6745 / std::sqrt(6.0);
}

// A lower-triangular factor of a covariance (eigen-decomposition, negative eigenvalues cut).
Eigen::MatrixXd CovarianceFactor(const Eigen::MatrixXd& covariance) {
  Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> solver(covariance);
  const Eigen::VectorXd values = solver.eigenvalues().cwiseMax(0.0).cwiseSqrt();
  return solver.eigenvectors() * values.asDiagonal();
}

Eigen::VectorXd DrawFrom(const Eigen::MatrixXd& factor, std::mt19937_64& rng) {
  Eigen::VectorXd z(factor.cols());
  for (int i = 0; i < z.size(); ++i) z(i) = Normal(rng);
  return factor * z;
}

// What the trial measured, prepared once for every draw.
struct Prepared {
  const TrialAnalysis* analysis = nullptr;
  LandmarkSeries world;                   // the base mapping of the pixels
  std::vector<double> seed_sigma_px;      // per landmark (per axis)
  std::vector<double> noise_m;            // per coordinate (2 per landmark)
  std::vector<double> slow_m;             // per landmark: the slow (frame-to-frame correlated) error, m
  std::vector<std::vector<double>> quality_weight;  // [landmark][row]
  Eigen::MatrixXd calib_factor;           // plane fit or field fit parameters
  bool field = false;
  std::optional<Eigen::Vector2d> origin_px;
  double origin_sigma_px = 0;
  Eigen::Vector2d axis_world = Eigen::Vector2d::Zero();  // world point on the camera's axis
  double camera_distance = 10;
  double plane_sd_m = 0;
  std::map<std::string, std::pair<double, double>> cutoff_range;  // coordinate -> plausible Hz
  std::map<std::string, double> cutoff;   // the analysis's cutoffs
  AnthropometricTable winter, deleva;
  std::optional<InrunProfile> hill;
  double force_noise_n = 0;
  std::vector<std::string> names;         // the quantities
  std::vector<SourceSummary> sources;
};

std::string Fixed(double value, int digits) {
  char buffer[64];
  std::snprintf(buffer, sizeof buffer, "%.*f", digits, value);
  return buffer;
}

double Median(std::vector<double> v) {
  v.erase(std::remove_if(v.begin(), v.end(), [](double x) { return !std::isfinite(x); }), v.end());
  if (v.empty()) return kNaN;
  std::sort(v.begin(), v.end());
  return v[v.size() / 2];
}

// The tracking's slow error, which the residual analysis cannot see (it passes the filter): the
// rigid segments' lengths should not change, so the spread of a segment's filtered length over the
// clip is the error of its two ends along it (sd / sqrt 2 each). Per landmark the smallest of its
// segments' (the trunk bends; a knee seen on one side only tells nothing of the other end).
std::vector<double> SlowTrackingError(const std::vector<std::string>& names, const KinematicsResult& k) {
  const std::pair<const char*, const char*> rigid[] = {{"hip", "knee"}, {"knee", "ankle"}, {"ankle", "toe"},
                                                       {"ski_tip", "ski_tail"}, {"shoulder", "hip"}};
  std::vector<double> out(names.size(), kNaN);
  for (const auto& [a, b] : rigid) {
    const std::string ax = std::string(a) + "_x", ay = std::string(a) + "_y", bx = std::string(b) + "_x", by = std::string(b) + "_y";
    if (!k.frames.Has(ax) || !k.frames.Has(bx)) continue;
    double sum = 0, sum2 = 0;
    int n = 0;
    for (size_t r = 0; r < k.frames.rows(); ++r) {
      const double len = std::hypot(k.frames.Column(ax)[r] - k.frames.Column(bx)[r], k.frames.Column(ay)[r] - k.frames.Column(by)[r]);
      if (std::isfinite(len)) sum += len, sum2 += len * len, ++n;
    }
    if (n < 10) continue;
    const double sd = std::sqrt(std::max(0.0, sum2 / n - (sum / n) * (sum / n))) / std::sqrt(2.0);
    for (size_t l = 0; l < names.size(); ++l)
      if (names[l] == a || names[l] == b) out[l] = std::isfinite(out[l]) ? std::min(out[l], sd) : sd;
  }
  for (double& v : out)
    if (!std::isfinite(v)) v = 0;
  return out;
}

void PrepareLandmarks(Prepared& p, const UncertaintyOptions& options) {
  const TrialAnalysis& a = *p.analysis;
  const LandmarkSeries& px = a.pixels;
  const size_t landmarks = px.names.size();
  p.seed_sigma_px.assign(landmarks, 0.0);
  if (a.seed_sensitivity)
    for (const LandmarkSensitivity& s : a.seed_sensitivity->points) {
      const int i = px.IndexOf(s.name);
      // rms_px is a 2-D distance: per axis rms / sqrt(2).
      if (i >= 0 && std::isfinite(s.rms_px) && a.seed_sensitivity->shift_px > 0)
        p.seed_sigma_px[i] = s.rms_px / std::sqrt(2.0) * options.seed_error_px / a.seed_sensitivity->shift_px;
    }
  p.sources.push_back({UncertaintySource::kSeeds, a.seed_sensitivity.has_value(),
                       a.seed_sensitivity ? "median seed sensitivity " + Fixed(Median(p.seed_sigma_px) * std::sqrt(2.0), 2) + " px"
                                          : "landmarks not tracked from seeds"});
  // Noise per coordinate: the residual analysis's noise level, else what the filter removed.
  const KinematicsResult& k = a.kinematics;
  p.noise_m.assign(2 * landmarks, 0.0);
  for (size_t l = 0; l < landmarks; ++l)
    for (int axis = 0; axis < 2; ++axis) {
      const std::string name = px.names[l] + (axis ? "_y" : "_x");
      double sigma = kNaN;
      for (const CoordinateFilter& f : k.filter)
        if (f.coordinate == name && f.residual) sigma = f.residual->noise_rms;
      if (!std::isfinite(sigma) && k.frames.Has(name)) {
        double sum = 0;
        int n = 0;
        const std::vector<double>& filtered = k.frames.Column(name);
        for (size_t r = 0; r < p.world.rows() && r < filtered.size(); ++r) {
          const double raw = p.world.points[l][r](axis);
          if (std::isfinite(raw) && std::isfinite(filtered[r])) sum += (raw - filtered[r]) * (raw - filtered[r]), ++n;
        }
        sigma = n ? std::sqrt(sum / n) : 0.0;
      }
      p.noise_m[2 * l + axis] = std::isfinite(sigma) ? std::max(0.0, sigma) : 0.0;
    }
  p.slow_m = SlowTrackingError(px.names, k);
  p.sources.push_back({UncertaintySource::kTracking, true,
                       "median landmark noise " + Fixed(Median(p.noise_m) * 1000, 2) + " mm, slow error " +
                           Fixed(Median(p.slow_m) * 1000, 2) + " mm (segment lengths)"});
  // Weight 1 / max(q, 0.5): a sample the tracker trusts less is noisier; normalised to RMS 1 so the
  // measured noise level is kept.
  p.quality_weight.assign(landmarks, std::vector<double>(px.rows(), 1.0));
  for (size_t l = 0; l < landmarks && l < px.quality.size(); ++l) {
    double sum = 0;
    int n = 0;
    for (size_t r = 0; r < px.rows() && r < px.quality[l].size(); ++r) {
      const double q = px.quality[l][r];
      p.quality_weight[l][r] = std::isfinite(q) ? 1.0 / std::max(q, 0.5) : 1.0;
      sum += p.quality_weight[l][r] * p.quality_weight[l][r], ++n;
    }
    if (n && sum > 0)
      for (double& w : p.quality_weight[l]) w /= std::sqrt(sum / n);
  }
}

void PrepareCalibration(Prepared& p) {
  const CalibrationResult& c = p.analysis->calibration;
  std::string note;
  if (c.field && c.field->has_covariance) {
    p.field = true;
    p.calib_factor = CovarianceFactor(c.field->camera_covariance);
    note = "joint field fit's covariance (11 camera parameters)";
  } else if (c.plane_fit && c.plane_fit->covariance.size() > 0) {
    p.calib_factor = CovarianceFactor(c.plane_fit->covariance);
    note = "plane fit's covariance (" + std::to_string(c.plane_fit->fitted.size()) + " parameters)";
  } else {
    note = "no covariance (a calib.json loaded, or no residual degrees of freedom)";
  }
  const Json world_frame = c.report.extra.value("world_frame", Json::object());
  if (c.origin_px && world_frame.value("placed_by", std::string()) == "origin") {
    p.origin_px = c.origin_px;
    p.origin_sigma_px = c.report.sigma_px;
    note += "; origin pixel +- " + Fixed(p.origin_sigma_px, 2) + " px";
  }
  p.sources.push_back({UncertaintySource::kCalibration, p.calib_factor.size() > 0 || p.origin_px.has_value(), note});
  const PlaneCalibration& cal = c.calibration;
  p.axis_world = cal.ToWorld(Eigen::Vector2d((cal.width() - 1) / 2.0, (cal.height() - 1) / 2.0));
  const double d = c.report.scale_error.camera_distance_m;
  p.camera_distance = d > 0 && std::isfinite(d) ? d : 10.0;
}

void PrepareCutoffs(Prepared& p, const UncertaintyOptions& options) {
  const KinematicsResult& k = p.analysis->kinematics;
  std::vector<double> widths;
  for (const CoordinateFilter& f : k.filter) {
    if (!std::isfinite(f.cutoff_hz)) continue;
    p.cutoff[f.coordinate] = f.cutoff_hz;
    const std::optional<ResidualAnalysis>& r = f.residual ? f.residual : k.pooled_residual;
    // A fixed cutoff (the study's 6 Hz) has no residual curve: 0.8-1.25 times it.
    const std::pair<double, double> range = r ? PlausibleCutoffRange(*r, options.cutoff_tolerance)
                                              : std::pair<double, double>(0.8 * f.cutoff_hz, 1.25 * f.cutoff_hz);
    const double nyquist = 0.5 * k.sample_rate;
    p.cutoff_range[f.coordinate] = {std::max(0.5, range.first), std::min(range.second, 0.9 * nyquist)};
    widths.push_back(p.cutoff_range[f.coordinate].second / p.cutoff_range[f.coordinate].first);
  }
  const bool any = !p.cutoff.empty();
  p.sources.push_back({UncertaintySource::kCutoff, any,
                       any ? "plausible range median x" + Fixed(Median(widths), 2) + " (high / low cutoff)" : "not filtered"});
}

void PrepareRest(Prepared& p) {
  const TrialAnalysis& a = *p.analysis;
  p.sources.push_back({UncertaintySource::kPlane, true, "athlete's plane +- " + Fixed(p.plane_sd_m * 100, 1) + " cm (1 sd) at camera distance " + Fixed(p.camera_distance, 1) + " m"});
  p.winter = AnthropometricTable::Winter1990();
  p.deleva = AnthropometricTable::Load(DataDirectory() / "anthropometry" / "deleva1996.json");
  p.sources.push_back({UncertaintySource::kSegments, true, "Winter (1990) against de Leva (1996)"});
  p.sources.push_back({UncertaintySource::kEquipment, !a.trial.athlete.equipment.empty(),
                       std::to_string(a.trial.athlete.equipment.size()) + " weighed items"});
  p.sources.push_back({UncertaintySource::kLatency, a.force.has_value(),
                       a.force ? "frame phase, one frame " + Fixed(1000 / a.trial.fps, 2) + " ms" : "no force recording"});
  if (a.force && a.recording) {
    p.hill = InrunProfile::Load(a.trial.hill);
    p.force_noise_n = SecondDifferenceNoise(a.recording->Fa);
  }
  p.sources.push_back({UncertaintySource::kForce, a.force.has_value(),
                       a.force ? "load-cell noise " + Fixed(p.force_noise_n, 2) + " N" : "no force recording"});
}

using Values = std::vector<std::pair<std::string, double>>;

void AddEvent(Values& out, const std::string& prefix, const EventSample& sample) {
  for (const auto& [name, value] : sample.values) out.emplace_back(prefix + name, value);
}

Values QuantitiesOf(const KinematicsResult& k, const ForceAnalysis* force) {
  Values out;
  if (k.takeoff) {
    const std::vector<std::string> columns = TakeoffPostureColumns();
    const std::vector<double> row = TakeoffPostureRow(k);
    for (size_t i = 0; i < columns.size(); ++i) out.emplace_back("takeoff_posture." + columns[i], row[i]);
  }
  for (const DistanceSample& row : k.by_distance)
    if (row.sample) {
      std::string d = Fixed(row.distance, 0);
      if (std::abs(row.distance - std::round(row.distance)) > 1e-9) d = Fixed(row.distance, 2);
      AddEvent(out, "by_distance." + d + ".", *row.sample);
    }
  if (force && force->exp2) {
    const Experiment2Metrics& m = *force->exp2;
    for (const auto& [name, value] : std::vector<std::pair<std::string, double>>{
             {"Fmax1", m.Fmax1}, {"Fmax2", m.Fmax2}, {"F2_F1", m.F2_F1}, {"Vmax", m.Vmax}, {"DCG_min", m.DCG_min}, {"T1", m.T1}, {"DCG_0m", m.DCG_0m}})
      out.emplace_back("force." + name, value);
  }
  if (force && force->exp1) {
    const Experiment1Metrics& m = *force->exp1;
    for (const auto& [name, value] : std::vector<std::pair<std::string, double>>{{"F_mean_6_0", m.F_mean_6_0}, {"Fz_peak", m.Fz_peak}, {"I_6_0", m.I_6_0}})
      out.emplace_back("force." + name, value);
  }
  return out;
}

bool KinematicsSource(UncertaintySource s) { return s != UncertaintySource::kForce; }
bool ForceSource(UncertaintySource s) { return s == UncertaintySource::kForce || s == UncertaintySource::kEquipment || s == UncertaintySource::kSegments; }

// Which sources a draw perturbs (bit per source).
using SourceMask = unsigned;
bool On(SourceMask mask, UncertaintySource s) { return mask & (1u << int(s)); }

// The landmarks in world metres under the draw's mapping, seeds, plane and noise.
LandmarkSeries DrawWorld(const Prepared& p, SourceMask mask, uint64_t seed, int draw) {
  const TrialAnalysis& a = *p.analysis;
  LandmarkSeries world = p.world;
  const LandmarkSeries& px = a.pixels;
  const bool calib = On(mask, UncertaintySource::kCalibration) && (p.calib_factor.size() > 0 || p.origin_px);
  const bool seeds = On(mask, UncertaintySource::kSeeds);
  if (calib || seeds) {
    std::mt19937_64 seed_rng = SourceRng(seed, draw, UncertaintySource::kSeeds);
    std::vector<Eigen::Vector2d> offset(px.names.size(), Eigen::Vector2d::Zero());
    for (size_t l = 0; l < offset.size(); ++l) {
      const double x = Normal(seed_rng), y = Normal(seed_rng);  // drawn always: streams independent of `seeds`
      if (seeds) offset[l] = p.seed_sigma_px[l] * Eigen::Vector2d(x, y);
    }
    std::mt19937_64 calib_rng = SourceRng(seed, draw, UncertaintySource::kCalibration);
    Eigen::VectorXd delta = p.calib_factor.size() ? DrawFrom(p.calib_factor, calib_rng) : Eigen::VectorXd();
    const Eigen::Vector2d origin_shift(Normal(calib_rng), Normal(calib_rng));
    const CalibrationResult& c = a.calibration;
    auto perturbation = [&](const Eigen::Vector2d& pixel) -> Eigen::Vector2d {
      if (!calib || delta.size() == 0) return Eigen::Vector2d::Zero();
      if (p.field) {
        const Eigen::Matrix<double, 11, 1> d11 = delta, zero = Eigen::Matrix<double, 11, 1>::Zero();
        return c.field->WorldAtPerturbed(pixel, d11) - c.field->WorldAtPerturbed(pixel, zero);
      }
      return PlaneFitToWorld(*c.plane_fit, delta, pixel) - PlaneFitToWorld(*c.plane_fit, Eigen::VectorXd::Zero(delta.size()), pixel);
    };
    Eigen::Vector2d replace = Eigen::Vector2d::Zero();  // the drawn mapping's world at the drawn origin pixel
    if (calib && p.origin_px) {
      const Eigen::Vector2d o = *p.origin_px + p.origin_sigma_px * origin_shift;
      replace = c.calibration.ToWorld(o) + perturbation(o);
    }
    for (size_t l = 0; l < px.names.size(); ++l)
      for (size_t r = 0; r < px.rows(); ++r) {
        const Eigen::Vector2d pixel = px.points[l][r] + offset[l];
        if (!pixel.allFinite()) continue;
        world.points[l][r] = (seeds ? c.calibration.ToWorld(pixel) : p.world.points[l][r]) + perturbation(pixel) - replace;
      }
  }
  if (On(mask, UncertaintySource::kPlane)) {
    // A point dz nearer the camera than the plane the mapping assumes is seen magnified by
    // D / (D - dz) about the camera's axis: its true place is the mapped one scaled by 1 - dz / D.
    std::mt19937_64 rng = SourceRng(seed, draw, UncertaintySource::kPlane);
    const double scale = 1 - Normal(rng) * p.plane_sd_m / p.camera_distance;
    for (auto& track : world.points)
      for (Eigen::Vector2d& point : track) point = p.axis_world + scale * (point - p.axis_world);
  }
  if (On(mask, UncertaintySource::kTracking)) {
    std::mt19937_64 rng = SourceRng(seed, draw, UncertaintySource::kTracking);
    const double fps = p.analysis->trial.fps > 0 ? p.analysis->trial.fps : 1;
    for (size_t l = 0; l < world.names.size(); ++l) {
      // The slow error: per axis a sinusoid of random phase and a period of 0.2-1 s, variance slow_m^2.
      const double omega = 2 * M_PI / Uniform(rng, 0.2, 1.0);
      const Eigen::Vector4d z(Normal(rng), Normal(rng), Normal(rng), Normal(rng));
      for (size_t r = 0; r < world.rows(); ++r) {
        const double w = p.quality_weight[l][r], x = Normal(rng), y = Normal(rng);
        const double phase = omega * world.frames[r] / fps;
        const Eigen::Vector2d slow(z(0) * std::cos(phase) + z(1) * std::sin(phase), z(2) * std::cos(phase) + z(3) * std::sin(phase));
        world.points[l][r] += w * Eigen::Vector2d(p.noise_m[2 * l] * x, p.noise_m[2 * l + 1] * y) + p.slow_m[l] * slow;
      }
    }
  }
  return world;
}

// The athlete of a draw: the segment table moved between Winter's and de Leva's, the
// equipment re-weighed.
AnthropometricTable DrawTable(const Prepared& p, SourceMask mask, uint64_t seed, int draw) {
  if (!On(mask, UncertaintySource::kSegments)) return p.winter;
  std::mt19937_64 rng = SourceRng(seed, draw, UncertaintySource::kSegments);
  const double u = Uniform(rng, -1.0, 1.0);  // Winter +- the two tables' difference
  AnthropometricTable table = p.winter;
  auto blend = [u](SegmentParameters& w, const SegmentParameters& d) {
    w.mass_fraction = std::max(0.0, w.mass_fraction + u * (d.mass_fraction - w.mass_fraction));
    w.com_from_proximal += u * (d.com_from_proximal - w.com_from_proximal);
  };
  for (SegmentParameters& segment : table.segments) blend(segment, p.deleva.Find(segment.name));
  blend(table.hat, p.deleva.hat);
  return table;
}

Athlete DrawAthlete(const Prepared& p, SourceMask mask, uint64_t seed, int draw, const UncertaintyOptions& options) {
  Athlete athlete = p.analysis->trial.athlete;
  if (!On(mask, UncertaintySource::kEquipment)) return athlete;
  std::mt19937_64 rng = SourceRng(seed, draw, UncertaintySource::kEquipment);
  double added = 0;
  for (EquipmentItem& item : athlete.equipment) {
    const double change = Normal(rng) * std::max(options.equipment_sd_kg, 0.02 * item.mass);
    const double mass = std::max(0.0, item.mass + change);
    added += mass - item.mass;
    item.mass = mass;
  }
  athlete.total_mass += added;
  return athlete;
}

Values DrawKinematics(const Prepared& p, SourceMask mask, uint64_t seed, int draw, const Athlete& athlete,
                      const AnthropometricTable& table) {
  const TrialAnalysis& a = *p.analysis;
  const LandmarkSeries world = DrawWorld(p, mask, seed, draw);
  KinematicsOptions options = a.kinematics.options;
  if (options.cutoff_mode != CutoffMode::kNone) {
    // The analysis's cutoffs (no residual analysis per draw), each moved within its plausible
    // range when the cutoff source is on (log-uniform: the range spans a ratio).
    options.cutoff_mode = CutoffMode::kFixed;
    std::mt19937_64 rng = SourceRng(seed, draw, UncertaintySource::kCutoff);
    for (const auto& [name, cutoff] : p.cutoff) {
      const auto& range = p.cutoff_range.at(name);
      const double u = Uniform(rng, 0.0, 1.0);
      options.cutoff_override[name] =
          On(mask, UncertaintySource::kCutoff) ? range.first * std::pow(range.second / range.first, u) : cutoff;
    }
  }
  if (a.force && On(mask, UncertaintySource::kLatency)) {
    std::mt19937_64 rng = SourceRng(seed, draw, UncertaintySource::kLatency);
    options.t0 += Uniform(rng, -0.5, 0.5) / a.trial.fps;
  }
  const KinematicsResult k = ComputeKinematics(world, a.trial.fps, BuildVideoSegmentModel(table, athlete), options);
  return QuantitiesOf(k, nullptr);
}

Values DrawForce(const Prepared& p, SourceMask mask, uint64_t seed, int draw, const Athlete& athlete) {
  const TrialAnalysis& a = *p.analysis;
  AnalogRecording recording = *a.recording;
  if (On(mask, UncertaintySource::kForce)) {
    std::mt19937_64 rng = SourceRng(seed, draw, UncertaintySource::kForce);
    for (double& f : recording.Fa) f += p.force_noise_n * Normal(rng);
  }
  const ForceAnalysis force = AnalyzeForce(recording, athlete, *p.hill, a.force_options);
  Values all = QuantitiesOf(KinematicsResult{}, &force);
  return all;
}

// One draw's quantities in the order of p.names (NaN where the draw has none).
std::vector<double> Draw(const Prepared& p, SourceMask mask, uint64_t seed, int draw, const UncertaintyOptions& options,
                         const std::vector<double>& base) {
  std::vector<double> out = base;
  bool kinematics = false, force = false;
  for (int s = 0; s < kUncertaintySources; ++s)
    if (On(mask, UncertaintySource(s))) kinematics |= KinematicsSource(UncertaintySource(s)), force |= ForceSource(UncertaintySource(s));
  force = force && p.analysis->force && p.hill;
  std::unordered_map<std::string, double> drawn;
  try {
    const Athlete athlete = DrawAthlete(p, mask, seed, draw, options);
    const AnthropometricTable table = DrawTable(p, mask, seed, draw);
    if (kinematics)
      for (const auto& [name, value] : DrawKinematics(p, mask, seed, draw, athlete, table)) drawn[name] = value;
    if (force)
      for (const auto& [name, value] : DrawForce(p, mask, seed, draw, athlete)) drawn[name] = value;
  } catch (const std::exception&) {
    // A draw the pipeline cannot analyse (no take-off found, say) counts as missing.
    std::fill(out.begin(), out.end(), kNaN);
    return out;
  }
  for (size_t i = 0; i < p.names.size(); ++i) {
    const bool from_force = p.names[i].rfind("force.", 0) == 0;
    if ((from_force && !force) || (!from_force && !kinematics)) continue;
    const auto it = drawn.find(p.names[i]);
    out[i] = it == drawn.end() ? kNaN : it->second;
  }
  return out;
}

// draws x quantities, computed on `threads` threads; row d depends on d alone.
std::vector<std::vector<double>> RunDraws(const Prepared& p, SourceMask mask, int draws, const UncertaintyOptions& options,
                                          const std::vector<double>& base) {
  std::vector<std::vector<double>> rows(draws);
  std::atomic<int> next{0};
  auto work = [&]() {
    for (int d = next++; d < draws; d = next++) rows[d] = Draw(p, mask, options.seed, d, options, base);
  };
  std::vector<std::thread> pool;
  for (int t = 1; t < std::min(options.threads, draws); ++t) pool.emplace_back(work);
  work();
  for (std::thread& t : pool) t.join();
  return rows;
}

double Percentile(const std::vector<double>& sorted, double q) {
  const double x = q * (sorted.size() - 1);
  const size_t i = static_cast<size_t>(std::floor(x));
  const size_t j = std::min(i + 1, sorted.size() - 1);
  return sorted[i] + (x - i) * (sorted[j] - sorted[i]);
}

double Variance(const std::vector<std::vector<double>>& rows, size_t q) {
  double sum = 0, sum2 = 0;
  int n = 0;
  for (const auto& row : rows)
    if (std::isfinite(row[q])) sum += row[q], sum2 += row[q] * row[q], ++n;
  if (n < 2) return kNaN;
  const double mean = sum / n;
  return std::max(0.0, (sum2 - n * mean * mean) / (n - 1));
}

QuantityInterval Summarise(const std::string& name, double value, const std::vector<std::vector<double>>& rows, size_t q) {
  QuantityInterval out{name, value, kNaN, kNaN, kNaN, 0, {}};
  std::vector<double> v;
  for (const auto& row : rows)
    if (std::isfinite(row[q])) v.push_back(row[q]);
  out.valid_draws = static_cast<int>(v.size());
  // Too few draws analysed (most draws lose the event) or no value: no interval.
  if (!std::isfinite(value) || v.size() < std::max<size_t>(10, rows.size() / 2)) return out;
  std::sort(v.begin(), v.end());
  const double median = Percentile(v, 0.5);
  out.se = std::sqrt(Variance(rows, q));
  out.lo = value + Percentile(v, 0.025) - median;
  out.hi = value + Percentile(v, 0.975) - median;
  return out;
}

}  // namespace

std::string UncertaintySourceName(UncertaintySource source) {
  static const char* names[] = {"tracking", "seeds", "calibration", "plane", "cutoff", "segments", "equipment", "latency", "force"};
  return names[int(source)];
}

std::string UncertaintySourceLabel(UncertaintySource source) {
  static const char* labels[] = {"tracking", "the seed points", "the calibration", "the athlete's plane", "the filter's cutoff",
                                 "the segment table", "the equipment masses", "the trigger latency", "the force recording's noise"};
  return labels[int(source)];
}

void UncertaintyOptions::Check() const {
  if (draws < 1) throw UsageError("draws: " + std::to_string(draws) + " is not a number of Monte Carlo draws: give 1 or more (200 by default), or off");
  if (share_draws < 0) throw UsageError("share_draws: must be 0 (automatic) or more");
  if (threads < 1) throw UsageError("threads: must be 1 or more");
  if (!(plane_offset_sd_m >= 0) || !(equipment_sd_kg >= 0) || !(seed_error_px >= 0) || !(cutoff_tolerance > 0 && cutoff_tolerance < 1))
    throw UsageError("plane_offset_sd_m, equipment_sd_kg, seed_error_px: must be 0 or more; cutoff_tolerance between 0 and 1");
}

bool UncertaintyOptions::Uses(UncertaintySource source) const {
  return std::find(disabled.begin(), disabled.end(), source) == disabled.end();
}

const QuantityInterval* UncertaintyResult::Find(const std::string& name) const {
  for (const QuantityInterval& q : quantities)
    if (q.name == name) return &q;
  return nullptr;
}

std::vector<std::pair<std::string, double>> PropagatedQuantities(const TrialAnalysis& analysis) {
  return QuantitiesOf(analysis.kinematics, analysis.force ? &*analysis.force : nullptr);
}

UncertaintyResult PropagateUncertainty(const TrialAnalysis& analysis, const UncertaintyOptions& options) {
  options.Check();
  const auto start = std::chrono::steady_clock::now();
  const double cpu_start = CpuSeconds();
  Prepared p;
  p.analysis = &analysis;
  p.world = WorldLandmarks(analysis.pixels, analysis.calibration.calibration);
  p.plane_sd_m = options.plane_offset_sd_m;
  PrepareLandmarks(p, options);
  PrepareCalibration(p);
  PrepareCutoffs(p, options);
  PrepareRest(p);
  const Values base_values = PropagatedQuantities(analysis);
  std::vector<double> base;
  for (const auto& [name, value] : base_values) p.names.push_back(name), base.push_back(value);

  SourceMask all = 0;
  for (SourceSummary& s : p.sources) {
    if (!options.Uses(s.source)) s.available = false, s.note = "left out (option)";
    if (s.available) all |= 1u << int(s.source);
  }
  UncertaintyResult result;
  result.draws = options.draws;
  result.share_draws = options.share_draws > 0 ? options.share_draws : std::max(20, options.draws / 4);
  result.seed = options.seed;
  result.sources = p.sources;
  const auto rows = RunDraws(p, all, options.draws, options, base);
  std::vector<std::pair<std::string, std::vector<std::vector<double>>>> alone;
  for (const SourceSummary& s : p.sources)
    if (s.available) alone.emplace_back(UncertaintySourceName(s.source), RunDraws(p, 1u << int(s.source), result.share_draws, options, base));
  for (size_t q = 0; q < p.names.size(); ++q) {
    QuantityInterval interval = Summarise(p.names[q], base[q], rows, q);
    double total = 0;
    std::vector<std::pair<std::string, double>> variances;
    for (const auto& [name, source_rows] : alone) {
      const double v = Variance(source_rows, q);
      if (std::isfinite(v)) variances.emplace_back(name, v), total += v;
    }
    if (total > 0 && std::isfinite(interval.se))
      for (const auto& [name, v] : variances) interval.shares[name] = v / total;
    result.quantities.push_back(std::move(interval));
  }
  result.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  result.cpu_seconds = CpuSeconds() - cpu_start;
  return result;
}

std::string LargestSourcesText(const QuantityInterval& quantity) {
  std::vector<std::pair<double, std::string>> order;
  for (const auto& [name, share] : quantity.shares) order.emplace_back(-share, name);
  std::sort(order.begin(), order.end());
  std::string text;
  for (size_t i = 0; i < order.size() && i < 2; ++i) {
    if (-order[i].first < 0.05 && i > 0) break;
    text += (i ? ", " : "") + Fixed(-order[i].first * 100, 0) + " % from " + order[i].second;
  }
  return text.empty() ? "no source measured" : text;
}

Json UncertaintyJson(const UncertaintyResult& result) {
  Json sources = Json::array();
  for (const SourceSummary& s : result.sources)
    sources.push_back({{"source", UncertaintySourceName(s.source)}, {"available", s.available}, {"note", s.note}});
  Json quantities = Json::object();
  auto number = [](double x) { return std::isfinite(x) ? Json(x) : Json(nullptr); };
  for (const QuantityInterval& q : result.quantities) {
    Json shares = Json::object();
    for (const auto& [name, share] : q.shares) shares[name] = share;
    quantities[q.name] = {{"value", number(q.value)}, {"se", number(q.se)}, {"lo", number(q.lo)}, {"hi", number(q.hi)},
                          {"valid_draws", q.valid_draws}, {"shares", shares}};
  }
  return {{"draws", result.draws}, {"share_draws", result.share_draws}, {"seed", result.seed}, {"confidence", 0.95},
          {"seconds", result.seconds}, {"cpu_seconds", result.cpu_seconds}, {"sources", sources}, {"quantities", quantities}};
}

}  // namespace skjump
