#pragma once
// Force-plate analysis of the take-off (docs/force_metrics.md; thesis 2.2.4 and 3.2.3.a,
// equations 1 and 2): photocell instants, in-run speeds, the along-track position s(t), the net force
// the athlete produces and every metric of both experiments of the study.
//
// Time base: t = 0 at the 0 m photocell (its cut edge by default); the recorder clock is kept as
// `recorder_time_of_pc0` + t. Forces per kg are per kg of the athlete's total mass with all
// equipment (Athlete::total_mass), the study's N/kgBw.
//
// The method, step by step (every choice the study leaves open is stated here):
//  1. Photocells: sync/photocells.h on every pc<s> channel; each must switch.
//  2. s(t): sync/track_position.h (constant speed between photocells).
//  3. Fa is low-passed with a 2nd-order Butterworth run forward and backward (scipy filtfilt
//     edges): 50 Hz for experiment 1, 20 Hz for experiment 2 (options).
//  4. Net force F = Fa_f - m g cos(slope(s)) - m v(t)^2 / r(s), the last term only where the
//     in-run is curved (the hill file's arcs); v(t) is the in-run speed of the photocell segment
//     holding t; g = 9.81.
//  5. Experiment 1, between the 6 m and 0 m photocells on Fa_f (50 Hz): F_mean_6_0 = mean of
//     the samples of Fa_f / m, Fz_peak = their maximum, I_6_0 = integral of (Fa_f - m g) dt / m
//     (trapezoids, end points interpolated).
//  6. Experiment 2 on Fa_f (20 Hz): Fmax1 = max Fa_f / m over the samples while s is on the
//     plate's curved part ([10, 6.2] at Hakuba), Fmax2 = over the straight part ([6.2, 0]),
//     F2_F1 = Fmax2/Fmax1.
//     Ts: on the initial loading ramp (the first rise of Fa_f through half the curve-part
//     median after 0.1 s before the plate-start photocell), the steepest point (maximum of the
//     central-difference dFa_f/dt), refined to the zero of the central second difference
//     (linear interpolation between samples). v(t) = integral of F/m from Ts with v(Ts) = 0,
//     DCG(t) = integral of v from Ts (trapezoids from the sub-sample Ts). Vmax = max v from Ts
//     until 0.5 s after the 0 m photocell (v only falls once the athlete has left the plate);
//     DCG_min = min DCG between Ts and the 0 m photocell, T1 its time (the upward zero crossing
//     of v, interpolated; negative before the edge), DCG_0m = DCG at the 0 m photocell.
//  7. Normalised take-off time: 0 % where Fa_f rises through the body weight m g on the
//     loading ramp (the crossing next to Ts), 100 % where it falls back through it for the
//     last time (the unloading at the edge, within 0.5 s after the 0 m photocell; a dip below
//     body weight where the curve's centrifugal load ends does not count).
//     Relative force curve (Fa_f - m g) / m with the centrifugal reference v^2 / r.
#include <optional>
#include <string>
#include <vector>

#include "core/athlete.h"
#include "core/inrun_profile.h"
#include "sync/analog_recording.h"
#include "sync/photocells.h"
#include "sync/track_position.h"

