#include "study/schema.h"

#include "study/quantities.h"

namespace skjump::study {
namespace {

std::string PostureColumns() {
  std::string columns;
  for (auto q : kPostureQuantities) columns += ",\n  " + std::string(q) + " REAL";
  return columns;
}

// Version 1: athletes, sessions, trials and their files, and every result of one analysis.
std::string Migration1() {
  std::string force_columns;
  for (auto q : kForceMetrics) force_columns += ",\n  " + std::string(q) + " REAL";
  std::string extras;
  for (auto q : kByDistanceExtras) extras += ",\n  " + std::string(q) + " REAL";
  return R"(
CREATE TABLE athletes(
  athlete_id INTEGER PRIMARY KEY,
  name TEXT NOT NULL UNIQUE,
  height REAL,
  body_mass REAL,
  total_mass REAL);
CREATE TABLE sessions(
  session_id INTEGER PRIMARY KEY,
  date TEXT NOT NULL DEFAULT '',
  hill TEXT NOT NULL DEFAULT '',
  conditions TEXT,
  UNIQUE(date, hill));
CREATE TABLE trials(
  trial_id INTEGER PRIMARY KEY,
  trial_key TEXT NOT NULL UNIQUE,
  athlete_id INTEGER NOT NULL REFERENCES athletes(athlete_id),
  session_id INTEGER REFERENCES sessions(session_id),
  round INTEGER,
  distance REAL,
  speed REAL,
  total_mass REAL,
  trial_file TEXT,
  registered_at TEXT NOT NULL,
  analysed_at TEXT,
  software_version TEXT);
CREATE INDEX trials_by_athlete ON trials(athlete_id);
CREATE TABLE trial_files(
  trial_id INTEGER NOT NULL REFERENCES trials(trial_id) ON DELETE CASCADE,
  role TEXT NOT NULL,
  path TEXT,
  sha256 TEXT,
  PRIMARY KEY(trial_id, role));
CREATE TABLE takeoff_posture(
  trial_id INTEGER PRIMARY KEY REFERENCES trials(trial_id) ON DELETE CASCADE,
  t REAL,
  frame REAL)" + PostureColumns() + R"(,
  t_0m REAL,
  knee_0m REAL,
  hip_0m REAL,
  delta_kappa REAL,
  delta_tau REAL);
CREATE TABLE by_distance(
  trial_id INTEGER NOT NULL REFERENCES trials(trial_id) ON DELETE CASCADE,
  distance REAL NOT NULL,
  t REAL)" + PostureColumns() + extras + R"(,
  PRIMARY KEY(trial_id, distance));
CREATE TABLE force_metrics(
  trial_id INTEGER PRIMARY KEY REFERENCES trials(trial_id) ON DELETE CASCADE)" + force_columns + R"();
CREATE TABLE force_speeds(
  trial_id INTEGER NOT NULL REFERENCES trials(trial_id) ON DELETE CASCADE,
  name TEXT NOT NULL,
  value REAL,
  PRIMARY KEY(trial_id, name));
CREATE TABLE sync_quality(
  trial_id INTEGER PRIMARY KEY REFERENCES trials(trial_id) ON DELETE CASCADE,
  offset_ms REAL,
  offset_frames REAL,
  flagged INTEGER);
CREATE TABLE calibration_quality(
  trial_id INTEGER PRIMARY KEY REFERENCES trials(trial_id) ON DELETE CASCADE,
  points INTEGER,
  rms_px REAL,
  max_px REAL,
  rms_mm REAL,
  max_mm REAL);
CREATE TABLE calibration_scale_error(
  trial_id INTEGER NOT NULL REFERENCES trials(trial_id) ON DELETE CASCADE,
  name TEXT NOT NULL,
  value_mm REAL,
  PRIMARY KEY(trial_id, name));
)";
}

// Version 2: the force curve on the normalised take-off time (Fig. 9 overlays) and the stored
// results document itself (provenance: what exactly was imported).
std::string Migration2() {
  return R"(
CREATE TABLE force_curves(
  trial_id INTEGER NOT NULL REFERENCES trials(trial_id) ON DELETE CASCADE,
  idx INTEGER NOT NULL,
  normalised_time_pct REAL NOT NULL,
  relative_force REAL,
  PRIMARY KEY(trial_id, idx));
CREATE TABLE results_documents(
  trial_id INTEGER PRIMARY KEY REFERENCES trials(trial_id) ON DELETE CASCADE,
  document TEXT NOT NULL);
)";
}

// Version 3: the 95 % interval and standard error of every quantity the analysis propagated
// (results.json "uncertainty", docs/uncertainty.md), named as there ("takeoff_posture.hip",
// "by_distance.2.tau", "force.Fmax1"), with the source of the largest share of its variance.
std::string Migration3() {
  return R"(
CREATE TABLE intervals(
  trial_id INTEGER NOT NULL REFERENCES trials(trial_id) ON DELETE CASCADE,
  quantity TEXT NOT NULL,
  value REAL, se REAL, lo REAL, hi REAL,
  largest_source TEXT,
  PRIMARY KEY(trial_id, quantity));
)";
}

}  // namespace

const std::vector<std::string>& SchemaMigrations() {
  static const std::vector<std::string> migrations = {Migration1(), Migration2(), Migration3()};
  return migrations;
}

}  // namespace skjump::study
