#pragma once
// Video and force on one clock (docs/synchronisation.md). The trigger photocell (12 m) starts the camera:
// video frame n is at t_trigger + latency + n / fps on the trial time base (t = 0 at the 0 m
// photocell). The sync is checked, not trusted: the video time at which the ankle passes a
// photocell's position (the take-off, ankle X = 0, for the 0 m cell) must agree with that
// photocell's own instant; a disagreement above one frame is flagged.
#include <string>
#include <vector>

namespace skjump {

struct VideoClock {
  double trigger_time = 0;  // s, trial base: the trigger photocell's instant
  double latency = 0;       // s, from the trigger to video frame 0
  double fps = 240;

  // Trial-base time of a (fractional) frame number, and back.
  double FrameTime(double frame) const { return trigger_time + latency + frame / fps; }
  double FrameAt(double t) const { return (t - trigger_time - latency) * fps; }
};

// One event seen by both sensors: the ankle crossing the photocell at `photocell_s`.
struct VideoCrossing {
  std::string photocell = "pc0";
  double photocell_time = 0;  // s, trial base (the photocell's edge)
  double video_frame = 0;     // fractional frame where the video's ankle reaches that X
};

struct SyncCrossingCheck {
  VideoCrossing crossing;
  double video_time = 0;          // s, trial base, from the clock
  double disagreement = 0;        // s, video time minus photocell time
  double disagreement_ms = 0;
  double disagreement_frames = 0;
  double latency_estimate = 0;    // s, the latency that would make the two agree
};

struct SyncCheck {
  VideoClock clock;
  double tolerance_frames = 1.0;
  std::vector<SyncCrossingCheck> crossings;
  // The take-off crossing's (the first crossing's) figures, for the report.
  double disagreement_ms = 0;
  double disagreement_frames = 0;
  bool flagged = false;           // any |disagreement| above tolerance_frames
  double latency_estimate = 0;    // s, mean over the crossings
  double latency_estimate_spread = 0;  // s, half the range over the crossings (0 for one)
};

// Checks the clock against the crossings (at least one; the take-off at the 0 m cell first).
// Throws UsageError for fps <= 0 or no crossing.
SyncCheck CheckSync(const VideoClock& clock, const std::vector<VideoCrossing>& crossings, double tolerance_frames = 1.0);

// The common case: the video's take-off frame (fractional, ankle X = 0) against the 0 m
// photocell at t = 0, with the trigger at `trigger_time` (trial base).
SyncCheck CheckTakeoffSync(double trigger_time, double video_takeoff_frame, double fps, double latency,
                           double tolerance_frames = 1.0);

// The latency that puts the video's crossing on the photocell's instant:
// photocell_time - trigger_time - frame / fps.
double EstimateLatency(double trigger_time, const VideoCrossing& crossing, double fps);

}  // namespace skjump
