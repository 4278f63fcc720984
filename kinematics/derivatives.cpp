#include "kinematics/derivatives.h"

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
