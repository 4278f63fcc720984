#pragma once
// Photocell edge detection (docs/force_metrics.md §2): a light curtain's voltage sits at an idle
// level (5 V) and moves to another (~0 V) while the beam is cut. Noise and contact bouncing are
// handled by a Schmitt trigger (two thresholds) and a minimum pulse width; the edge time is the
// sub-sample instant where the signal crosses the middle between the two levels (linear
// interpolation between the samples either side).
#include <string>
#include <vector>

namespace skjump {

// Which edge of a pass is the event.
enum class PhotocellEdge {
  kCut,      // the beam is interrupted (default; with a 5 V idle level the falling edge)
  kRelease,  // the beam is restored
  kFalling,  // the falling voltage edge, whatever the idle level
  kRising,   // the rising voltage edge
};

// "cut", "release", "falling", "rising"; throws UsageError otherwise.
PhotocellEdge ParsePhotocellEdge(const std::string& text);
std::string ToString(PhotocellEdge edge);

struct PhotocellOptions {
  PhotocellEdge edge = PhotocellEdge::kCut;
  // Thresholds at 50 % +- hysteresis of the swing between the idle and the cut level.
  double hysteresis = 0.2;
  // s: a cut shorter than this is a spike, an interruption of a cut shorter than this a bounce.
  double min_pulse_width = 0.002;
  // V: a channel whose swing is smaller than this (or than 10 noise sigmas) never switched.
  double min_swing = 0.5;
};

// One passage through the beam: cut and release instants (recorder clock, s; release NaN when
// the beam is still cut at the end of the recording).
struct PhotocellPass {
  double cut = 0;
  double release = 0;
};

struct PhotocellChannel {
  std::string name;
  double s = 0;            // m before the edge
  double idle_level = 0;   // V, the median of the channel
  double cut_level = 0;    // V, the median of the samples while cut
  double noise = 0;        // V, robust sigma of sample-to-sample noise
  std::vector<PhotocellPass> passes;  // in time order, bounces merged and spikes dropped
  double event = 0;        // s, recorder clock: the chosen edge of the first pass
};

// Finds the passes of one channel sampled at times `t` (uniform or nearly so). Throws
// InputError naming `source` and the channel when it never switches.
PhotocellChannel DetectPhotocell(const std::vector<double>& t, const std::vector<double>& volts,
                                 const PhotocellOptions& options, const std::string& name, double s,
                                 const std::string& source);

}  // namespace skjump
