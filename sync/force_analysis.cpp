#include "sync/force_analysis.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <numbers>
#include <stdexcept>

#include "core/error.h"
#include "kinematics/butterworth.h"

namespace skjump {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
constexpr double kDegToRad = std::numbers::pi / 180.0;

std::string Number(double value, const char* format = "%.4g") {
  char buffer[48];
  std::snprintf(buffer, sizeof buffer, format, value);
  return buffer;
}

// Index k with t[k] <= tq < t[k+1], clamped to [0, n-2].
size_t Bracket(const std::vector<double>& t, double tq) {
  const auto upper = std::upper_bound(t.begin(), t.end(), tq);
  const size_t k = upper == t.begin() ? 0 : static_cast<size_t>(upper - t.begin()) - 1;
  return std::min(k, t.size() - 2);
}

double Interpolate(const std::vector<double>& t, const std::vector<double>& y, double tq) {
  const size_t k = Bracket(t, tq);
  const double f = (tq - t[k]) / (t[k + 1] - t[k]);
  return y[k] + f * (y[k + 1] - y[k]);
}

// Trapezoidal integral of y over [ta, tb], end points interpolated.
double Integrate(const std::vector<double>& t, const std::vector<double>& y, double ta, double tb) {
  const size_t ka = Bracket(t, ta), kb = Bracket(t, tb);
  double previous_t = ta, previous_y = Interpolate(t, y, ta), sum = 0;
  for (size_t k = ka + 1; k <= kb; ++k) {
    sum += 0.5 * (previous_y + y[k]) * (t[k] - previous_t);
    previous_t = t[k];
    previous_y = y[k];
  }
  sum += 0.5 * (previous_y + Interpolate(t, y, tb)) * (tb - previous_t);
  return sum;
}

struct Extremum {
  double value = kNaN, t = kNaN;
};

// Maximum of y over the samples with t in [ta, tb] (the interpolated middle when none is).
Extremum MaxOver(const std::vector<double>& t, const std::vector<double>& y, double ta, double tb) {
  Extremum best;
  for (size_t k = Bracket(t, ta); k < t.size() && t[k] <= tb; ++k)
    if (t[k] >= ta && !(y[k] <= best.value)) best = {y[k], t[k]};
  if (std::isnan(best.value)) best = {Interpolate(t, y, 0.5 * (ta + tb)), 0.5 * (ta + tb)};
  return best;
}

// Mean of y over the samples with t in [ta, tb].
double MeanOver(const std::vector<double>& t, const std::vector<double>& y, double ta, double tb) {
  double sum = 0;
  size_t count = 0;
  for (size_t k = Bracket(t, ta); k < t.size() && t[k] <= tb; ++k)
    if (t[k] >= ta) sum += y[k], ++count;
  return count ? sum / static_cast<double>(count) : Interpolate(t, y, 0.5 * (ta + tb));
}

double Median(std::vector<double> values) {
  if (values.empty()) return kNaN;
  const auto middle = values.begin() + static_cast<std::ptrdiff_t>(values.size() / 2);
  std::nth_element(values.begin(), middle, values.end());
  return *middle;
}

std::vector<double> LowPass(const std::vector<double>& x, double cutoff, double sample_rate, const ForceOptions& options,
                            const std::string& source) {
  double pass_cutoff = cutoff;
  ButterworthCoefficients coefficients;
  try {
    if (options.dual_pass_correction) pass_cutoff = DualPassCorrectedCutoff(cutoff, sample_rate, options.filter_order);
    coefficients = ButterworthLowPass(options.filter_order, pass_cutoff, sample_rate);
  } catch (const std::invalid_argument& e) {
    throw UsageError("force filter: " + std::string(e.what()) + " (the recording is at " + Number(sample_rate, "%g") + " Hz)");
  }
  if (x.size() <= static_cast<size_t>(FiltFiltPadLength(coefficients)) + 2)
    throw InputError(source, "", "has only " + std::to_string(x.size()) + " samples, too few to filter",
                     "record the whole passage over the plate");
  return FiltFilt(coefficients, x);
}

// The plate's curved part (arcs) and straight part (lines), as s ranges.
struct PlateParts {
  double curve_from = kNaN, curve_to = kNaN, straight_from = kNaN, straight_to = kNaN;
};

PlateParts PartsOf(const InrunProfile& profile) {
  PlateParts parts;
  const double top = profile.plate_start(), bottom = profile.plate_end();
  for (const InrunPiece& piece : profile.pieces()) {
    const double from = std::min(piece.s_from, top), to = std::max(piece.s_to, bottom);
    if (from <= to) continue;
    if (piece.kind == "arc") {
      parts.curve_from = std::isnan(parts.curve_from) ? from : std::max(parts.curve_from, from);
      parts.curve_to = std::isnan(parts.curve_to) ? to : std::min(parts.curve_to, to);
    } else {
      parts.straight_from = std::isnan(parts.straight_from) ? from : std::max(parts.straight_from, from);
      parts.straight_to = std::isnan(parts.straight_to) ? to : std::min(parts.straight_to, to);
    }
  }
  return parts;
}

const PhotocellTime* CellAt(const std::vector<PhotocellTime>& cells, double s) {
  for (const auto& cell : cells)
    if (std::abs(cell.s - s) < 1e-6) return &cell;
  return nullptr;
}

// Linear zero crossing of y between samples k and k+1.
double CrossingTime(const std::vector<double>& t, const std::vector<double>& y, size_t k, double level) {
  const double a = y[k] - level, b = y[k + 1] - level;
  if (a == b) return t[k];
  return t[k] + a / (a - b) * (t[k + 1] - t[k]);
}

Experiment1Metrics Experiment1(const std::vector<double>& t, const std::vector<double>& fa, double t6, double mass,
                               double g, double cutoff) {
  Experiment1Metrics m;
  m.cutoff = cutoff;
  m.t_from = t6;
  m.t_to = 0;
  const double duration = m.t_to - m.t_from;
  m.F_mean_6_0 = MeanOver(t, fa, m.t_from, m.t_to) / mass;
  m.I_6_0 = (Integrate(t, fa, m.t_from, m.t_to) - mass * g * duration) / mass;
  const Extremum peak = MaxOver(t, fa, m.t_from, m.t_to);
  m.Fz_peak = peak.value / mass;
  m.Fz_peak_t = peak.t;
  return m;
}

// Ts: the steepest point of the initial loading ramp, refined to the zero of the second difference.
double FindTs(const std::vector<double>& t, const std::vector<double>& f, double t_plate_start, double t_curve_end,
              double dt, const std::string& source) {
  const size_t n = t.size();
  std::vector<double> later;
  const double settle = t_plate_start + 0.3 * (t_curve_end - t_plate_start);
  for (size_t k = 0; k < n; ++k)
    if (t[k] >= settle && t[k] <= t_curve_end) later.push_back(f[k]);
  const double plateau = Median(later);
  size_t k = Bracket(t, t_plate_start - 0.1) + 1;
  const size_t k_limit = std::min(n - 3, Bracket(t, t_curve_end) + 1);
  while (k < k_limit && !(f[k] >= 0.5 * plateau)) ++k;
  if (k >= k_limit || !(plateau > 0))
    throw InputError(source, "", "no loading ramp found after the plate-start photocell (the force does not rise on the plate)",
                     "check the force channel and the photocell columns");
  k = std::max<size_t>(k, 2);
  auto d1 = [&](size_t i) { return (f[i + 1] - f[i - 1]) / (2 * dt); };
  auto d2 = [&](size_t i) { return (f[i + 1] - 2 * f[i] + f[i - 1]) / (dt * dt); };
  const size_t k_half = k;
  const size_t reach = static_cast<size_t>(std::ceil(0.05 / dt));
  while (k + 2 < n && k < k_half + reach && d1(k + 1) > d1(k)) ++k;
  while (k > 2 && k + reach > k_half && d1(k - 1) > d1(k)) --k;
  // The second difference changes sign (+ to -) next to the steepest sample.
  for (size_t j = k - 1; j <= k && j + 2 < n; ++j) {
    const double a = d2(j), b = d2(j + 1);
    if (a > 0 && b <= 0) return t[j] + a / (a - b) * (t[j + 1] - t[j]);
  }
  return t[k];
}

}  // namespace

