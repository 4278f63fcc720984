#pragma once
// Storing an analysis (results.json of `skjump analyze`) and registering trials in the study
// database. A results document is stored in one transaction; storing a trial id again replaces
// every result of that trial (no duplicates) and keeps what the document does not say (e.g. the
// distance registered from a competition's trial table).
//
// results.json (the documented names as keys; every number may be null):
//   {"software_version", "trial": {"id", "file", "athlete": {"name", "height", "body_mass", "total_mass"},
//    "session": {"date", "hill", "conditions"}, "round", "distance", "speed"},
//    "inputs": {"video": {"path", "sha256"}, "force": {...}, "calibration": {...}, "landmarks": {...}},
//    "takeoff_posture": {"t", "frame", section-7 quantities}, "photocell_0m": {"t", "knee_0m", "hip_0m"},
//    "by_distance": [{"distance", section-7 quantities, "dVx", "dVy", "DCGy"}], "delta_kappa", "delta_tau",
//    "force": null | {section-8 metrics, "speeds": {name: value}, "curve": {"normalised_time_pct": [...],
//                     "relative_force": [...]}},
//    "sync": null | {"offset_ms", "offset_frames", "flagged"},
//    "calibration": {"points", "rms_px", "max_px", "rms_mm", "max_mm", "scale_error_05m_mm": {name: mm}}}
// Only trial.id (or trial.file) and trial.athlete.name are required.
#include <cstdint>
#include <filesystem>
#include <functional>
#include <map>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "core/json_file.h"
#include "study/database.h"

namespace skjump::study {

// The trial id used when a trial table has neither an `id` nor a `trial` column:
// "athlete/date/round". With a `trial` column the id is the one skjump analyze gives that
// trial: trial.json's "id" field, else the file's absolute, normalised path.
std::string DefaultTrialKey(const std::string& athlete, const std::string& session_date, int round);

// Stores results documents with statements prepared once (fast for batches). Call inside a
// Database::Transaction; Store() validates the whole document before writing anything.
class ResultsStore {
 public:
  explicit ResultsStore(Database& db);
  ~ResultsStore();
  // Returns the trial's row id. `source` names the document in errors (e.g. its path).
  int64_t Store(const Json& results, const std::string& source);

 private:
  struct Statements;
  Database& db_;
  std::unique_ptr<Statements> statements_;
};

// Documents and the names they are reported under (`sources[i]` for `documents[i]`) in ONE
// transaction (all or nothing). `progress(i, n)` is called after each, inside the transaction.
// Test hook: with the environment variable SKJUMP_TEST_STORE_DELAY_MS set, waits that long after
// each document inside the transaction, with a page cache so small that uncommitted pages are
// spilled to the WAL file (so a test can kill the process mid-write with them on disk).
void StoreDocuments(Database& db, const std::vector<Json>& documents, const std::vector<std::string>& sources,
                    const std::function<void(size_t, size_t)>& progress = {});

// One results document in its own transaction (StoreDocuments of one).
void StoreResults(Database& db, const Json& results, const std::string& source = "results.json",
                  const std::function<void(size_t, size_t)>& progress = {});

// results.json files, all parsed before the transaction starts, in one transaction.
void StoreResultsBatch(Database& db, const std::vector<std::filesystem::path>& files,
                       const std::function<void(size_t, size_t)>& progress = {});

// A row of a competition's trial table (CSV), see ReadTrialTable.
struct TrialRow {
  std::string key, athlete;
  std::optional<int> round;
  std::optional<double> distance, speed, total_mass, height, body_mass;
  std::string date, hill;
  std::optional<std::string> conditions;
  std::optional<std::filesystem::path> trial_file;
  std::map<std::string, std::filesystem::path> files;  // role (video, force, ...) -> path
  std::map<std::string, std::string> sha256;           // role -> checksum of the file
};

// The columns a trial table may have. `athlete` is required; `round`, `distance`, `speed`,
// `mass` (total mass with equipment, kg; `total_mass` is the same), `height`, `body_mass`,
// `date`, `hill`, `conditions`, `id`, `trial` (trial.json) and file columns `video`, `force`,
// `calibration`, `landmarks` are optional. File paths are relative to the table's folder.
const std::vector<std::string>& TrialTableColumns();

// Reads and validates a trial table: unknown columns, a missing athlete column or name,
// bad numbers, duplicate ids and missing files are InputErrors naming the line and column.
// Checksums (SHA-256) of the named files are computed here.
std::vector<TrialRow> ReadTrialTable(const std::filesystem::path& csv);

// Registers the rows (athletes, sessions, trials, files) in one transaction; existing trials
// with the same id are updated, their results kept. Returns the number of rows.
size_t RegisterTrials(Database& db, const std::vector<TrialRow>& rows);

}  // namespace skjump::study
