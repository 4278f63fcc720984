#include "synth/force_recording.h"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <random>

#include "core/csv.h"
#include "core/error.h"

namespace skjump {
namespace {

constexpr double kTwoPi = 2 * std::numbers::pi;

std::string PhotocellName(double s) {
  const double rounded = std::round(s);
  if (std::abs(rounded - s) < 1e-9) return "pc" + std::to_string(static_cast<int>(rounded));
  std::string text = FormatNumber(s);
  std::replace(text.begin(), text.end(), '.', '_');
  return "pc" + text;
}

// 0 -> 1 linearly over `width` centred on `at`.
double Ramp(double t, double at, double width) { return std::clamp((t - at) / width + 0.5, 0.0, 1.0); }

}  // namespace

ForceRecording RecordForce(const SynthMotion& motion, const ForceRecordingSettings& c) {
  const InrunProfile& hill = motion.hill();
  ForceRecording rec;
  rec.sample_rate = c.sample_rate;
  std::vector<double> cells = hill.Photocells("experiment_2");
  std::sort(cells.begin(), cells.end(), std::greater<>());
  bool has_trigger = false;
  for (double s : cells) {
    PhotocellEvent event;
    event.name = PhotocellName(s);
    event.s = s;
    const double x = hill.SurfacePoint(s).x();
    event.cut = s == 0 ? 0.0 : motion.TimeAnkleReachesX(x);
    event.release = motion.TimeAnkleReachesX(x + c.hold_distance);
    if (!std::isfinite(event.cut) || !std::isfinite(event.release))
      throw UsageError("the synthetic motion does not pass the photocell at " + FormatNumber(s) + " m");
    rec.photocells.push_back(event);
    if (std::abs(s - c.trigger_photocell) < 1e-9) has_trigger = true, rec.trigger_time = event.cut;
  }
  if (!has_trigger)
    throw UsageError("--trigger-photocell " + FormatNumber(c.trigger_photocell) + " is not one of the hill's photocells");
  rec.start = rec.trigger_time - c.pre_trigger;
  if (rec.start < motion.t_begin())
    throw UsageError("the recording would start before the synthetic motion does; use a later trigger photocell");
  const double end = std::min(c.post_edge, motion.t_end());
  const int n = static_cast<int>(std::floor((end - rec.start) * c.sample_rate)) + 1;

  std::mt19937_64 rng(c.seed * 0x9E3779B97F4A7C15ULL + 17);
  std::normal_distribution<double> gauss(0.0, 1.0);
  std::uniform_real_distribution<double> uniform(0.0, 1.0);
  // Ski vibration: a decaying mode excited as the skis come onto the plate, and a steady chatter
  // while they run on it (frequencies and phases drawn from the seed, all above the 20 Hz cutoff).
  const double mode_f = 32 + 12 * uniform(rng), mode_phase = kTwoPi * uniform(rng), mode_tau = 0.04;
  const double chatter_f = 48 + 20 * uniform(rng), chatter_phase = kTwoPi * uniform(rng);
  const double mode_amplitude = 0.04, chatter_amplitude = 12.0;  // share of the load, N

  rec.t.resize(n);
  rec.Fa.resize(n);
  rec.Fa_clean.resize(n);
  rec.volts.assign(rec.photocells.size(), std::vector<double>(n));
  const double t_load = motion.LoadArrival();
  for (int i = 0; i < n; ++i) {
    const double t = rec.start + i / c.sample_rate;
    rec.t[i] = t;
    const double share = motion.PlateFraction(t);
    const double clean = share * motion.ContactForce(t);
    double vibration = 0;
    if (c.vibration && share > 0 && t < 0) {
      const double since = t - t_load;
      vibration = clean * mode_amplitude * std::exp(-since / mode_tau) * std::sin(kTwoPi * mode_f * since + mode_phase) +
                  share * chatter_amplitude * std::sin(kTwoPi * chatter_f * t + chatter_phase);
    }
    rec.Fa_clean[i] = clean;
    rec.Fa[i] = clean + vibration + c.load_cell_noise * gauss(rng);
    for (size_t k = 0; k < rec.photocells.size(); ++k) {
      const PhotocellEvent& e = rec.photocells[k];
      const double cut = Ramp(t, e.cut, c.edge_time) - Ramp(t, e.release, c.edge_time);
      rec.volts[k][i] = c.photocell_idle + (c.photocell_cut - c.photocell_idle) * cut + c.photocell_noise * gauss(rng);
    }
  }
  return rec;
}

std::string ForceRecording::CsvText() const {
  std::vector<std::string> header = {"t", "Fa"};
  for (const auto& e : photocells) header.push_back(e.name);
  CsvWriter writer(header);
  std::vector<double> row(header.size());
  for (size_t i = 0; i < t.size(); ++i) {
    row[0] = static_cast<double>(i) / sample_rate;
    row[1] = Fa[i];
    for (size_t k = 0; k < photocells.size(); ++k) row[2 + k] = volts[k][i];
    writer.AddRow(row);
  }
  return writer.ToString();
}

}  // namespace skjump
