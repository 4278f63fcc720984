#pragma once
// The force metrics of docs/force_metrics.md for a synthetic trial, twice:
//  - physical: from the generated motion itself (the true maximum CoG velocity normal to the
//    in-run, the true displacement, the noise-free force's maxima without filtering, the exact
//    inflection of the loading ramp);
//  - method: the study's procedure (docs/force_metrics.md) applied to the noise-free recording (Fa_clean), written
//    here independently of sync/: 2nd-order Butterworth zero-lag at 20 Hz (50 Hz for the
//    experiment-1 window metrics, docs/filtering.md §1), Ts = the inflection of the filtered loading
//    ramp after the 10 m photocell, F = Fa - m g cos(slope(s)) - m v^2/r on the curve
//    (F = Fa - m g cos(slope) on the table) with s(t) the ankle's true along-track position and
//    v the photocell speed over the curve, (10 - 6) m / (t6 - t10), integrated (trapezoids)
//    from Ts with v(Ts) = 0 up to the 0 m photocell.
// The difference between the two measures the method (docs/force_metrics.md §8: the ramp's missed deficit, the
// filter's smoothing of the centrifugal step); implementations of the method are held to the
// method values.
#include <string>
#include <vector>

#include "core/json_file.h"
#include "synth/force_recording.h"
#include "synth/motion_model.h"

namespace skjump {

struct ForceMetrics {
  double Fmax1 = 0, Fmax2 = 0, F2_F1 = 0;  // N/kg
  double Vmax = 0;                         // m/s
  double DCG_min = 0, T1 = 0, DCG_0m = 0;  // m, s, m
  double Ts_s = 0, Ts_t = 0;               // m before the edge, s (trial clock)
  double F_mean_6_0 = 0, Fz_peak = 0, I_6_0 = 0;  // N/kg, N/kg, N s/kg (= m/s)
};

struct ForceMethodSettings {
  int order = 2;
  double cutoff = 20;        // Hz, experiment 2 (take-off study)
  double cutoff_exp1 = 50;   // Hz, experiment 1 (competition study) window metrics
};

ForceMetrics PhysicalForceMetrics(const SynthMotion& motion, const ForceRecording& recording);
ForceMetrics MethodForceMetrics(const SynthMotion& motion, const ForceRecording& recording,
                                const ForceMethodSettings& settings = {});

Json ForceMetricsToJson(const ForceMetrics& metrics);

// The truth net force per unit mass at the recording's samples: Fa_clean/m - g cos(slope(s_c))
// - v^2/r(s_c) with the CoG's own track coordinates (the generator's model), integrated from
// `from` (trapezoids): the CoG normal velocity the recording implies. For self-consistency tests.
std::vector<double> IntegratedTruthNetForce(const SynthMotion& motion, const ForceRecording& recording, double from);

}  // namespace skjump
