#pragma once
// Derivatives of uniformly sampled (filtered) series by finite differences (docs/filtering.md §4).
// Each contiguous run of finite samples is differentiated on its own: central differences
// inside, second-order one-sided differences at the run's two ends (flagged, since they are
// less accurate and more sensitive to the filter's edge behaviour).
#include <vector>

namespace skjump {

struct Derivative {
  std::vector<double> values;   // NaN where the series is missing or the run is too short
  std::vector<bool> one_sided;  // true where a one-sided difference was used
};

// dx/dt: (x[i+1] - x[i-1]) / 2dt inside; (-3x0 + 4x1 - x2) / 2dt at the ends (two-sample runs:
// the plain difference; single samples: NaN).
Derivative FirstDerivative(const std::vector<double>& x, double dt);

// dx/dt like FirstDerivative, except within end_window / 2 samples of a run's ends: there the
// derivative of the least-squares quadratic through the run's first (last) end_window samples
// (Savitzky-Golay's end treatment, as scipy.signal.savgol_filter(x, end_window, 2, deriv=1,
// mode='interp')), all flagged one-sided. For series that are near-parabolic over the window,
// such as the CoG in flight, where a three-point difference at the end amplifies the noise of
// the end samples. A run shorter than end_window is fitted whole; end_window < 5 gives
// FirstDerivative.
Derivative FirstDerivativeQuadraticEnds(const std::vector<double>& x, double dt, int end_window);

// d2x/dt2: (x[i+1] - 2x[i] + x[i-1]) / dt^2 inside; (2x0 - 5x1 + 4x2 - x3) / dt^2 at the ends
// (runs of three: the central value at both ends; shorter runs: NaN).
Derivative SecondDerivative(const std::vector<double>& x, double dt);

}  // namespace skjump
