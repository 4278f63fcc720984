#pragma once
// The 95 % interval and standard error of every take-off number (docs/uncertainty.md): a Monte
// Carlo over the kinematics and force stages of an analysed trial. Each draw perturbs what the
// trial itself measured (tracking is not repeated):
//   tracking     white landmark noise, per coordinate the residual analysis's noise level (m),
//                weighted per sample by the tracker's quality;
//   seeds        a constant offset per landmark, as large as its measured seed sensitivity;
//   calibration  the mapping's parameters drawn from the fit's covariance (plane fit or joint
//                field fit), the world re-placed at the origin pixel, itself drawn with the
//                corners' residual sigma;
//   plane        the athlete's plane nearer or farther than declared (scale about the camera's axis);
//   cutoff       each coordinate's cutoff drawn in the residual analysis's plausible range;
//   segments     Winter's table moved towards (or away from) de Leva's by up to their difference;
//   equipment    each equipment item's weighed mass;
//   latency      the camera's frame phase against the trigger (uniform over one frame);
//   force        the load cells' noise, measured on the recording.
// Each draw has its own seed (from the options' seed and the draw's index), so the intervals are
// bit-identical whatever the thread scheduling. The shares of each quantity's variance come from
// one source on at a time, normalised to add up to 100 %.
#include <cstdint>
#include <map>
#include <string>
#include <vector>

#include "core/json_file.h"

namespace skjump {

struct TrialAnalysis;

enum class UncertaintySource { kTracking, kSeeds, kCalibration, kPlane, kCutoff, kSegments, kEquipment, kLatency, kForce };
inline constexpr int kUncertaintySources = 9;
// "tracking", "seeds", "calibration", "plane", "cutoff", "segments", "equipment", "latency", "force".
std::string UncertaintySourceName(UncertaintySource source);
// "tracking", "the seed points", "the calibration", ... for sentences.
std::string UncertaintySourceLabel(UncertaintySource source);

struct UncertaintyOptions {
  bool enabled = true;
  int draws = 200;        // Monte Carlo draws with every source on
  int share_draws = 0;    // per source, one at a time (0: draws / 4, at least 20)
  uint64_t seed = 1;
  int threads = 2;
  // Sources left out (for the test that removing one shrinks the intervals).
  std::vector<UncertaintySource> disabled;
  // What a single trial cannot measure (docs/uncertainty.md says why these values):
  double plane_offset_sd_m = 0.05;     // the athlete's plane against the declared plane_offset
  // RMS (2-D) error of seed points placed by hand: the measured sensitivity (the track's move for
  // a 2 px seed move) is scaled by this over the sensitivity's shift.
  double seed_error_px = 2.0;
  double equipment_sd_kg = 0.05;       // per weighed item (at least 2 % of its mass)
  double cutoff_tolerance = 0.1;       // the plausible range: R within 10 % of the noise level
  // Throws UsageError naming the field ("draws", "share_draws", "threads", ...).
  void Check() const;
  bool Uses(UncertaintySource source) const;
};

// One source as this trial measured it.
struct SourceSummary {
  UncertaintySource source{};
  bool available = false;  // measured on this trial (else left out, `note` says why)
  std::string note;        // "noise 1.2 mm (median over coordinates)", "no covariance: calib.json loaded"
};

struct QuantityInterval {
  std::string name;    // "takeoff_posture.hip", "by_distance.2.tau", "force.Fmax1"
  double value = 0;    // the analysis's own value (unchanged by the propagation)
  double se = 0;       // standard deviation of the draws
  double lo = 0, hi = 0;  // 95 %: the draws' 2.5 and 97.5 percentiles moved to the value
  int valid_draws = 0;
  std::map<std::string, double> shares;  // source name -> share of the variance (sums to 1)
};

struct UncertaintyResult {
  int draws = 0, share_draws = 0;
  uint64_t seed = 0;
  double seconds = 0, cpu_seconds = 0;
  std::vector<SourceSummary> sources;
  std::vector<QuantityInterval> quantities;  // in the order of the results (posture, by distance, force)
  const QuantityInterval* Find(const std::string& name) const;  // nullptr when absent
};

// The point quantities of an analysis by name (the order of the propagation's output); NaN
// where a quantity is not defined.
std::vector<std::pair<std::string, double>> PropagatedQuantities(const TrialAnalysis& analysis);

// The propagation. The analysis must have its kinematics (and force, when recorded).
UncertaintyResult PropagateUncertainty(const TrialAnalysis& analysis, const UncertaintyOptions& options);

// "hip: 62 % from the calibration, 31 % from tracking" (the two largest shares).
std::string LargestSourcesText(const QuantityInterval& quantity);

// results.json's "uncertainty": {"draws", "seed", "seconds", "sources": [...],
// "quantities": {name: {"value", "se", "lo", "hi", "valid_draws", "shares"}}}.
Json UncertaintyJson(const UncertaintyResult& result);

}  // namespace skjump
