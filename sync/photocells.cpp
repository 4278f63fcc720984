#include "sync/photocells.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>

#include "core/error.h"

namespace skjump {
namespace {

// Median of `values`, reordering them (callers pass a scratch copy).
double MedianInPlace(std::vector<double>& values) {
  if (values.empty()) return std::numeric_limits<double>::quiet_NaN();
  const auto middle = values.begin() + static_cast<std::ptrdiff_t>(values.size() / 2);
  std::nth_element(values.begin(), middle, values.end());
  return *middle;
}

double Median3(double a, double b, double c) { return std::max(std::min(a, b), std::min(std::max(a, b), c)); }

std::string Volts(double v) {
  char buffer[32];
  std::snprintf(buffer, sizeof buffer, "%.3g V", v);
  return buffer;
}

struct Interval {
  size_t begin, end;  // samples [begin, end) are cut; end == size when never released
};

}  // namespace

PhotocellEdge ParsePhotocellEdge(const std::string& text) {
  if (text == "cut") return PhotocellEdge::kCut;
  if (text == "release") return PhotocellEdge::kRelease;
  if (text == "falling") return PhotocellEdge::kFalling;
  if (text == "rising") return PhotocellEdge::kRising;
  throw UsageError("unknown photocell edge '" + text + "' (use cut, release, falling or rising)");
}

std::string ToString(PhotocellEdge edge) {
  switch (edge) {
    case PhotocellEdge::kCut: return "cut";
    case PhotocellEdge::kRelease: return "release";
    case PhotocellEdge::kFalling: return "falling";
    case PhotocellEdge::kRising: return "rising";
  }
  return "cut";
}

PhotocellChannel DetectPhotocell(const std::vector<double>& t, const std::vector<double>& volts,
                                 const PhotocellOptions& options, const std::string& name, double s,
                                 const std::string& source) {
  PhotocellChannel channel;
  channel.name = name;
  channel.s = s;
  const size_t n = volts.size();
  if (n < 3 || t.size() != n) throw InputError(source, "channel '" + name + "'", "has too few samples");

  // The beam is clear almost all the time, so the median is the idle level.
  std::vector<double> scratch(volts);
  channel.idle_level = MedianInPlace(scratch);
  scratch.resize(n - 1);
  for (size_t k = 0; k + 1 < n; ++k) scratch[k] = std::abs(volts[k + 1] - volts[k]);
  channel.noise = 1.4826 * MedianInPlace(scratch) / std::sqrt(2.0);

  // Extremes of a 3-sample running median: single-sample spikes do not count as switching.
  double low = std::numeric_limits<double>::infinity(), high = -low;
  for (size_t k = 1; k + 1 < n; ++k) {
    const double m = Median3(volts[k - 1], volts[k], volts[k + 1]);
    low = std::min(low, m);
    high = std::max(high, m);
  }
  const bool cut_is_low = channel.idle_level - low >= high - channel.idle_level;
  const double extreme = cut_is_low ? low : high;
  const double swing = std::abs(extreme - channel.idle_level);
  if (swing < options.min_swing || swing < 10 * channel.noise)
    throw InputError(source, "channel '" + name + "'",
                     "the photocell never switches (it stays at " + Volts(channel.idle_level) + ", largest change " +
                         Volts(swing) + ")",
                     "check that the column is the right photocell and that the athlete passed it");

  // Normalised signal: 0 at idle, 1 at the cut level; a Schmitt trigger finds the cut intervals.
  auto x = [&](size_t k) { return (volts[k] - channel.idle_level) / (extreme - channel.idle_level); };
  const double enter = 0.5 + options.hysteresis, leave = 0.5 - options.hysteresis;
  std::vector<Interval> raw;
  bool cut = false;
  for (size_t k = 0; k < n; ++k) {
    const double v = x(k);
    if (!cut && v > enter) {
      raw.push_back({k, n});
      cut = true;
    } else if (cut && v < leave) {
      raw.back().end = k;
      cut = false;
    }
  }
  auto time_of = [&](size_t k) { return k < n ? t[k] : t[n - 1]; };
  // Bounces: a release shorter than the minimum width inside a cut is not a release; the
  // pieces of one pass form a group.
  std::vector<std::vector<Interval>> groups;
  for (const Interval& interval : raw) {
    if (!groups.empty() && groups.back().back().end < n &&
        time_of(interval.begin) - time_of(groups.back().back().end) < options.min_pulse_width) {
      groups.back().push_back(interval);
    } else {
      groups.push_back({interval});
    }
  }
  // Spikes: a group shorter than the minimum width is not a pass. A contact bounces after its
  // true transition, so a pass is cut at its first piece's start and released at the end of
  // its last piece that is not itself a bounce (at least the minimum width long).
  std::vector<Interval> passes;
  std::vector<Interval> releases;  // the piece whose end is the release
  for (const auto& group : groups) {
    const Interval whole{group.front().begin, group.back().end};
    if (whole.end != n && time_of(whole.end) - time_of(whole.begin) < options.min_pulse_width) continue;
    Interval last = group.back();
    for (const Interval& piece : group)
      if (piece.end == n || time_of(piece.end) - time_of(piece.begin) >= options.min_pulse_width) last = piece;
    passes.push_back(whole);
    releases.push_back(last);
  }
  if (passes.empty())
    throw InputError(source, "channel '" + name + "'",
                     "the photocell never switches for longer than " + std::to_string(options.min_pulse_width * 1e3) +
                         " ms (only spikes)",
                     "check the channel, or lower --min-pulse");

  // Sub-sample instants where the signal crosses the middle level next to each transition.
  size_t previous_end = 0;
  for (size_t p = 0; p < passes.size(); ++p) {
    const Interval& interval = passes[p];
    PhotocellPass pass;
    size_t k = interval.begin;
    while (k > previous_end && x(k - 1) > 0.5) --k;  // k: first sample above the middle
    if (k == 0) {
      pass.cut = t[0];
    } else {
      const double a = x(k - 1), b = x(k);
      pass.cut = t[k - 1] + (0.5 - a) / (b - a) * (t[k] - t[k - 1]);
    }
    const Interval& piece = releases[p];
    if (piece.end == n) {
      pass.release = std::numeric_limits<double>::quiet_NaN();
    } else {
      size_t j = piece.end;
      while (j > piece.begin + 1 && x(j - 1) < 0.5) --j;  // j: first sample below the middle
      const double a = x(j - 1), b = x(j);
      pass.release = t[j - 1] + (a - 0.5) / (a - b) * (t[j] - t[j - 1]);
    }
    channel.passes.push_back(pass);
    previous_end = interval.end;
  }

  scratch.assign(volts.begin() + static_cast<std::ptrdiff_t>(passes.front().begin),
                 volts.begin() + static_cast<std::ptrdiff_t>(passes.front().end));
  channel.cut_level = MedianInPlace(scratch);

  const PhotocellPass& first = channel.passes.front();
  bool use_cut = true;
  switch (options.edge) {
    case PhotocellEdge::kCut: use_cut = true; break;
    case PhotocellEdge::kRelease: use_cut = false; break;
    case PhotocellEdge::kFalling: use_cut = cut_is_low; break;
    case PhotocellEdge::kRising: use_cut = !cut_is_low; break;
  }
  channel.event = use_cut ? first.cut : first.release;
  if (std::isnan(channel.event))
    throw InputError(source, "channel '" + name + "'", "the beam is still cut at the end of the recording, so it has no release edge",
                     "use the cut edge (--edge cut)");
  return channel;
}

}  // namespace skjump
