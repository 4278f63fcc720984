#include "kinematics/gap_filling.h"

#include <cmath>

namespace skjump {

std::vector<SampleRun> FiniteRuns(const std::vector<double>& x) {
  std::vector<SampleRun> runs;
  size_t i = 0;
  while (i < x.size()) {
    while (i < x.size() && !std::isfinite(x[i])) ++i;
    if (i == x.size()) break;
    SampleRun run{i, i};
    while (i < x.size() && std::isfinite(x[i])) ++i;
    run.end = i;
    runs.push_back(run);
  }
  return runs;
}

namespace {

// Lagrange polynomial through (xs, ys) evaluated at t.
double Lagrange(const std::vector<double>& xs, const std::vector<double>& ys, double t) {
  double sum = 0;
  for (size_t i = 0; i < xs.size(); ++i) {
    double term = ys[i];
    for (size_t j = 0; j < xs.size(); ++j)
      if (j != i) term *= (t - xs[j]) / (xs[i] - xs[j]);
    sum += term;
  }
  return sum;
}

}  // namespace

GapFilling FillShortGaps(const std::vector<double>& x, int max_gap) {
  GapFilling result{x, {}};
  const std::vector<SampleRun> runs = FiniteRuns(x);
  for (size_t r = 0; r + 1 < runs.size(); ++r) {
    SampleGap gap{runs[r].end, runs[r + 1].begin, false};
    if (max_gap > 0 && gap.size() <= static_cast<size_t>(max_gap)) {
      // Two support points on each side where the runs have them.
      std::vector<double> xs, ys;
      const size_t left = runs[r].size() >= 2 ? 2 : 1;
      const size_t right = runs[r + 1].size() >= 2 ? 2 : 1;
      for (size_t k = left; k >= 1; --k) {
        xs.push_back(static_cast<double>(gap.begin - k));
        ys.push_back(x[gap.begin - k]);
      }
      for (size_t k = 0; k < right; ++k) {
        xs.push_back(static_cast<double>(gap.end + k));
        ys.push_back(x[gap.end + k]);
      }
      for (size_t i = gap.begin; i < gap.end; ++i) result.values[i] = Lagrange(xs, ys, static_cast<double>(i));
      gap.filled = true;
    }
    result.gaps.push_back(gap);
  }
  return result;
}

}  // namespace skjump
