#include "sync/video_sync.h"

#include <algorithm>
#include <cmath>

#include "core/error.h"

namespace skjump {

double EstimateLatency(double trigger_time, const VideoCrossing& crossing, double fps) {
  return crossing.photocell_time - trigger_time - crossing.video_frame / fps;
}

SyncCheck CheckSync(const VideoClock& clock, const std::vector<VideoCrossing>& crossings, double tolerance_frames) {
  if (!(clock.fps > 0)) throw UsageError("the video frame rate must be positive");
  if (crossings.empty()) throw UsageError("the sync check needs at least one video crossing (the take-off frame)");
  if (!std::isfinite(clock.trigger_time)) throw UsageError("the sync check needs the trigger photocell's time");
  SyncCheck check;
  check.clock = clock;
  check.tolerance_frames = tolerance_frames;
  double sum = 0, lowest = INFINITY, highest = -INFINITY;
  for (const VideoCrossing& crossing : crossings) {
    SyncCrossingCheck c;
    c.crossing = crossing;
    c.video_time = clock.FrameTime(crossing.video_frame);
    c.disagreement = c.video_time - crossing.photocell_time;
    c.disagreement_ms = 1e3 * c.disagreement;
    c.disagreement_frames = c.disagreement * clock.fps;
    c.latency_estimate = EstimateLatency(clock.trigger_time, crossing, clock.fps);
    if (std::abs(c.disagreement_frames) > tolerance_frames) check.flagged = true;
    sum += c.latency_estimate;
    lowest = std::min(lowest, c.latency_estimate);
    highest = std::max(highest, c.latency_estimate);
    check.crossings.push_back(c);
  }
  check.disagreement_ms = check.crossings.front().disagreement_ms;
  check.disagreement_frames = check.crossings.front().disagreement_frames;
  check.latency_estimate = sum / static_cast<double>(crossings.size());
  check.latency_estimate_spread = 0.5 * (highest - lowest);
  return check;
}

SyncCheck CheckTakeoffSync(double trigger_time, double video_takeoff_frame, double fps, double latency,
                           double tolerance_frames) {
  VideoClock clock{trigger_time, latency, fps};
  VideoCrossing takeoff{"pc0", 0.0, video_takeoff_frame};
  return CheckSync(clock, {takeoff}, tolerance_frames);
}

}  // namespace skjump