namespace skjump {

enum class ForceProtocol { kExperiment1, kExperiment2, kBoth };

// "exp1" / "experiment_1", "exp2" / "experiment_2", "both"; throws UsageError otherwise.
ForceProtocol ParseForceProtocol(const std::string& text);
std::string ToString(ForceProtocol protocol);

struct ForceOptions {
  ForceProtocol protocol = ForceProtocol::kBoth;
  double cutoff_exp1 = 50;  // Hz, experiment 1 (competition study)
  double cutoff_exp2 = 20;  // Hz, experiment 2 (take-off study)
  int filter_order = 2;
  bool dual_pass_correction = false;  // raise the per-pass cutoff so the two-pass -3 dB is the cutoff
  PhotocellOptions photocells;
  double g = 9.81;
};

// Experiment 1 (competition study, thesis 2.2.4): the 6 m to 0 m window.
struct Experiment1Metrics {
  double F_mean_6_0 = 0;  // N/kgBw
  double Fz_peak = 0;     // N/kgBw
  double Fz_peak_t = 0;   // s
  double I_6_0 = 0;       // N s/kgBw
  double t_from = 0, t_to = 0;  // s, the window (6 m and 0 m photocells)
  double cutoff = 0;            // Hz
};

// Experiment 2 (take-off study, thesis 3.2.3.a).
struct Experiment2Metrics {
  double Fmax1 = 0, Fmax1_t = 0, Fmax1_s = 0;  // N/kgBw on the curved part, its time and s
  double Fmax2 = 0, Fmax2_t = 0, Fmax2_s = 0;  // on the straight part
  double F2_F1 = 0;
  double Vmax = 0, Vmax_t = 0;       // m/s, normal CoG velocity from Ts
  double DCG_min = 0, T1 = 0;        // m, s (T1 = time of DCG_min minus the 0 m photocell time)
  double DCG_0m = 0;                 // m
  double Ts_s = 0, Ts_t = 0;         // m before the edge, s
  double curve_from = 0, curve_to = 0;        // s range of the curved part (Fmax1)
  double straight_from = 0, straight_to = 0;  // s range of the straight part (Fmax2)
  double centrifugal_reference = 0;  // N/kg, v^2/r at the middle of the curved part
  double takeoff_start_t = 0;        // s, 0 % of the normalised take-off time
  double takeoff_end_t = 0;          // s, 100 %
  double cutoff = 0;                 // Hz
};

// Per-sample series on the trial time base (the curve of experiment 2's filter, or of
// experiment 1's when only that is asked for). NaN where not defined.
struct ForceCurve {
  double cutoff = 0;
  std::vector<double> t;            // s, trial base (0 at the 0 m photocell)
  std::vector<double> s;            // m before the edge (extrapolated off the photocells)
  std::vector<double> speed;        // m/s, in-run speed
  std::vector<double> Fa;           // N, as recorded (after units and factors)
  std::vector<double> Fa_filtered;  // N
  std::vector<double> F;            // N, net force (equations 1 and 2)
  std::vector<double> F_rel;        // N/kg, (Fa_filtered - m g) / m
  std::vector<double> centrifugal;  // N/kg, v^2/r where the in-run is curved, else 0
  std::vector<double> v;            // m/s, normal CoG velocity (from Ts; NaN before)
  std::vector<double> DCG;          // m, normal CoG displacement (from Ts; NaN before)
  std::vector<double> takeoff_pct;  // %, normalised take-off time
};

struct ForceAnalysis {
  ForceProtocol protocol = ForceProtocol::kBoth;
  double mass = 0;    // kg, total with equipment
  double weight = 0;  // N, m g
  double sample_rate = 0;
  double recorder_time_of_pc0 = 0;     // s on the recorder's clock
  std::vector<PhotocellChannel> channels;   // detection details, recorder clock
  std::vector<PhotocellTime> photocells;    // trial base, uphill first
  std::vector<SegmentSpeed> speeds;         // trial base
  std::optional<Experiment1Metrics> exp1;
  std::optional<Experiment2Metrics> exp2;
  ForceCurve curve;
  std::vector<std::string> warnings;

  // Trial-base time of a photocell by name ("pc12"); NaN when absent.
  double PhotocellTimeOf(const std::string& name) const;
};

// The whole analysis of one recording. Throws InputError (naming recording.source) when the
// 0 m photocell or another needed one is missing or never switches, when the force looks like
// volts (peak under half the body weight) or is negative beyond noise, or when the recording is
// too short; UsageError for a cutoff at or above the Nyquist frequency.
ForceAnalysis AnalyzeForce(const AnalogRecording& recording, const Athlete& athlete, const InrunProfile& profile,
                           const ForceOptions& options);

}  // namespace skjump
