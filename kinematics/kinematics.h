#pragma once
// From world landmarks to every kinematic quantity of the study (docs/kinematic_quantities.md, docs/filtering.md), in one
// call: gap filling, zero-lag Butterworth filtering per contiguous run, the five-segment centre
// of gravity, velocities, the angles and their angular velocities, the take-off event, the
// 0 m photocell instant and the by-distance samples.
//
//   const KinematicsResult k = ComputeKinematics(world, fps, athlete, KinematicsOptions{});
//   if (!k.takeoff) std::cerr << k.takeoff_problem;
//   k.frames.Column("tau")[i], k.takeoff->values.at("epsilon"), k.by_distance[5].values.at("dVx")
//
// Quantities are named as in docs/kinematic_quantities.md §2 (CGx, CGy, Vx, Vy, V, beta, gamma, alpha, tau,
// kappa, theta, epsilon, sigma, knee, hip, thigh, shank, foot, kappa_dot, tau_dot). A quantity
// whose landmarks are not in the series is omitted (e.g. gamma, alpha, theta without the skis,
// as for a walking trial); the take-off event and the by-distance rows need the ski landmarks.
#include <limits>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "core/athlete.h"
#include "core/landmarks.h"
#include "kinematics/landmark_completion.h"
#include "kinematics/residual_analysis.h"
#include "kinematics/segment_model.h"
#include "kinematics/zero_lag_filter.h"

namespace skjump {

enum class CutoffMode {
  kFixed,  // cutoff_hz for every coordinate (the study: 6 Hz)
  kAuto,        // Winter's residual analysis per coordinate
  kAutoPooled,  // one residual analysis over all coordinates pooled: one cutoff for the trial
  kNone,   // no filtering (e.g. truth landmarks)
};

struct KinematicsOptions {
  CutoffMode cutoff_mode = CutoffMode::kFixed;
  double cutoff_hz = 6.0;             // overall -3 dB point with dual_pass_correction, else per pass
  int order = 2;                      // per pass; run forward and backward
  bool dual_pass_correction = false;  // docs/filtering.md §3: raise the per-pass cutoff so the overall one is fc
  EdgeHandling edge = EdgeHandling::kQuadratic;  // how runs are extended (zero_lag_filter.h)
  int max_gap = 5;                    // frames; longer gaps stay gaps
  // s: near the ends of the CoG's run, Vx and Vy are the slopes of the quadratic fitted over
  // this span of CoG samples (FirstDerivativeQuadraticEnds; 0: three-point differences). With
  // the barrier hiding the feet, the CoG's run starts about a frame before the take-off, and
  // its velocity there would otherwise rest on the first two, least filtered, samples; in flight
  // the CoG is near-parabolic over 0.1 s.
  double cg_end_fit = 0.1;
  // Filter and differentiate the in-run and the flight apart, split at the first frame after
  // the ankle's X crosses 0 (found on the unfiltered ankle). The contact force ends at the
  // take-off, so accelerations jump there; a low-pass across the instant spreads the jump into
  // both sides (the study's 6 Hz moves the knee by ~3 deg and Vy by ~0.15 m/s at the take-off).
  // Off by default: the study filtered across.
  bool split_at_takeoff = false;
  // Samples: how far outside a run's ends an event may lie and still be sampled (quadratic
  // through the three end samples). The barrier hides the feet until about the edge, so the
  // ankle may be first seen a fraction of a frame after it crossed X = 0.
  double event_reach = 1.0;
  double t0 = 0;                      // s, time of video frame 0 (t = t0 + frame / fps)
  std::optional<double> photocell_time;  // s on the same clock as t: the 0 m photocell cut
  std::vector<double> distances = {0, 1, 2, 3, 4, 5};  // ankle X of the by-distance rows, m
  ResidualAnalysisOptions residual;   // for kAuto (order and correction are taken from above)
  // Coordinate ("hip_x") -> overall cutoff (Hz) used instead of what cutoff_mode would choose:
  // the uncertainty's draws re-filter with the analysis's cutoffs moved within their plausible
  // range (analysis/uncertainty.h). Ignored with kNone.
  std::map<std::string, double> cutoff_override;
  std::string source = "landmarks";   // named in messages (the landmark file)
  // Hidden ankle and ski tail placed from rigid-body geometry before gap filling
  // (landmark_completion.h); only when all seven landmarks (docs/landmarks.md §1) are in the series.
  // completion.min_quality also decides which samples are trusted at all: one with a lower
  // quality is treated as missing (a gap), with or without completion.
  bool complete_landmarks = true;
  LandmarkCompletionOptions completion;
};

// The --cutoff option of the commands: a frequency in Hz, "auto", "auto-pooled" or "none".
// Throws UsageError for anything else (or a frequency that is not positive).
void ParseCutoffOption(const std::string& text, KinematicsOptions& options);

// A gap in one landmark's track.
struct LandmarkGap {
  std::string landmark;
  int first_frame = 0, last_frame = 0;  // the missing frames
  int frames = 0;
  bool filled = false;  // bridged by cubic interpolation
};

// How one coordinate was filtered.
struct CoordinateFilter {
  std::string coordinate;              // e.g. "hip_x"
  double cutoff_hz = 0;                // overall cutoff; NaN when not filtered
  double per_pass_hz = 0;              // the Butterworth design frequency of each pass
  std::optional<ResidualAnalysis> residual;  // with --cutoff auto
};

// A run of valid samples that could not be used (too short to filter).
struct DroppedRun {
  std::string landmark;
  int first_frame = 0, last_frame = 0;
  std::string reason;
};

// Per-frame quantities on the regular frame grid of the input (first to last frame).
struct KinematicsTable {
  std::vector<int> frames;
  std::vector<double> t;
  std::vector<std::string> columns;  // kinematics.csv columns after frame,t, in docs/kinematic_quantities.md §2 order
  std::map<std::string, std::vector<double>> values;  // every column, plus thigh_dot, shank_dot,
                                                      // foot_dot, Ax, Ay (CoG acceleration)
  std::vector<bool> one_sided;  // a derivative in this frame used a one-sided difference