ForceProtocol ParseForceProtocol(const std::string& text) {
  if (text == "exp1" || text == "experiment_1" || text == "1") return ForceProtocol::kExperiment1;
  if (text == "exp2" || text == "experiment_2" || text == "2") return ForceProtocol::kExperiment2;
  if (text == "both") return ForceProtocol::kBoth;
  throw UsageError("unknown protocol '" + text + "' (use exp1, exp2 or both)");
}

std::string ToString(ForceProtocol protocol) {
  switch (protocol) {
    case ForceProtocol::kExperiment1: return "exp1";
    case ForceProtocol::kExperiment2: return "exp2";
    case ForceProtocol::kBoth: return "both";
  }
  return "both";
}

double ForceAnalysis::PhotocellTimeOf(const std::string& name) const {
  for (const auto& cell : photocells)
    if (cell.name == name) return cell.t;
  return kNaN;
}

ForceAnalysis AnalyzeForce(const AnalogRecording& recording, const Athlete& athlete, const InrunProfile& profile,
                           const ForceOptions& options) {
  const std::string& source = recording.source;
  const size_t n = recording.size();
  if (n < 10 || recording.Fa.size() != n) throw InputError(source, "", "has too few samples for a force analysis", "expected the whole run over the plate (at least 10 samples)");
  if (!(athlete.total_mass > 0)) throw InputError("athlete", "field 'total_mass'", "must be positive");
  ForceAnalysis analysis;
  analysis.protocol = options.protocol;
  analysis.mass = athlete.total_mass;
  analysis.weight = athlete.total_mass * options.g;
  analysis.sample_rate = recording.sample_rate;
  analysis.warnings = recording.warnings;
  const double m = analysis.mass, g = options.g;
  const double dt = 1.0 / recording.sample_rate;
  const bool want1 = options.protocol != ForceProtocol::kExperiment2;
  const bool want2 = options.protocol != ForceProtocol::kExperiment1;

  // Plausibility of the force channel.
  {
    const double peak = *std::max_element(recording.Fa.begin(), recording.Fa.end());
    if (peak < 0.5 * analysis.weight)
      throw InputError(source, "column Fa",
                       "the force peaks at " + Number(peak) + " N, under half the athlete's weight (" +
                           Number(analysis.weight) + " N): is it recorded in volts?",
                       "declare the unit and the calibration factor: \"units\": {\"Fa\": \"V\"}, \"factors\": {\"Fa\": <N per V>} "
                       "in trial.json's force object (or --unit Fa=V --factor Fa=<N per V>)");
    std::vector<double> steps(n - 1);
    for (size_t k = 0; k + 1 < n; ++k) steps[k] = std::abs(recording.Fa[k + 1] - recording.Fa[k]);
    const double noise = 1.4826 * Median(steps) / std::sqrt(2.0);
    const double allowed = 6 * noise + 0.03 * analysis.weight;
    const auto low = std::min_element(recording.Fa.begin(), recording.Fa.end());
    if (*low < -allowed)
      throw InputError(source, "column Fa at t = " + Number(recording.t[static_cast<size_t>(low - recording.Fa.begin())]) + " s",
                       "the force is " + Number(*low) + " N, negative beyond the noise (allowed down to -" + Number(allowed) + " N)",
                       "check the zero offset (tare) of the plate and the sign of the calibration factor");
  }

  // Photocells: every channel must switch.
  if (recording.photocells.empty())
    throw InputError(source, "header", "has no photocell channels (pc12, pc10, pc6, pc0)",
                     "name the photocell columns pc<s>, or map them in trial.json's force.columns");
  for (size_t i = 0; i < recording.photocells.size(); ++i) {
    PhotocellChannel channel = DetectPhotocell(recording.t, recording.photocells[i], options.photocells,
                                               recording.photocell_names[i], recording.photocell_s[i], source);
    if (channel.passes.size() > 1)
      analysis.warnings.push_back(channel.name + " has " + std::to_string(channel.passes.size()) +
                                  " separate passes; the first is used");
    analysis.channels.push_back(channel);
  }
  const PhotocellChannel* pc0 = nullptr;
  for (const auto& channel : analysis.channels)
    if (std::abs(channel.s) < 1e-9) pc0 = &channel;
  if (!pc0)
    throw InputError(source, "header", "has no 0 m photocell (pc0), which defines t = 0 and the edge",
                     "name its column pc0, or map it in trial.json's force.columns");
  analysis.recorder_time_of_pc0 = pc0->event;
  std::vector<PhotocellTime> cells;
  for (const auto& channel : analysis.channels) cells.push_back({channel.name, channel.s, channel.event - pc0->event});
  const TrackPosition track(cells, source);
  analysis.photocells = track.cells();
  analysis.speeds = track.speeds();

  ForceCurve& curve = analysis.curve;
  curve.t.resize(n);
  for (size_t k = 0; k < n; ++k) curve.t[k] = recording.t[k] - analysis.recorder_time_of_pc0;
  const std::vector<double>& t = curve.t;
  if (t.front() > -0.05 || t.back() < 0.0)
    throw InputError(source, "", "the recording does not cover the passage over the plate up to the 0 m photocell",
                     "record from before the first photocell until after the edge");

  auto require_cell = [&](double s, const std::string& what) -> const PhotocellTime& {
    const PhotocellTime* cell = CellAt(analysis.photocells, s);
    if (!cell)
      throw InputError(source, "header", what + " needs the " + Number(s, "%g") + " m photocell (" + PhotocellName(s) + ")",
                       "add its column or map it in trial.json's force.columns");
    return *cell;
  };

  std::vector<double> fa1;
  if (want1) {
    const PhotocellTime& cell6 = require_cell(6, "experiment 1");
    fa1 = LowPass(recording.Fa, options.cutoff_exp1, recording.sample_rate, options, source);
    analysis.exp1 = Experiment1(t, fa1, cell6.t, m, g, options.cutoff_exp1);
  }

  // Per-sample geometry and the net force (equations 1 and 2).
  curve.Fa = recording.Fa;
  curve.cutoff = want2 ? options.cutoff_exp2 : options.cutoff_exp1;
  curve.Fa_filtered = want2 ? LowPass(recording.Fa, options.cutoff_exp2, recording.sample_rate, options, source) : std::move(fa1);
  const PlateParts parts = PartsOf(profile);
  curve.s.resize(n);
  curve.speed.resize(n);
  curve.F.resize(n);
  curve.F_rel.resize(n);
  curve.centrifugal.resize(n);
  curve.v.assign(n, kNaN);
  curve.DCG.assign(n, kNaN);
  curve.takeoff_pct.assign(n, kNaN);
  const std::vector<double>& f = curve.Fa_filtered;
  for (size_t k = 0; k < n; ++k) {
    const double s = track.S(t[k]);
    const double speed = track.Speed(t[k]);
    const double radius = profile.Radius(s);
    const double slope = profile.SlopeDeg(s) * kDegToRad;
    curve.s[k] = s;
    curve.speed[k] = speed;
    curve.centrifugal[k] = std::isfinite(radius) ? speed * speed / radius : 0.0;
    curve.F[k] = f[k] - m * g * std::cos(slope) - m * curve.centrifugal[k];
    curve.F_rel[k] = (f[k] - analysis.weight) / m;
  }

  if (want2) {
    Experiment2Metrics e;
    e.cutoff = options.cutoff_exp2;
    e.curve_from = parts.curve_from;
    e.curve_to = parts.curve_to;
    e.straight_from = parts.straight_from;
    e.straight_to = parts.straight_to;
    require_cell(profile.plate_start(), "experiment 2");
    const double t_plate_start = track.TimeAt(profile.plate_start());
    const double t_plate_end = track.TimeAt(profile.plate_end());
    if (!std::isnan(parts.curve_from)) {
      const Extremum fmax1 = MaxOver(t, f, track.TimeAt(parts.curve_from), track.TimeAt(parts.curve_to));
      e.Fmax1 = fmax1.value / m;
      e.Fmax1_t = fmax1.t;
      e.Fmax1_s = track.S(fmax1.t);
      const double t_mid = track.TimeAt(0.5 * (parts.curve_from + parts.curve_to));
      const double v_mid = track.Speed(t_mid);
      e.centrifugal_reference = v_mid * v_mid / profile.Radius(track.S(t_mid));
    } else {
      e.Fmax1 = e.Fmax1_t = e.Fmax1_s = kNaN;
      e.centrifugal_reference = 0;
      analysis.warnings.push_back("the hill has no curved part on the plate: Fmax1 and F2_F1 are not defined");
    }
    if (!std::isnan(parts.straight_from)) {
      const Extremum fmax2 = MaxOver(t, f, track.TimeAt(parts.straight_from), track.TimeAt(parts.straight_to));
      e.Fmax2 = fmax2.value / m;
      e.Fmax2_t = fmax2.t;
      e.Fmax2_s = track.S(fmax2.t);
    } else {
      e.Fmax2 = e.Fmax2_t = e.Fmax2_s = kNaN;
    }
    e.F2_F1 = e.Fmax2 / e.Fmax1;

    const double t_curve_end = std::isnan(parts.curve_to) ? track.TimeAt(0.5 * (profile.plate_start() + profile.plate_end()))
                                                          : track.TimeAt(parts.curve_to);
    e.Ts_t = FindTs(t, f, t_plate_start, t_curve_end, dt, source);
    e.Ts_s = track.S(e.Ts_t);

    // Integration from Ts: v and DCG by trapezoids, the first (partial) interval from Ts.
    const size_t k0 = Bracket(t, e.Ts_t);
    auto a = [&](size_t k) { return curve.F[k] / m; };
    const double a_ts = Interpolate(t, curve.F, e.Ts_t) / m;
    double v = 0.5 * (a_ts + a(k0 + 1)) * (t[k0 + 1] - e.Ts_t);
    double d = 0.5 * v * (t[k0 + 1] - e.Ts_t);
    curve.v[k0 + 1] = v;
    curve.DCG[k0 + 1] = d;
    for (size_t k = k0 + 1; k + 1 < n; ++k) {
      const double h = t[k + 1] - t[k];
      const double v_next = v + 0.5 * (a(k) + a(k + 1)) * h;
      d += 0.5 * (v + v_next) * h;
      v = v_next;
      curve.v[k + 1] = v;
      curve.DCG[k + 1] = d;
    }
    // Values at Ts and at the 0 m photocell, for the windows' end points.
    auto value_at = [&](const std::vector<double>& y, double tq) {
      if (tq <= e.Ts_t) return 0.0;
      const size_t k = Bracket(t, tq);
      if (k <= k0) {  // inside the first partial interval
        const double f_ts = (tq - e.Ts_t) / (t[k0 + 1] - e.Ts_t);
        return f_ts * y[k0 + 1];
      }
      return Interpolate(t, y, tq);
    };
    e.DCG_0m = value_at(curve.DCG, t_plate_end);
    const double t_v_end = std::min(t.back(), t_plate_end + 0.5);
    e.Vmax = 0;
    e.Vmax_t = e.Ts_t;
    for (size_t k = k0 + 1; k < n && t[k] <= t_v_end; ++k)
      if (curve.v[k] > e.Vmax) e.Vmax = curve.v[k], e.Vmax_t = t[k];
    e.DCG_min = 0;
    double t_min = e.Ts_t;
    size_t k_min = 0;
    for (size_t k = k0 + 1; k < n && t[k] < t_plate_end; ++k)
      if (curve.DCG[k] < e.DCG_min) e.DCG_min = curve.DCG[k], t_min = t[k], k_min = k;
    if (e.DCG_0m < e.DCG_min) {
      e.DCG_min = e.DCG_0m;
      t_min = t_plate_end;
    } else if (k_min > k0 + 1 && k_min + 1 < n) {
      // The minimum of DCG is where v crosses zero upwards.
      if (curve.v[k_min - 1] < 0 && curve.v[k_min] >= 0) t_min = CrossingTime(t, curve.v, k_min - 1, 0);
      else if (curve.v[k_min] < 0 && curve.v[k_min + 1] >= 0) t_min = CrossingTime(t, curve.v, k_min, 0);
    }
    e.T1 = t_min - t_plate_end;

    // Normalised take-off time: body-weight crossings of the filtered force around the ramp.
    const double w = analysis.weight;
    size_t k = std::min(Bracket(t, e.Ts_t), n - 2);
    if (f[k] >= w) {
      while (k > 0 && f[k] >= w) --k;  // f[k] < w <= f[k+1]
    } else {
      while (k + 1 < n && f[k + 1] < w) ++k;
    }
    e.takeoff_start_t = k + 1 < n ? CrossingTime(t, f, k, w) : kNaN;
    // 100 %: the last fall through body weight before the athlete is gone (a dip below it
    // where the curve's centrifugal load ends is not the end of the take-off).
    e.takeoff_end_t = kNaN;
    for (size_t j = k + 1; j + 1 < n && t[j] <= t_plate_end + 0.5; ++j)
      if (f[j] >= w && f[j + 1] < w) e.takeoff_end_t = CrossingTime(t, f, j, w);
    if (std::isnan(e.takeoff_end_t)) analysis.warnings.push_back("the force never falls back to body weight: no 100 % of the take-off time");
    const double span = e.takeoff_end_t - e.takeoff_start_t;
    for (size_t i = 0; i < n; ++i) curve.takeoff_pct[i] = 100.0 * (t[i] - e.takeoff_start_t) / span;
    analysis.exp2 = e;
  }
  return analysis;
}

}  // namespace skjump
