#include "synth/force_truth.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>
#include <stdexcept>

#include "kinematics/butterworth.h"

namespace skjump {
namespace {

constexpr double kDeg = std::numbers::pi / 180.0;
constexpr double kG = 9.81;
const double kNaN = std::numeric_limits<double>::quiet_NaN();

double Interpolate(const std::vector<double>& t, const std::vector<double>& y, double at) {
  const auto it = std::upper_bound(t.begin(), t.end(), at);
  if (it == t.begin()) return y.front();
  if (it == t.end()) return y.back();
  const size_t i = static_cast<size_t>(it - t.begin());
  const double f = (at - t[i - 1]) / (t[i] - t[i - 1]);
  return y[i - 1] + f * (y[i] - y[i - 1]);
}

// Trapezoid integral of the sampled y over [a, b], partial intervals at the ends interpolated.
double Integral(const std::vector<double>& t, const std::vector<double>& y, double a, double b) {
  double sum = 0, prev_t = a, prev_y = Interpolate(t, y, a);
  for (size_t i = 0; i < t.size(); ++i) {
    if (t[i] <= a) continue;
    if (t[i] >= b) break;
    sum += 0.5 * (prev_y + y[i]) * (t[i] - prev_t);
    prev_t = t[i], prev_y = y[i];
  }
  return sum + 0.5 * (prev_y + Interpolate(t, y, b)) * (b - prev_t);
}

const PhotocellEvent& Cell(const ForceRecording& rec, double s) {
  for (const auto& e : rec.photocells)
    if (std::abs(e.s - s) < 1e-9) return e;
  throw std::invalid_argument("synthetic recording has no photocell at " + std::to_string(s) + " m");
}

struct Windows {
  double t10 = 0, t62 = 0, t6 = 0, t0 = 0;
  double s10 = 0, s6 = 0, s_curve_end = 0;
};

Windows FindWindows(const SynthMotion& motion, const ForceRecording& rec) {
  const InrunProfile& hill = motion.hill();
  Windows w;
  w.s10 = hill.plate_start();
  w.s6 = 6;
  for (const auto& e : rec.photocells)  // the photocell nearest the curve's end on the table side
    if (e.s < hill.pieces().back().s_from && e.s > 0) w.s6 = e.s;
  w.s_curve_end = hill.pieces().back().s_from;
  w.t10 = Cell(rec, w.s10).cut;
  w.t6 = Cell(rec, w.s6).cut;
  w.t0 = Cell(rec, 0).cut;
  w.t62 = motion.TimeAnkleReachesX(hill.SurfacePoint(w.s_curve_end).x());
  return w;
}

// Maximum of y/m over samples with t in [a, b].
double PeakPerMass(const std::vector<double>& t, const std::vector<double>& y, double a, double b, double m) {
  double best = -std::numeric_limits<double>::infinity();
  for (size_t i = 0; i < t.size(); ++i)
    if (t[i] >= a && t[i] <= b) best = std::max(best, y[i] / m);
  return best;
}

void Experiment1(const std::vector<double>& t, const std::vector<double>& f, double a, double b, double m,
                 ForceMetrics& out) {
  double sum = 0;
  int count = 0;
  for (size_t i = 0; i < t.size(); ++i)
    if (t[i] >= a && t[i] <= b) sum += f[i], ++count;
  out.F_mean_6_0 = count ? sum / count / m : kNaN;
  out.Fz_peak = PeakPerMass(t, f, a, b, m);
  std::vector<double> excess(f.size());
  for (size_t i = 0; i < f.size(); ++i) excess[i] = f[i] / m - kG;
  out.I_6_0 = Integral(t, excess, a, b);
}

}  // namespace

ForceMetrics PhysicalForceMetrics(const SynthMotion& motion, const ForceRecording& rec) {
  const Windows w = FindWindows(motion, rec);
  const double m = motion.mass();
  ForceMetrics out;
  out.Fmax1 = PeakPerMass(rec.t, rec.Fa_clean, w.t10, w.t62, m);
  out.Fmax2 = PeakPerMass(rec.t, rec.Fa_clean, w.t62, w.t0, m);
  out.F2_F1 = out.Fmax2 / out.Fmax1;
  out.Vmax = motion.push().MaxVelocity();
  // The loading ramp's inflection: zero of the second derivative of the noise-free plate force.
  auto load = [&](double t) { return motion.PlateFraction(t) * motion.ContactForce(t); };
  auto curvature = [&](double t) {
    const double d = 1e-5;
    return (load(t + d) - 2 * load(t) + load(t - d)) / (d * d);
  };
  const double ramp = motion.settings().load_ramp;
  double lo = motion.LoadArrival() + 0.3 * ramp, hi = motion.LoadArrival() + 0.97 * ramp;
  for (int i = 0; i < 80; ++i) {
    const double mid = 0.5 * (lo + hi);
    (curvature(mid) > 0 ? lo : hi) = mid;
  }
  out.Ts_t = 0.5 * (lo + hi);
  out.Ts_s = motion.AnkleS(out.Ts_t);
  // Displacement normal to the in-run since Ts; its minimum (the latest instant at it).
  const double h_ts = motion.NormalHeight(out.Ts_t);
  const TakeoffPush& push = motion.push();
  double t_min = push.parameters().t_hold, dcg_min = 0;
  const int n = 20000;
  double prev_v = 0;
  for (int i = 1; i <= n; ++i) {
    const double t = push.parameters().t_hold + (0 - push.parameters().t_hold) * i / n;
    const double v = push.Velocity(t);
    if (prev_v < 0 && v >= 0) {  // a dip ends: refine the zero of h'
      double a = t - (0 - push.parameters().t_hold) / n, b = t;
      for (int k = 0; k < 80; ++k) {
        const double mid = 0.5 * (a + b);
        (push.Velocity(mid) < 0 ? a : b) = mid;
      }
      const double d = motion.NormalHeight(0.5 * (a + b)) - h_ts;
      if (d < dcg_min) dcg_min = d, t_min = 0.5 * (a + b);
    }
    prev_v = v;
  }
  out.DCG_min = dcg_min;
  out.T1 = t_min - w.t0;
  out.DCG_0m = motion.NormalHeight(w.t0) - h_ts;
  Experiment1(rec.t, rec.Fa_clean, w.t6, w.t0, m, out);
  return out;
}

ForceMetrics MethodForceMetrics(const SynthMotion& motion, const ForceRecording& rec, const ForceMethodSettings& s) {
  const InrunProfile& hill = motion.hill();
  const Windows w = FindWindows(motion, rec);
  const double m = motion.mass(), fs = rec.sample_rate, dt = 1.0 / fs;
  const std::vector<double> f20 = FiltFilt(ButterworthLowPass(s.order, s.cutoff, fs), rec.Fa_clean);
  const std::vector<double> f50 = FiltFilt(ButterworthLowPass(s.order, s.cutoff_exp1, fs), rec.Fa_clean);
  const size_t n = rec.t.size();
  ForceMetrics out;
  out.Fmax1 = PeakPerMass(rec.t, f20, w.t10, w.t62, m);
  out.Fmax2 = PeakPerMass(rec.t, f20, w.t62, w.t0, m);
  out.F2_F1 = out.Fmax2 / out.Fmax1;

  // Ts: the inflection of the filtered loading ramp after the 10 m photocell, i.e. where the
  // rising force is steepest (zero of the second central difference, interpolated).
  size_t i10 = 0;
  while (i10 < n && rec.t[i10] < w.t10) ++i10;
  const size_t i_end = std::min(n - 2, i10 + static_cast<size_t>(0.08 * fs));
  size_t steepest = std::max<size_t>(i10, 1);
  for (size_t i = std::max<size_t>(i10, 1); i <= i_end; ++i)
    if (f20[i + 1] - f20[i - 1] > f20[steepest + 1] - f20[steepest - 1]) steepest = i;
  auto d2 = [&](size_t i) { return f20[i + 1] - 2 * f20[i] + f20[i - 1]; };
  size_t a = steepest, b = steepest;
  if (d2(steepest) > 0) {
    while (b + 2 < n && d2(b) > 0) ++b;
    a = b - 1;
  } else {
    while (a > 1 && d2(a) <= 0) --a;
    b = a + 1;
  }
  const double da = d2(a), db = d2(b);
  out.Ts_t = rec.t[a] + (da == db ? 0.0 : da / (da - db)) * dt;
  out.Ts_s = motion.AnkleS(out.Ts_t);

  // Net force per unit mass from Ts to the 0 m photocell, on the samples between.
  const double v_curve = (w.s10 - w.s6) / (w.t6 - w.t10);
  std::vector<double> tt, acc;
  for (size_t i = 0; i < n; ++i) {
    if (rec.t[i] < out.Ts_t - dt || rec.t[i] > w.t0 + dt) continue;
    const double s_ankle = motion.AnkleS(std::min(rec.t[i], w.t0));
    const double r = rec.t[i] < w.t62 ? hill.Radius(s_ankle) : std::numeric_limits<double>::infinity();
    const double centrifugal = std::isfinite(r) ? v_curve * v_curve / r : 0.0;
    tt.push_back(rec.t[i]);
    acc.push_back(f20[i] / m - kG * std::cos(hill.SlopeDeg(s_ankle) * kDeg) - centrifugal);
  }
  // v(t) and DCG(t) from Ts (v(Ts) = 0), trapezoids, evaluated at the samples and at t0.
  std::vector<double> times = {out.Ts_t};
  for (double t : tt)
    if (t > out.Ts_t && t < w.t0) times.push_back(t);
  times.push_back(w.t0);
  std::vector<double> v(times.size(), 0), d(times.size(), 0);
  for (size_t i = 1; i < times.size(); ++i) {
    const double h = times[i] - times[i - 1];
    v[i] = v[i - 1] + 0.5 * h * (Interpolate(tt, acc, times[i - 1]) + Interpolate(tt, acc, times[i]));
    d[i] = d[i - 1] + 0.5 * h * (v[i - 1] + v[i]);
  }
  out.Vmax = *std::max_element(v.begin(), v.end());
  size_t i_min = 0;
  for (size_t i = 0; i < d.size(); ++i)
    if (d[i] <= d[i_min]) i_min = i;
  out.DCG_min = d[i_min];
  out.T1 = times[i_min] - w.t0;
  out.DCG_0m = d.back();
  Experiment1(rec.t, f50, w.t6, w.t0, m, out);
  return out;
}

std::vector<double> IntegratedTruthNetForce(const SynthMotion& motion, const ForceRecording& rec, double from) {
  const InrunProfile& hill = motion.hill();
  const double m = motion.mass();
  std::vector<double> out(rec.t.size(), kNaN);
  double v = 0, prev_t = from, prev_a = kNaN;
  auto net = [&](size_t i) {
    const double t = rec.t[i];
    const double s = motion.CogAlongTrack(t);
    const double r = hill.Radius(s), speed = motion.CogTrackSpeed(t);
    return rec.Fa_clean[i] / m - kG * std::cos(hill.SlopeDeg(s) * kDeg) - (std::isfinite(r) ? speed * speed / r : 0.0);
  };
  for (size_t i = 1; i < rec.t.size(); ++i) {
    if (rec.t[i] <= from || rec.t[i] >= 0) continue;
    if (std::isnan(prev_a)) {  // the partial first interval, the net force interpolated at `from`
      const double f = (from - rec.t[i - 1]) / (rec.t[i] - rec.t[i - 1]);
      prev_a = net(i - 1) + f * (net(i) - net(i - 1));
    }
    const double a = net(i);
    v += 0.5 * (prev_a + a) * (rec.t[i] - prev_t);
    out[i] = v;
    prev_t = rec.t[i], prev_a = a;
  }
  return out;
}

Json ForceMetricsToJson(const ForceMetrics& f) {
  return {{"Fmax1", f.Fmax1},   {"Fmax2", f.Fmax2}, {"F2_F1", f.F2_F1},           {"Vmax", f.Vmax},
          {"DCG_min", f.DCG_min}, {"T1", f.T1},     {"DCG_0m", f.DCG_0m},         {"Ts_s", f.Ts_s},
          {"Ts_t", f.Ts_t},     {"F_mean_6_0", f.F_mean_6_0}, {"Fz_peak", f.Fz_peak}, {"I_6_0", f.I_6_0}};
}

}  // namespace skjump
