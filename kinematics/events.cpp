#include "kinematics/events.h"

#include <cmath>
#include <limits>

namespace skjump {
namespace {

bool Finite(const std::vector<double>& x, long i) {
  return i >= 0 && i < static_cast<long>(x.size()) && std::isfinite(x[i]);
}

// Cubic through (-1, p0), (0, p1), (1, p2), (2, p3) at u in [0, 1].
double Cubic(double p0, double p1, double p2, double p3, double u) {
  const double l0 = -u * (u - 1) * (u - 2) / 6;
  const double l1 = (u + 1) * (u - 1) * (u - 2) / 2;
  const double l2 = -(u + 1) * u * (u - 2) / 2;
  const double l3 = (u + 1) * u * (u - 1) / 6;
  return l0 * p0 + l1 * p1 + l2 * p2 + l3 * p3;
}

// The quadratic through (0, p0), (1, p1), (2, p2) at u (here u < 0: beyond p0).
double Quadratic(double p0, double p1, double p2, double u) {
  return p0 * (u - 1) * (u - 2) / 2 - p1 * u * (u - 2) + p2 * u * (u - 1) / 2;
}

// x at `index` within `reach` outside a run's ends, or NaN.
double ExtrapolateNear(const std::vector<double>& x, double index, double reach) {
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const long first = static_cast<long>(std::ceil(index)), last = static_cast<long>(std::floor(index));
  if (first - index <= reach && Finite(x, first) && !Finite(x, first - 1) && Finite(x, first + 1) && Finite(x, first + 2))
    return Quadratic(x[first], x[first + 1], x[first + 2], index - first);
  if (index - last <= reach && Finite(x, last) && !Finite(x, last + 1) && Finite(x, last - 1) && Finite(x, last - 2))
    return Quadratic(x[last], x[last - 1], x[last - 2], last - index);
  return nan;
}

}  // namespace

double SampleAt(const std::vector<double>& x, double index, double reach) {
  const double nan = std::numeric_limits<double>::quiet_NaN();
  if (!std::isfinite(index)) return nan;
  if (reach > 0) {
    const double near = ExtrapolateNear(x, index, reach);
    if (std::isfinite(near)) return near;
  }
  if (index < 0 || index > static_cast<double>(x.size()) - 1) return nan;
  long i = static_cast<long>(std::floor(index));
  if (i == static_cast<long>(x.size()) - 1) i -= (i > 0);  // index at the last sample
  const double u = index - static_cast<double>(i);
  if (x.size() == 1) return x[0];
  if (!Finite(x, i) || !Finite(x, i + 1)) {
    // Exactly on a valid sample next to a missing one.
    if (u == 0 && Finite(x, i)) return x[i];
    if (u == 1 && Finite(x, i + 1)) return x[i + 1];
    return nan;
  }
  if (u == 0) return x[i];
  if (Finite(x, i - 1) && Finite(x, i + 2)) return Cubic(x[i - 1], x[i], x[i + 1], x[i + 2], u);
  return x[i] + u * (x[i + 1] - x[i]);
}

LevelCrossing FirstUpwardCrossing(const std::vector<double>& x, double level, double reach) {
  LevelCrossing crossing;
  long previous = -1;  // last finite sample
  for (long i = 0; i < static_cast<long>(x.size()); ++i) {
    if (!std::isfinite(x[i])) continue;
    if (previous < 0 && x[i] >= level && reach > 0 && Finite(x, i + 1) && x[i + 1] > x[i]) {
      const double before = (x[i] - level) / (x[i + 1] - x[i]);
      if (before <= reach) {
        crossing.found = true;
        crossing.index = static_cast<double>(i) - before;
        crossing.extrapolated = before;
        return crossing;
      }
    }
    if (previous >= 0 && x[previous] < level && x[i] >= level) {
      if (i != previous + 1) {
        crossing.in_gap = true;
        crossing.gap_last_before = static_cast<size_t>(previous);
        crossing.gap_first_after = static_cast<size_t>(i);
        return crossing;
      }
      const long a = previous;
      const double y0 = x[a] - level, y1 = x[a + 1] - level;
      double u = y0 / (y0 - y1);  // linear estimate
      if (Finite(x, a - 1) && Finite(x, a + 2)) {
        // Bisection on the cubic in [0, 1]: it brackets the root (y0 < 0 <= y1).
        double lo = 0, hi = 1;
        const double p0 = x[a - 1] - level, p3 = x[a + 2] - level;
        if (Cubic(p0, y0, y1, p3, lo) < 0 && Cubic(p0, y0, y1, p3, hi) >= 0) {
          for (int k = 0; k < 60; ++k) {
            const double mid = 0.5 * (lo + hi);
            (Cubic(p0, y0, y1, p3, mid) < 0 ? lo : hi) = mid;
          }
          u = 0.5 * (lo + hi);
        }
      }
      crossing.found = true;
      crossing.index = static_cast<double>(a) + u;
      return crossing;
    }
    previous = i;
  }
  return crossing;
}

}  // namespace skjump
