#pragma once
// Events on uniformly sampled series: where a coordinate first crosses a level (the take-off,
// ankle X = 0, and the by-distance points, ankle X = 1..5 m), and values between samples.
#include <optional>
#include <vector>

namespace skjump {

struct LevelCrossing {
  bool found = false;
  double index = 0;  // fractional sample index of the crossing, when found
  // When the crossing falls inside missing samples: the last valid sample before it and the
  // first after it (found = false, in_gap = true).
  bool in_gap = false;
  size_t gap_last_before = 0, gap_first_after = 0;
  double extrapolated = 0;  // samples before the first sample (within `reach`), else 0
};

// The first upward crossing of `level` (x[i] < level <= x[i+1]). The instant is the root of the
// cubic through x[i-1..i+2] in [i, i+1] (of the line through x[i], x[i+1] where a neighbour is
// missing). Crossings that happen inside missing samples are reported as such, not guessed.
// With `reach` > 0, a series whose first sample is already at or above the level but rising so
// that the line through its first two samples crosses it at most `reach` samples earlier gives
// that instant (`extrapolated`): the barrier hides the feet until about the take-off, so the
// ankle may be first seen a fraction of a frame after it crosses the edge.
LevelCrossing FirstUpwardCrossing(const std::vector<double>& x, double level, double reach = 0);

// The value at a fractional index: the cubic through the four samples around it, or the line
// through the two bracketing samples where a neighbour is missing; NaN when a bracketing sample
// is missing or the index is outside the series. With `reach` > 0, an index at most `reach`
// samples before the first or after the last sample of a run of three or more gets the
// quadratic through the run's three end samples.
double SampleAt(const std::vector<double>& x, double index, double reach = 0);

}  // namespace skjump
