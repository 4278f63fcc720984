#include "kinematics/derivatives.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "kinematics/gap_filling.h"

namespace skjump {

Derivative FirstDerivative(const std::vector<double>& x, double dt) {
  Derivative d{std::vector<double>(x.size(), std::numeric_limits<double>::quiet_NaN()),
               std::vector<bool>(x.size(), false)};
  for (const SampleRun& run : FiniteRuns(x)) {
    const size_t a = run.begin, b = run.end - 1;  // first and last sample
    if (run.size() < 2) continue;
    if (run.size() == 2) {
      d.values[a] = d.values[b] = (x[b] - x[a]) / dt;
      d.one_sided[a] = d.one_sided[b] = true;
      continue;
    }
    for (size_t i = a + 1; i < b; ++i) d.values[i] = (x[i + 1] - x[i - 1]) / (2 * dt);
    d.values[a] = (-3 * x[a] + 4 * x[a + 1] - x[a + 2]) / (2 * dt);
    d.values[b] = (3 * x[b] - 4 * x[b - 1] + x[b - 2]) / (2 * dt);
    d.one_sided[a] = d.one_sided[b] = true;
  }
  return d;
}

Derivative FirstDerivativeQuadraticEnds(const std::vector<double>& x, double dt, int end_window) {
  Derivative d = FirstDerivative(x, dt);
  if (end_window < 5) return d;
  for (const SampleRun& run : FiniteRuns(x)) {
    const size_t w = std::min(static_cast<size_t>(end_window), run.size());
    if (w < 5) continue;
    // One end at a time; `at(k)` is the k-th sample counted from that end, so the fit is the
    // same code for both and the derivative changes sign at the far end.
    for (const bool far_end : {false, true}) {
      auto at = [&](size_t k) { return x[far_end ? run.end - 1 - k : run.begin + k]; };
      // Least squares x(k) = c0 + c1 k + c2 k^2 about the window's centre, where the normal
      // equations split into (c0, c2) and c1.
      const double centre = (w - 1) / 2.0;
      double s2 = 0, s4 = 0, sy = 0, sy1 = 0, sy2 = 0;
      for (size_t k = 0; k < w; ++k) {
        const double u = k - centre, u2 = u * u;
        s2 += u2;
        s4 += u2 * u2;
        sy += at(k);
        sy1 += u * at(k);
        sy2 += u2 * at(k);
      }
      const double c1 = sy1 / s2;
      const double c2 = (w * sy2 - s2 * sy) / (w * s4 - s2 * s2);
      const double sign = far_end ? -1 : 1;
      for (size_t k = 0; k < w / 2; ++k) {
        const size_t i = far_end ? run.end - 1 - k : run.begin + k;
        d.values[i] = sign * (c1 + 2 * c2 * (k - centre)) / dt;
        d.one_sided[i] = true;
      }
    }
  }
  return d;
}

Derivative SecondDerivative(const std::vector<double>& x, double dt) {
  Derivative d{std::vector<double>(x.size(), std::numeric_limits<double>::quiet_NaN()),
               std::vector<bool>(x.size(), false)};
  const double dt2 = dt * dt;
  for (const SampleRun& run : FiniteRuns(x)) {
    const size_t a = run.begin, b = run.end - 1;
    if (run.size() < 3) continue;
    for (size_t i = a + 1; i < b; ++i) d.values[i] = (x[i + 1] - 2 * x[i] + x[i - 1]) / dt2;
    if (run.size() == 3) {
      d.values[a] = d.values[b] = d.values[a + 1];
    } else {
      d.values[a] = (2 * x[a] - 5 * x[a + 1] + 4 * x[a + 2] - x[a + 3]) / dt2;
      d.values[b] = (2 * x[b] - 5 * x[b - 1] + 4 * x[b - 2] - x[b - 3]) / dt2;
    }
    d.one_sided[a] = d.one_sided[b] = true;
  }
  return d;
}

}  // namespace skjump
