#pragma once
// Missing samples in a uniformly sampled series (NaN = missing): contiguous runs of valid
// samples, and short interior gaps bridged by a cubic before filtering (docs/landmarks.md §3).
#include <cstddef>
#include <vector>

namespace skjump {

// Samples [begin, end) of a series, all finite.
struct SampleRun {
  size_t begin = 0, end = 0;
  size_t size() const { return end - begin; }
};

// The maximal runs of finite samples, in order.
std::vector<SampleRun> FiniteRuns(const std::vector<double>& x);

// Missing samples [begin, end) with valid samples on both sides (leading and trailing missing
// samples are not gaps: the landmark is simply not seen yet / any more).
struct SampleGap {
  size_t begin = 0, end = 0;
  bool filled = false;  // bridged by interpolation (size <= max_gap)
  size_t size() const { return end - begin; }
};

struct GapFilling {
  std::vector<double> values;  // the series with the short gaps filled
  std::vector<SampleGap> gaps;
};

// Fills every interior gap of at most `max_gap` samples with the cubic through the two valid
// samples on each side of it (fewer where a neighbour is missing: quadratic, then linear).
// Longer gaps are left missing and listed with filled = false. max_gap = 0 fills nothing.
GapFilling FillShortGaps(const std::vector<double>& x, int max_gap);

}  // namespace skjump
