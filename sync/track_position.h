#pragma once
// The athlete's along-track position s(t) from the photocell instants (docs/force_metrics.md §2): the
// in-run speed between two photocells is their distance over their time difference, and s(t)
// runs linearly between them with that speed; before the first and after the last photocell
// the nearest segment's speed is continued.
#include <string>
#include <vector>

namespace skjump {

// A photocell instant: the ankle at `s` m before the edge at time `t` (s, any clock).
struct PhotocellTime {
  std::string name;
  double s = 0;
  double t = 0;
};

// The in-run speed between two photocells, e.g. v_10_6 between the 10 m and the 6 m cell.
struct SegmentSpeed {
  std::string name;  // "v_<s_from>_<s_to>"
  double s_from = 0, s_to = 0;
  double t_from = 0, t_to = 0;
  double v = 0;  // m/s along the track
};

class TrackPosition {
 public:
  // At least two photocells at different positions; sorted here by s (uphill first). Throws
  // InputError naming `source` when the times do not increase down the track or give a speed
  // outside 5-40 m/s (photocells swapped or mislabelled).
  TrackPosition(std::vector<PhotocellTime> cells, const std::string& source);

  // s at time t (m before the edge; negative past the edge).
  double S(double t) const;
  // In-run speed at time t (the speed of the segment holding t; at a photocell instant the
  // segment after it).
  double Speed(double t) const;
  // The time at which the athlete is at s.
  double TimeAt(double s) const;

  const std::vector<PhotocellTime>& cells() const { return cells_; }
  const std::vector<SegmentSpeed>& speeds() const { return speeds_; }

 private:
  size_t SegmentAtTime(double t) const;
  std::vector<PhotocellTime> cells_;  // uphill first (s decreasing, t increasing)
  std::vector<SegmentSpeed> speeds_;  // cells_.size() - 1 segments
};

}  // namespace skjump
