#pragma once
// Winter's residual analysis (Winter 1990, section 2.2.4.4): the cutoff at which the residual
// between the raw and the filtered signal stops being signal distortion and becomes noise.
//
// R(fc) = sqrt(mean((x - filtfilt_fc(x))^2)) is computed on a grid of cutoffs. At high cutoffs
// only noise is removed and R falls linearly with fc; the straight line fitted there,
// extrapolated to fc = 0, estimates the noise RMS `a`. The chosen cutoff is where R(fc) comes
// down to `a` (interpolated between grid points): below it the filter starts taking signal.
#include <utility>
#include <vector>

#include "kinematics/zero_lag_filter.h"

namespace skjump {

struct ResidualAnalysisOptions {
  double min_hz = 0.5;        // lowest cutoff tried
  double step_hz = 0.1;       // grid spacing
  double max_fraction = 0.25;  // highest cutoff tried, as a fraction of the sample rate
  double noise_from_fraction = 0.125;  // the line is fitted to R on [this x fs, max_fraction x fs]
  int order = 2;
  bool dual_pass_correction = false;  // evaluate the corrected filter (fc = overall -3 dB point)
  EdgeHandling edge = EdgeHandling::kQuadratic;
};

struct ResidualAnalysis {
  double cutoff_hz = 0;  // the chosen cutoff (overall, before any dual-pass correction)
  double noise_rms = 0;  // the line's intercept a (same unit as the signal)
  double slope = 0;      // of the fitted line, unit per Hz
  bool reached = true;   // false: R stayed above a on the whole grid (cutoff_hz = highest tried)
  std::vector<double> frequencies, residuals;  // the residual curve
};

// Residual analysis over one or more runs of one coordinate (each run filtered on its own, the
// squared residuals pooled). Runs too short to filter are ignored; throws std::invalid_argument
// when none is long enough or the options are out of range.
// The cutoffs the residual analysis cannot tell from its choice: where the residual curve lies
// within `tolerance` (relative) of the noise level a, i.e. R(fc) between (1 + tolerance) a and
// (1 - tolerance) a. Returns {low, high} in Hz (the grid's ends where the curve stays inside).
std::pair<double, double> PlausibleCutoffRange(const ResidualAnalysis& analysis, double tolerance = 0.1);

ResidualAnalysis WinterResidualAnalysis(const std::vector<std::vector<double>>& runs, double sample_rate_hz,
                                        const ResidualAnalysisOptions& options = {});

}  // namespace skjump
