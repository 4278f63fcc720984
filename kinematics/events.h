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
};

// The first upward crossing of `level` (x[i] < level <= x[i+1]). The instant is the root of the
// cubic through x[i-1..i+2] in [i, i+1] (of the line through x[i], x[i+1] where a neighbour is
// missing). Crossings that happen inside missing samples are reported as such, not guessed.
LevelCrossing FirstUpwardCrossing(const std::vector<double>& x, double level);

// The value at a fractional index: the cubic through the four samples around it, or the line
// through the two bracketing samples where a neighbour is missing; NaN when a bracketing sample
// is missing or the index is outside the series.
double SampleAt(const std::vector<double>& x, double index);

}  // namespace skjump
