#pragma once
// The zero-lag low-pass used on landmark coordinates: Butterworth forward and backward, with a
// choice of how the ends of a run are extended before filtering.
//
// Why not only scipy's default: filtfilt pads just 3 x (order + 1) samples by odd reflection and
// starts each pass from a constant-input steady state. A landmark moving at 25 m/s is a ramp, so
// the start-up transient is still running when the real samples begin: at 6 Hz / 240 fps the
// error at the ends of a run is 2.6 to 18 cm on a pure ramp (the transient needs ~4 fs/fc
// samples to die). A longer odd extension removes that for straight lines; extrapolating the
// quadratic fitted to the end samples is exact for lines and parabolas (flight) as well.
// Measured (kinematics/zero_lag_filter_test.cpp, 120 frames at 240 fps, 6 Hz, 3 mm noise, RMS
// over the 20 end samples of each side): scipy 48 mm, long odd extension 2.1 mm, quadratic 0.9 mm.
#include <vector>

namespace skjump {

enum class EdgeHandling {
  kScipy,      // scipy.signal.filtfilt defaults: odd extension, padlen 3 x max(len(a), len(b))
  kOdd,        // odd extension over ceil(4 fs / f_pass) samples (at most len - 1)
  kQuadratic,  // quadratic fitted to the ceil(0.6 fs / f_pass) end samples, extrapolated over 4 fs / f_pass
};

const char* EdgeHandlingName(EdgeHandling edge);  // "scipy", "odd", "quadratic"

// Shortest run that is filtered: more than scipy's padlen, 3 x (order + 1) (whatever the edge
// handling, so that a run is never mostly extrapolation).
int MinimumFilterRun(int order);

// Low-pass of one run of finite samples at per-pass cutoff `per_pass_hz`. Throws
// std::invalid_argument when x is shorter than MinimumFilterRun(order).
std::vector<double> ZeroLagLowPass(const std::vector<double>& x, int order, double per_pass_hz, double sample_rate_hz,
                                   EdgeHandling edge);

}  // namespace skjump
