#pragma once
// The study's view of the database: one row per trial with every metric (the catalogue below),
// read in a few queries, and the per-athlete means of repeated trials.
//
// Metric names (see study/SCHEMA.md, "Metric names"):
//   trial:        distance, speed, round, total_mass, height, body_mass
//   take-off:     the section-7 names (tau, kappa, epsilon, ...) at the take-off instant
//   photocell:    knee_0m, hip_0m (chapter 3: at the 0 m photocell instant)
//   by-distance:  <quantity>_<d>m for d = 0..5 (epsilon_0m, tau_1m, dVy_3m, ...); the
//                 by-distance knee and hip at 0 m are by_distance.knee_0m / by_distance.hip_0m
//                 (the plain names are the photocell values)
//   derived:      delta_kappa, delta_tau
//   force:        the section-8 names (Fmax1, F2_F1, I_6_0, ...)
//   quality:      sync_offset_ms, sync_offset_frames, calib_rms_px, calib_rms_mm, calib_max_mm
// Every metric also answers to "<group>.<name>" (e.g. takeoff.tau, by_distance.tau_0m).
#include <cstdint>
#include <string>
#include <vector>

#include "study/database.h"

namespace skjump::study {

struct MetricInfo {
  std::string name;   // unique plain name
  std::string group;  // trial, takeoff, photocell, by_distance, derived, force, quality
  std::string unit;
};

// Every metric, in a fixed order (the columns of the study's trial table).
const std::vector<MetricInfo>& Metrics();
// Index of a metric by plain or qualified name; UsageError naming close matches otherwise.
size_t MetricIndex(const std::string& name);
// Metric name lists may be comma-separated; "all" means every metric.
std::vector<size_t> MetricIndices(const std::vector<std::string>& names);

struct StudyTrial {
  int64_t trial_id = 0;
  std::string key, athlete, date, hill;
  int round = 0;                 // 0 when not known
  std::vector<double> values;    // one per Metrics(), NaN where not known
  // The measurement's standard error of each value (the analysis's uncertainty propagation,
  // table intervals), NaN where not propagated; for an athlete's mean, sqrt(sum se^2) / n.
  std::vector<double> se;
  std::vector<double> curve_t;   // force curve on the normalised take-off time (%)
  std::vector<double> curve_f;   // relative force (N/kgBw or as stored)
};

struct StudyData {
  std::vector<StudyTrial> trials;  // ordered by athlete, round, key
  // Names of the athletes in order of first appearance in `trials` (sorted by name).
  std::vector<std::string> Athletes() const;
  // The values of metric `m` of the trials passing `keep`, in trial order.
  std::vector<double> Column(size_t m) const;
};

StudyData LoadStudyData(const Database& db);

// Per-athlete means: one StudyTrial per athlete whose values are the means of the athlete's
// trials (NaN ignored), with the mean's measurement standard error; `round` = 0, `key` =
// athlete name, curve empty.
std::vector<StudyTrial> AthleteMeans(const StudyData& data);

}  // namespace skjump::study
