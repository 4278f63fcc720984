#include "sync/track_position.h"

#include <algorithm>
#include <cstdio>

#include "core/error.h"

namespace skjump {
namespace {

std::string Number(double value) {
  char buffer[32];
  std::snprintf(buffer, sizeof buffer, "%g", value);
  return buffer;
}

}  // namespace

TrackPosition::TrackPosition(std::vector<PhotocellTime> cells, const std::string& source) : cells_(std::move(cells)) {
  if (cells_.size() < 2) throw InputError(source, "photocells", "at least two photocells are needed for the in-run speed");
  std::sort(cells_.begin(), cells_.end(), [](const PhotocellTime& a, const PhotocellTime& b) { return a.s > b.s; });
  for (size_t i = 0; i + 1 < cells_.size(); ++i) {
    const PhotocellTime& a = cells_[i];
    const PhotocellTime& b = cells_[i + 1];
    if (a.s == b.s) throw InputError(source, "photocells", a.name + " and " + b.name + " are at the same position");
    if (!(b.t > a.t))
      throw InputError(source, "photocells " + a.name + ", " + b.name,
                       a.name + " (s = " + Number(a.s) + " m) switches at " + Number(a.t) + " s, not before " + b.name +
                           " (s = " + Number(b.s) + " m) at " + Number(b.t) + " s",
                       "the photocell columns may be swapped; check force.columns in trial.json");
    SegmentSpeed speed;
    speed.name = "v_" + Number(a.s) + "_" + Number(b.s);
    speed.s_from = a.s;
    speed.s_to = b.s;
    speed.t_from = a.t;
    speed.t_to = b.t;
    speed.v = (a.s - b.s) / (b.t - a.t);
    if (speed.v < 5 || speed.v > 40)
      throw InputError(source, "photocells " + a.name + ", " + b.name,
                       "give an in-run speed of " + Number(speed.v) + " m/s, outside 5-40 m/s",
                       "check the photocell columns and their positions (pc<s> names the cell s m before the edge)");
    speeds_.push_back(speed);
  }
}

size_t TrackPosition::SegmentAtTime(double t) const {
  for (size_t i = 0; i + 1 < speeds_.size(); ++i)
    if (t < speeds_[i].t_to) return i;
  return speeds_.size() - 1;
}

double TrackPosition::S(double t) const {
  const SegmentSpeed& segment = speeds_[SegmentAtTime(t)];
  return segment.s_from - segment.v * (t - segment.t_from);
}

double TrackPosition::Speed(double t) const { return speeds_[SegmentAtTime(t)].v; }

double TrackPosition::TimeAt(double s) const {
  size_t i = 0;
  while (i + 1 < speeds_.size() && s < speeds_[i].s_to) ++i;
  const SegmentSpeed& segment = speeds_[i];
  return segment.t_from + (segment.s_from - s) / segment.v;
}

}  // namespace skjump