  size_t rows() const { return frames.size(); }
  bool Has(const std::string& name) const { return values.count(name) > 0; }
  // Throws std::out_of_range naming the quantity when absent.
  const std::vector<double>& Column(const std::string& name) const;
};

// All quantities at one instant (interpolated between frames).
struct EventSample {
  double frame = 0;  // fractional video frame number
  double t = 0;      // s
  double extrapolated_frames = 0;  // how far before the ankle's first sample the crossing was
                                   // found (KinematicsOptions::event_reach), 0: inside the data
  std::map<std::string, double> values;  // every column of the table (landmarks included)
};

struct DistanceSample {
  double distance = 0;                 // ankle X, m
  std::optional<EventSample> sample;   // values include dVx, dVy, DCGy
  std::string problem;                 // why there is no sample
};

struct PhotocellSample {
  double t = 0, frame = 0;
  double knee_0m = 0, hip_0m = 0;
  double minus_takeoff = 0;  // s, photocell instant minus the video take-off (the sync check)
};

struct KinematicsResult {
  KinematicsOptions options;  // as used
  double fps = 0;
  int frame_step = 1;       // frames between rows (2 when every second frame was digitised)
  double sample_rate = 0;   // fps / frame_step
  std::optional<int> split_frame;  // split_at_takeoff: the first frame of the flight side
  std::vector<std::string> landmarks;  // names in the series, kLandmarkNames order first
  bool ski_trial = false;   // all seven landmarks: ski quantities, events and by-distance rows
  KinematicsTable frames;
  std::vector<CoordinateFilter> filter;
  std::optional<ResidualAnalysis> pooled_residual;  // with kAutoPooled
  std::vector<CompletedLandmark> completed;  // with complete_landmarks on a ski landmark set
  std::vector<LandmarkGap> gaps;            // after the completion
  std::vector<DroppedRun> dropped;
  std::vector<std::string> omitted;  // quantities left out and why

  std::optional<EventSample> takeoff;  // ankle X crosses 0
  std::string takeoff_problem;         // why there is no take-off (when a ski trial)
  std::optional<PhotocellSample> photocell_0m;
  std::string photocell_problem;
  std::vector<DistanceSample> by_distance;
  double delta_kappa = std::numeric_limits<double>::quiet_NaN();  // kappa at 5 m minus at 0 m
  double delta_tau = std::numeric_limits<double>::quiet_NaN();    // tau at 5 m minus at 0 m
};

// The whole computation. `world` holds metres in the world frame (see WorldLandmarks()); frames
// must be strictly increasing (as ReadLandmarkCsv guarantees) and evenly divisible by their
// common step. Throws UsageError for options out of range (cutoff at or above Nyquist, order
// < 1, fps <= 0) and InputError naming options.source for unusable data.
KinematicsResult ComputeKinematics(const LandmarkSeries& world, double fps, const VideoSegmentModel& model,
                                   const KinematicsOptions& options);
// The same with the segment model built from Winter's table (data/anthropometry) and the athlete.
KinematicsResult ComputeKinematics(const LandmarkSeries& world, double fps, const Athlete& athlete,
                                   const KinematicsOptions& options);

// The take-off posture of one trial (takeoff_posture.csv): the take-off values plus knee_0m,
// hip_0m, delta_kappa and delta_tau (NaN where not defined). Throws InputError with
// takeoff_problem when there is no take-off.
std::vector<std::string> TakeoffPostureColumns();
std::vector<double> TakeoffPostureRow(const KinematicsResult& result);

}  // namespace skjump
