#pragma once
// Zero-lag Butterworth low-pass filtering (docs/filtering.md §1), written to give the same numbers as
// scipy.signal.butter + scipy.signal.filtfilt (checked to 1e-9 against vectors made by
// tests/data/kinematics/make_filter_vectors.py).
#include <vector>

namespace skjump {

// Transfer function b(z)/a(z), highest power first, a[0] = 1 (scipy's (b, a)).
struct ButterworthCoefficients {
  std::vector<double> b, a;
};

// scipy.signal.butter(order, cutoff_hz / (fs/2)) low-pass, digital, via the bilinear transform
// with pre-warping. Throws std::invalid_argument unless order >= 1 and 0 < cutoff < fs/2.
ButterworthCoefficients ButterworthLowPass(int order, double cutoff_hz, double sample_rate_hz);

// Per-pass cutoff that puts the -3 dB point of the forward-backward (two-pass) filter at
// `cutoff_hz` (Winter's correction): f_pass = (fs/pi) atan(tan(pi fc/fs) / C) with
// C = (2^(1/2) - 1)^(1/(2 order)); for order 2, C = (sqrt(2)-1)^(1/4) = 0.802 (docs/filtering.md §3).
// Throws std::invalid_argument when the corrected cutoff reaches fs/2.
double DualPassCorrectedCutoff(double cutoff_hz, double sample_rate_hz, int order = 2);

// Number of samples filtfilt pads on each side: 3 * max(len(a), len(b)) (scipy's default).
int FiltFiltPadLength(const ButterworthCoefficients& c);

// scipy.signal.filtfilt(b, a, x) with its defaults: odd extension of padlen samples at both
// ends, lfilter_zi initial conditions scaled by the first sample of each pass.
// Throws std::invalid_argument when x has no more than padlen samples (scipy's ValueError);
// NaNs are not handled here (filter contiguous runs; see kinematics/gap_filling.h).
std::vector<double> FiltFilt(const ButterworthCoefficients& c, const std::vector<double>& x);
// The same with scipy's `padlen` argument (0 <= padlen < x.size()).
std::vector<double> FiltFilt(const ButterworthCoefficients& c, const std::vector<double>& x, int padlen);
// The forward-backward passes on a signal already extended by `pad` samples at each end (any
// extension, e.g. kinematics/zero_lag_filter.h); returns the len - 2 pad samples in between.
std::vector<double> FiltFiltExtended(const ButterworthCoefficients& c, std::vector<double> extended, int pad);

// One direct-form-II-transposed pass (scipy.signal.lfilter(b, a, x, zi=zi)); `zi` is updated
// to the final state. Exposed for tests and for single-pass (causal) use.
std::vector<double> LFilter(const ButterworthCoefficients& c, const std::vector<double>& x, std::vector<double>& zi);

// scipy.signal.lfilter_zi(b, a): the steady-state state for a unit step input.
std::vector<double> LFilterZi(const ButterworthCoefficients& c);

}  // namespace skjump
