#include "study/results_store.h"

#include <tuple>
#include <algorithm>
#include <cctype>
#include <chrono>
#include <ctime>
#include <limits>
#include <cmath>
#include <cstdlib>
#include <set>
#include <thread>

#include "core/athlete.h"
#include "core/csv.h"
#include "core/error.h"
#include "study/quantities.h"
#include "core/sha256.h"

namespace fs = std::filesystem;

namespace skjump::study {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

// A number field: NaN when absent or null; InputError for any other type.
// The athlete's numbers stored by db add: the human ranges of core/athlete.h, as for analyze.
template <typename Parsed>
void CheckAthleteRanges(const Parsed& p, const std::string& source) {
  auto check = [&](const std::optional<double>& value, const char* field, double low, double high, const char* unit) {
    if (value && !(*value >= low && *value <= high))
      throw InputError(source, std::string("trial.athlete.") + field,
                       "is " + FormatNumber(*value) + ": must be between " + FormatNumber(low) + " and " + FormatNumber(high) + " " + unit,
                       "fix the results file (or re-run skjump analyze)");
  };
  check(p.height, "height", kMinAthleteHeight, kMaxAthleteHeight, "m");
  check(p.body_mass, "body_mass", kMinAthleteBodyMass, kMaxAthleteBodyMass, "kg");
  check(p.total_mass, "total_mass", kMinAthleteBodyMass, kMaxAthleteBodyMass + 40, "kg");
}

double Number(const Json& object, const std::string& field, const std::string& source, const std::string& where) {
  if (!object.is_object()) return kNaN;
  const auto it = object.find(field);
  if (it == object.end() || it->is_null()) return kNaN;
  if (!it->is_number())
    throw InputError(source, where + "." + field, "must be a number (or null), found " + std::string(it->type_name()),
                     "write the value as a JSON number");
  return it->get<double>();
}

std::optional<std::string> Text(const Json& object, const std::string& field, const std::string& source,
                                const std::string& where) {
  if (!object.is_object()) return std::nullopt;
  const auto it = object.find(field);
  if (it == object.end() || it->is_null()) return std::nullopt;
  if (it->is_string()) return it->get<std::string>();
  if (it->is_number_integer()) return std::to_string(it->get<long long>());
  throw InputError(source, where + "." + field, "must be a string, found " + std::string(it->type_name()));
}

const Json& Object(const Json& parent, const std::string& field, const std::string& source, const std::string& where) {
  static const Json kNull;
  const auto it = parent.find(field);
  if (it == parent.end() || it->is_null()) return kNull;
  if (!it->is_object())
    throw InputError(source, where + field, "must be an object (or null), found " + std::string(it->type_name()));
  return *it;
}

std::optional<double> Optional(double value) { return std::isfinite(value) ? std::optional<double>(value) : std::nullopt; }

std::string Columns(const std::vector<std::string>& names) {
  std::string text;
  for (const auto& n : names) text += (text.empty() ? "" : ", ") + n;
  return text;
}

std::string Placeholders(size_t n) {
  std::string text;
  for (size_t i = 0; i < n; ++i) text += i ? ", ?" : "?";
  return text;
}

std::vector<std::string> PostureNames() { return {kPostureQuantities.begin(), kPostureQuantities.end()}; }

// The parsed document: validated fully before anything is written.
struct Parsed {
  std::string key, athlete, version;
  std::optional<std::string> trial_file, date, hill, conditions;
  std::optional<double> height, body_mass, total_mass, distance, speed;
  std::optional<int64_t> round;
  std::vector<std::tuple<std::string, std::optional<std::string>, std::optional<std::string>>> files;
  bool has_takeoff = false;
  std::vector<double> takeoff;  // t, frame, posture..., t_0m, knee_0m, hip_0m, delta_kappa, delta_tau
  std::vector<std::vector<double>> by_distance;  // distance, t, posture..., extras
  bool has_force = false;
  std::vector<double> force;
  std::vector<std::pair<std::string, double>> speeds;
  std::vector<double> curve_t, curve_f;
  bool has_sync = false;
  double offset_ms = kNaN, offset_frames = kNaN;
  std::optional<int64_t> flagged;
  bool has_calibration = false;
  std::optional<int64_t> points;
  double rms_px = kNaN, max_px = kNaN, rms_mm = kNaN, max_mm = kNaN;
  std::vector<std::pair<std::string, double>> scale_errors;
  // results.json "uncertainty": quantity, value, se, lo, hi, largest source
  std::vector<std::tuple<std::string, double, double, double, double, std::string>> intervals;
};

Parsed Parse(const Json& doc, const std::string& source) {
  if (!doc.is_object()) throw InputError(source, "", "a results document must be a JSON object");
  Parsed p;
  p.version = Text(doc, "software_version", source, "").value_or("");
  const Json& trial = Object(doc, "trial", source, "");
  if (trial.is_null()) throw InputError(source, "trial", "is missing", "a results.json of skjump analyze has a trial object");
  const auto id = Text(trial, "id", source, "trial");
  p.trial_file = Text(trial, "file", source, "trial");
  if (!id && !p.trial_file) throw InputError(source, "trial.id", "is missing", "give the trial a stable id");
  p.key = id ? *id : *p.trial_file;
  if (p.key.empty()) throw InputError(source, "trial.id", "is empty", "give the trial a stable id");
  const Json& athlete = Object(trial, "athlete", source, "trial.");
  const auto name = Text(athlete, "name", source, "trial.athlete");
  if (!name || name->empty()) throw InputError(source, "trial.athlete.name", "is missing", "name the athlete");
  p.athlete = *name;
  p.height = Optional(Number(athlete, "height", source, "trial.athlete"));
  p.body_mass = Optional(Number(athlete, "body_mass", source, "trial.athlete"));
  p.total_mass = Optional(Number(athlete, "total_mass", source, "trial.athlete"));
  CheckAthleteRanges(p, source);
  const Json& session = Object(trial, "session", source, "trial.");
  if (!session.is_null()) {
    p.date = Text(session, "date", source, "trial.session").value_or("");
    p.hill = Text(session, "hill", source, "trial.session").value_or("");
    p.conditions = Text(session, "conditions", source, "trial.session");
  }
  const double round = Number(trial, "round", source, "trial");
  if (std::isfinite(round)) {
    if (round != std::floor(round) || round < 0)
      throw InputError(source, "trial.round", "must be a whole number >= 0", "rounds are 1, 2, ...");
    p.round = static_cast<int64_t>(round);
  }
  p.distance = Optional(Number(trial, "distance", source, "trial"));
  p.speed = Optional(Number(trial, "speed", source, "trial"));

  const Json& inputs = Object(doc, "inputs", source, "");
  if (inputs.is_object())
    for (const auto& [role, value] : inputs.items()) {
      if (value.is_null()) continue;
      if (value.is_string()) {
        p.files.emplace_back(role, value.get<std::string>(), std::nullopt);
        continue;
      }
      if (!value.is_object()) throw InputError(source, "inputs." + role, "must be an object with path and sha256");
      p.files.emplace_back(role, Text(value, "path", source, "inputs." + role), Text(value, "sha256", source, "inputs." + role));
    }
  if (p.trial_file) p.files.emplace_back("trial", p.trial_file, std::nullopt);

  const Json& takeoff = Object(doc, "takeoff_posture", source, "");
  const Json& photocell = Object(doc, "photocell_0m", source, "");
  p.has_takeoff = !takeoff.is_null() || !photocell.is_null() || doc.contains("delta_kappa") || doc.contains("delta_tau");
  p.takeoff.push_back(Number(takeoff, "t", source, "takeoff_posture"));
  p.takeoff.push_back(Number(takeoff, "frame", source, "takeoff_posture"));
  for (auto q : kPostureQuantities) p.takeoff.push_back(Number(takeoff, std::string(q), source, "takeoff_posture"));
  p.takeoff.push_back(Number(photocell, "t", source, "photocell_0m"));
  p.takeoff.push_back(Number(photocell, "knee_0m", source, "photocell_0m"));
  p.takeoff.push_back(Number(photocell, "hip_0m", source, "photocell_0m"));
  p.takeoff.push_back(Number(doc, "delta_kappa", source, ""));
  p.takeoff.push_back(Number(doc, "delta_tau", source, ""));

  if (doc.contains("by_distance") && !doc["by_distance"].is_null()) {
    const Json& rows = doc["by_distance"];
    if (!rows.is_array()) throw InputError(source, "by_distance", "must be a list of rows");
    std::set<double> seen;
    for (size_t i = 0; i < rows.size(); ++i) {
      const std::string where = "by_distance[" + std::to_string(i) + "]";
      if (!rows[i].is_object()) throw InputError(source, where, "must be an object");
      std::vector<double> row;
      const double distance = Number(rows[i], "distance", source, where);
      if (!std::isfinite(distance)) throw InputError(source, where + ".distance", "is missing");
      if (!seen.insert(distance).second) throw InputError(source, where + ".distance", "appears twice");
      row.push_back(distance);
      row.push_back(Number(rows[i], "t", source, where));
      for (auto q : kPostureQuantities) row.push_back(Number(rows[i], std::string(q), source, where));
      for (auto q : kByDistanceExtras) row.push_back(Number(rows[i], std::string(q), source, where));
      p.by_distance.push_back(std::move(row));
    }
  }

  const Json& force = Object(doc, "force", source, "");
  if (!force.is_null()) {
    p.has_force = true;
    for (auto q : kForceMetrics) p.force.push_back(Number(force, std::string(q), source, "force"));
    const Json& speeds = Object(force, "speeds", source, "force.");
    if (speeds.is_object())
      for (const auto& [name, value] : speeds.items()) p.speeds.emplace_back(name, Number(speeds, name, source, "force.speeds"));
    const Json& curve = Object(force, "curve", source, "force.");
    if (curve.is_object()) {
      for (const char* key : {"normalised_time_pct", "relative_force"}) {
        const auto it = curve.find(key);
        if (it == curve.end() || it->is_null()) continue;
        if (!it->is_array()) throw InputError(source, std::string("force.curve.") + key, "must be a list of numbers");
        auto& out = std::string(key) == "relative_force" ? p.curve_f : p.curve_t;
        for (size_t i = 0; i < it->size(); ++i) {
          const Json& v = (*it)[i];
          if (v.is_null()) {
            out.push_back(kNaN);
          } else if (v.is_number()) {
            out.push_back(v.get<double>());
          } else {
            throw InputError(source, std::string("force.curve.") + key + "[" + std::to_string(i) + "]", "must be a number");
          }
        }
      }
      if (p.curve_t.size() != p.curve_f.size())
        throw InputError(source, "force.curve", "normalised_time_pct and relative_force differ in length",
                         "write one force value per time point");
      for (double t : p.curve_t)
        if (!std::isfinite(t)) throw InputError(source, "force.curve.normalised_time_pct", "has a missing value");
    }
  }

  const Json& uncertainty = Object(doc, "uncertainty", source, "");
  if (uncertainty.is_object() && uncertainty.contains("quantities") && uncertainty.at("quantities").is_object())
    for (const auto& [name, q] : uncertainty.at("quantities").items()) {
      if (!q.is_object()) throw InputError(source, "uncertainty.quantities." + name, "must be an object with value, se, lo, hi");
      const std::string where = "uncertainty.quantities." + name;
      std::string largest;
      double best = -1;
      if (q.contains("shares") && q.at("shares").is_object())
        for (const auto& [share_source, share] : q.at("shares").items())
          if (share.is_number() && share.get<double>() > best) best = share.get<double>(), largest = share_source;
      p.intervals.emplace_back(name, Number(q, "value", source, where), Number(q, "se", source, where), Number(q, "lo", source, where),
                               Number(q, "hi", source, where), largest);
    }

  const Json& sync = Object(doc, "sync", source, "");
  if (!sync.is_null()) {
    p.has_sync = true;
    p.offset_ms = Number(sync, "offset_ms", source, "sync");
    p.offset_frames = Number(sync, "offset_frames", source, "sync");
    const auto it = sync.find("flagged");
    if (it != sync.end() && !it->is_null()) {
      if (!it->is_boolean() && !it->is_number()) throw InputError(source, "sync.flagged", "must be true or false");
      p.flagged = it->is_boolean() ? (it->get<bool>() ? 1 : 0) : (it->get<double>() != 0 ? 1 : 0);
    }
  }

  const Json& calibration = Object(doc, "calibration", source, "");
  if (!calibration.is_null()) {
    p.has_calibration = true;
    const double points = Number(calibration, "points", source, "calibration");
    if (std::isfinite(points)) p.points = static_cast<int64_t>(points);
    p.rms_px = Number(calibration, "rms_px", source, "calibration");
    p.max_px = Number(calibration, "max_px", source, "calibration");
    p.rms_mm = Number(calibration, "rms_mm", source, "calibration");
    p.max_mm = Number(calibration, "max_mm", source, "calibration");
    const auto it = calibration.find("scale_error_05m_mm");
    if (it != calibration.end() && !it->is_null()) {
      if (it->is_number()) {
        p.scale_errors.emplace_back("total", it->get<double>());
      } else if (it->is_object()) {
        for (const auto& [name, value] : it->items())
          p.scale_errors.emplace_back(name, Number(*it, name, source, "calibration.scale_error_05m_mm"));
      } else {
        throw InputError(source, "calibration.scale_error_05m_mm", "must be an object of numbers");
      }
    }
  }
  return p;
}

}  // namespace

std::string DefaultTrialKey(const std::string& athlete, const std::string& session_date, int round) {
  return athlete + "/" + session_date + "/" + std::to_string(round);
}

// ---------------------------------------------------------------------------------------------
struct ResultsStore::Statements {
  explicit Statements(Database& db)
      : athlete(db.Prepare(
            "INSERT INTO athletes(name, height, body_mass, total_mass) VALUES(?, ?, ?, ?) "
            "ON CONFLICT(name) DO UPDATE SET height = COALESCE(excluded.height, height), "
            "body_mass = COALESCE(excluded.body_mass, body_mass), total_mass = COALESCE(excluded.total_mass, total_mass) "
            "RETURNING athlete_id")),
        session(db.Prepare(
            "INSERT INTO sessions(date, hill, conditions) VALUES(?, ?, ?) "
            "ON CONFLICT(date, hill) DO UPDATE SET conditions = COALESCE(excluded.conditions, conditions) "
            "RETURNING session_id")),
        trial(db.Prepare(
            "INSERT INTO trials(trial_key, athlete_id, session_id, round, distance, speed, total_mass, trial_file, "
            "registered_at, analysed_at, software_version) "
            "VALUES(?, ?, ?, ?, ?, ?, ?, ?, strftime('%Y-%m-%dT%H:%M:%SZ', 'now'), ?, ?) "
            "ON CONFLICT(trial_key) DO UPDATE SET athlete_id = excluded.athlete_id, "
            "session_id = COALESCE(excluded.session_id, session_id), round = COALESCE(excluded.round, round), "
            "distance = COALESCE(excluded.distance, distance), speed = COALESCE(excluded.speed, speed), "
            "total_mass = COALESCE(excluded.total_mass, total_mass), trial_file = COALESCE(excluded.trial_file, trial_file), "
            "analysed_at = COALESCE(excluded.analysed_at, analysed_at), "
            "software_version = COALESCE(excluded.software_version, software_version) "
            "RETURNING trial_id")),
        file(db.Prepare(
            "INSERT INTO trial_files(trial_id, role, path, sha256) VALUES(?, ?, ?, ?) "
            "ON CONFLICT(trial_id, role) DO UPDATE SET path = excluded.path, sha256 = excluded.sha256")),
        takeoff(db.Prepare("INSERT INTO takeoff_posture(trial_id, t, frame, " + Columns(PostureNames()) +
                           ", t_0m, knee_0m, hip_0m, delta_kappa, delta_tau) VALUES(" +
                           Placeholders(3 + kPostureQuantities.size() + 5) + ")")),
        by_distance(db.Prepare([] {
          auto names = PostureNames();
          for (auto q : kByDistanceExtras) names.emplace_back(q);
          return "INSERT INTO by_distance(trial_id, distance, t, " + Columns(names) + ") VALUES(" +
                 Placeholders(3 + names.size()) + ")";
        }())),
        force(db.Prepare([] {
          std::vector<std::string> names(kForceMetrics.begin(), kForceMetrics.end());
          return "INSERT INTO force_metrics(trial_id, " + Columns(names) + ") VALUES(" + Placeholders(1 + names.size()) + ")";
        }())),
        speed(db.Prepare("INSERT INTO force_speeds(trial_id, name, value) VALUES(?, ?, ?)")),
        curve(db.Prepare("INSERT INTO force_curves(trial_id, idx, normalised_time_pct, relative_force) VALUES(?, ?, ?, ?)")),
        sync(db.Prepare("INSERT INTO sync_quality(trial_id, offset_ms, offset_frames, flagged) VALUES(?, ?, ?, ?)")),
        calibration(db.Prepare(
            "INSERT INTO calibration_quality(trial_id, points, rms_px, max_px, rms_mm, max_mm) VALUES(?, ?, ?, ?, ?, ?)")),
        scale_error(db.Prepare("INSERT INTO calibration_scale_error(trial_id, name, value_mm) VALUES(?, ?, ?)")),
        document(db.Prepare("INSERT INTO results_documents(trial_id, document) VALUES(?, ?)")),
        interval(db.Prepare("INSERT INTO intervals(trial_id, quantity, value, se, lo, hi, largest_source) VALUES(?, ?, ?, ?, ?, ?, ?)")) {
    for (const char* table : {"takeoff_posture", "by_distance", "force_metrics", "force_speeds", "force_curves",
                              "sync_quality", "calibration_quality", "calibration_scale_error", "results_documents",
                              "trial_files", "intervals"})
      clear.push_back(db.Prepare(std::string("DELETE FROM ") + table + " WHERE trial_id = ?"));
  }
  Statement athlete, session, trial, file, takeoff, by_distance, force, speed, curve, sync, calibration, scale_error,
      document, interval;
  std::vector<Statement> clear;
};

ResultsStore::ResultsStore(Database& db) : db_(db), statements_(std::make_unique<Statements>(db)) {}
ResultsStore::~ResultsStore() = default;

int64_t ResultsStore::Store(const Json& results, const std::string& source) {
  const Parsed p = Parse(results, source);
  auto& s = *statements_;

  s.athlete.Reset();
  s.athlete.Bind(1, p.athlete).Bind(2, p.height).Bind(3, p.body_mass).Bind(4, p.total_mass);
  s.athlete.Step();
  const int64_t athlete_id = s.athlete.Int(0);
  s.athlete.Run();

  std::optional<int64_t> session_id;
  if (p.date || p.hill) {
    s.session.Reset();
    s.session.Bind(1, p.date.value_or("")).Bind(2, p.hill.value_or("")).Bind(3, p.conditions);
    s.session.Step();
    session_id = s.session.Int(0);
    s.session.Run();
  }

  s.trial.Reset();
  s.trial.Bind(1, p.key).Bind(2, athlete_id);
  session_id ? s.trial.Bind(3, *session_id) : s.trial.BindNull(3);
  p.round ? s.trial.Bind(4, *p.round) : s.trial.BindNull(4);
  s.trial.Bind(5, p.distance).Bind(6, p.speed).Bind(7, p.total_mass).Bind(8, p.trial_file);
  // analysed_at: the time of storing, as SQL text
  s.trial.Bind(9, [] {
    const auto now = std::chrono::system_clock::to_time_t(std::chrono::system_clock::now());
    char text[32];
    std::strftime(text, sizeof text, "%Y-%m-%dT%H:%M:%SZ", std::gmtime(&now));
    return std::string(text);
  }());
  p.version.empty() ? s.trial.BindNull(10) : s.trial.Bind(10, p.version);
  s.trial.Step();
  const int64_t trial_id = s.trial.Int(0);
  s.trial.Run();

  // Re-storing a trial replaces all of its results.
  for (auto& clear : s.clear) {
    clear.Reset();
    clear.Bind(1, trial_id).Run();
  }
  for (const auto& [role, path, sha] : p.files) {
    s.file.Reset();
    s.file.Bind(1, trial_id).Bind(2, role).Bind(3, path).Bind(4, sha).Run();
  }
  if (p.has_takeoff) {
    s.takeoff.Reset();
    s.takeoff.Bind(1, trial_id);
    for (size_t i = 0; i < p.takeoff.size(); ++i) s.takeoff.Bind(static_cast<int>(i + 2), p.takeoff[i]);
    s.takeoff.Run();
  }
  for (const auto& row : p.by_distance) {
    s.by_distance.Reset();
    s.by_distance.Bind(1, trial_id);
    for (size_t i = 0; i < row.size(); ++i) s.by_distance.Bind(static_cast<int>(i + 2), row[i]);
    s.by_distance.Run();
  }
  if (p.has_force) {
    s.force.Reset();
    s.force.Bind(1, trial_id);
    for (size_t i = 0; i < p.force.size(); ++i) s.force.Bind(static_cast<int>(i + 2), p.force[i]);
    s.force.Run();
    for (const auto& [name, value] : p.speeds) {
      s.speed.Reset();
      s.speed.Bind(1, trial_id).Bind(2, name).Bind(3, value).Run();
    }
    for (size_t i = 0; i < p.curve_t.size(); ++i) {
      s.curve.Reset();
      s.curve.Bind(1, trial_id).Bind(2, static_cast<int64_t>(i)).Bind(3, p.curve_t[i]).Bind(4, p.curve_f[i]).Run();
    }
  }
  if (p.has_sync) {
    s.sync.Reset();
    s.sync.Bind(1, trial_id).Bind(2, p.offset_ms).Bind(3, p.offset_frames);
    p.flagged ? s.sync.Bind(4, *p.flagged) : s.sync.BindNull(4);
    s.sync.Run();
  }
  if (p.has_calibration) {
    s.calibration.Reset();
    s.calibration.Bind(1, trial_id);
    p.points ? s.calibration.Bind(2, *p.points) : s.calibration.BindNull(2);
    s.calibration.Bind(3, p.rms_px).Bind(4, p.max_px).Bind(5, p.rms_mm).Bind(6, p.max_mm).Run();
    for (const auto& [name, value] : p.scale_errors) {
      s.scale_error.Reset();
      s.scale_error.Bind(1, trial_id).Bind(2, name).Bind(3, value).Run();
    }
  }
  for (const auto& [name, value, se, lo, hi, largest] : p.intervals) {
    s.interval.Reset();
    s.interval.Bind(1, trial_id).Bind(2, name).Bind(3, value).Bind(4, se).Bind(5, lo).Bind(6, hi);
    largest.empty() ? s.interval.BindNull(7) : s.interval.Bind(7, largest);
    s.interval.Run();
  }
  s.document.Reset();
  s.document.Bind(1, trial_id).Bind(2, results.dump()).Run();
  return trial_id;
}

void StoreDocuments(Database& db, const std::vector<Json>& documents, const std::vector<std::string>& sources,
                    const std::function<void(size_t, size_t)>& progress) {
  const char* delay = std::getenv("SKJUMP_TEST_STORE_DELAY_MS");
  const int delay_ms = delay ? std::atoi(delay) : 0;
  if (delay_ms > 0) db.Execute("PRAGMA cache_size = 8");
  Database::Transaction transaction(db);
  ResultsStore store(db);
  for (size_t i = 0; i < documents.size(); ++i) {
    store.Store(documents[i], sources.at(i));
    if (progress) progress(i + 1, documents.size());
    if (delay_ms > 0) std::this_thread::sleep_for(std::chrono::milliseconds(delay_ms));
  }
  transaction.Commit();
}

void StoreResults(Database& db, const Json& results, const std::string& source,
                  const std::function<void(size_t, size_t)>& progress) {
  StoreDocuments(db, {results}, {source}, progress);
}

void StoreResultsBatch(Database& db, const std::vector<fs::path>& files,
                       const std::function<void(size_t, size_t)>& progress) {
  // Parse every file first: a bad document is reported before the transaction starts.
  std::vector<Json> documents;
  std::vector<std::string> sources;
  for (const auto& file : files) documents.push_back(ReadJsonFile(file)), sources.push_back(file.string());
  StoreDocuments(db, documents, sources, progress);
}

// ---------------------------------------------------------------------------------------------
const std::vector<std::string>& TrialTableColumns() {
  static const std::vector<std::string> columns = {"id",   "athlete",    "round",   "distance", "speed",
                                                   "mass", "total_mass", "height",  "body_mass", "date",
                                                   "hill", "conditions", "trial",   "video",    "force",
                                                   "calibration", "landmarks"};
  return columns;
}

namespace {

// Edit distance for "did you mean" suggestions.
size_t Distance(const std::string& a, const std::string& b) {
  std::vector<size_t> row(b.size() + 1);
  for (size_t j = 0; j <= b.size(); ++j) row[j] = j;
  for (size_t i = 1; i <= a.size(); ++i) {
    size_t diagonal = row[0];
    row[0] = i;
    for (size_t j = 1; j <= b.size(); ++j) {
      const size_t up = row[j];
      row[j] = std::min({row[j] + 1, row[j - 1] + 1, diagonal + (std::tolower(a[i - 1]) == std::tolower(b[j - 1]) ? 0 : 1)});
      diagonal = up;
    }
  }
  return row[b.size()];
}

}  // namespace

std::vector<TrialRow> ReadTrialTable(const fs::path& csv) {
  const auto table = CsvTable::Read(csv.string());
  const std::string name = csv.string();
  const auto& known = TrialTableColumns();
  for (const auto& column : table.header()) {
    if (std::find(known.begin(), known.end(), column) != known.end()) continue;
    std::string best;
    size_t best_distance = 99;
    for (const auto& k : known)
      if (Distance(column, k) < best_distance) best_distance = Distance(column, k), best = k;
    std::string all;
    for (const auto& k : known) all += (all.empty() ? "" : ", ") + k;
    throw InputError(name, "header", "unknown column '" + VisibleText(column) + "'",
                     (best_distance <= 3 ? "did you mean '" + best + "'? " : "") + "known columns: " + all);
  }
  if (!table.HasColumn("athlete"))
    throw InputError(name, "header", "has no 'athlete' column", "every trial needs the athlete's name (column athlete)");
  if (table.HasColumn("mass") && table.HasColumn("total_mass"))
    throw InputError(name, "header", "has both 'mass' and 'total_mass'", "they are the same quantity: keep one");
  const fs::path base = csv.parent_path();
  auto text = [&](size_t row, const std::string& column) -> std::string {
    return table.HasColumn(column) ? table.Cell(row, table.Column(column)) : std::string();
  };
  auto number = [&](size_t row, const std::string& column) -> std::optional<double> {
    if (!table.HasColumn(column)) return std::nullopt;
    const double v = table.Number(row, table.Column(column));
    return std::isfinite(v) ? std::optional<double>(v) : std::nullopt;
  };
  std::vector<TrialRow> rows;
  std::set<std::string> keys;
  for (size_t r = 0; r < table.rows(); ++r) {
    const std::string where = "line " + std::to_string(table.LineOf(r));
    TrialRow row;
    row.athlete = text(r, "athlete");
    if (row.athlete.empty()) throw InputError(name, where + ", column athlete", "is empty", "name the athlete of every trial");
    if (const auto round = number(r, "round")) {
      if (*round != std::floor(*round) || *round < 0)
        throw InputError(name, where + ", column round", "must be a whole number >= 0");
      row.round = static_cast<int>(*round);
    }
    row.distance = number(r, "distance");
    row.speed = number(r, "speed");
    row.total_mass = table.HasColumn("mass") ? number(r, "mass") : number(r, "total_mass");
    row.height = number(r, "height");
    row.body_mass = number(r, "body_mass");
    if (row.distance && (*row.distance < 0 || *row.distance > 300))
      throw InputError(name, where + ", column distance", "must be between 0 and 300 m");
    if (row.speed && (*row.speed <= 0 || *row.speed > 50))
      throw InputError(name, where + ", column speed", "must be in m/s, between 0 and 50", "convert km/h to m/s (/3.6)");
    if (row.total_mass && (*row.total_mass < 20 || *row.total_mass > 200))
      throw InputError(name, where + ", column mass", "must be between 20 and 200 kg");
    if (row.height && (*row.height < 1 || *row.height > 2.5))
      throw InputError(name, where + ", column height", "must be in m, between 1 and 2.5");
    row.date = text(r, "date");
    row.hill = text(r, "hill");
    if (table.HasColumn("conditions")) row.conditions = text(r, "conditions");
    row.key = text(r, "id");
    for (const char* role : {"trial", "video", "force", "calibration", "landmarks"}) {
      const std::string cell = text(r, role);
      if (cell.empty()) continue;
      const fs::path path = fs::path(cell).is_absolute() ? fs::path(cell) : base / cell;
      if (!fs::is_regular_file(path))
        throw InputError(name, where + ", column " + role, "file " + path.string() + " does not exist",
                         "paths are relative to the trial table's folder");
      row.files[role] = path.lexically_normal();
      row.sha256[role] = Sha256OfFile(path);
      if (std::string(role) == "trial") row.trial_file = row.files[role];
    }
    if (row.key.empty() && row.trial_file) {
      // the id skjump analyze gives the trial: its "id" field, else the file's absolute path
      const Json trial_json = ReadJsonFile(*row.trial_file);
      row.key = trial_json.is_object() && trial_json.contains("id") && trial_json["id"].is_string()
                    ? trial_json["id"].get<std::string>()
                    : fs::absolute(*row.trial_file).lexically_normal().string();
    }
    if (row.key.empty()) {
      if (!row.round)
        throw InputError(name, where, "has neither an id nor a round", "add an id column or the round of every trial");
      row.key = DefaultTrialKey(row.athlete, row.date, *row.round);
    }
    if (!keys.insert(row.key).second)
      throw InputError(name, where, "trial id '" + row.key + "' appears twice",
                       "give every trial its own id (or round for the same athlete and date)");
    rows.push_back(std::move(row));
  }
  return rows;
}

size_t RegisterTrials(Database& db, const std::vector<TrialRow>& rows) {
  Database::Transaction transaction(db);
  auto athlete = db.Prepare(
      "INSERT INTO athletes(name, height, body_mass, total_mass) VALUES(?, ?, ?, ?) "
      "ON CONFLICT(name) DO UPDATE SET height = COALESCE(excluded.height, height), "
      "body_mass = COALESCE(excluded.body_mass, body_mass), total_mass = COALESCE(excluded.total_mass, total_mass) "
      "RETURNING athlete_id");
  auto session = db.Prepare(
      "INSERT INTO sessions(date, hill, conditions) VALUES(?, ?, ?) "
      "ON CONFLICT(date, hill) DO UPDATE SET conditions = COALESCE(excluded.conditions, conditions) "
      "RETURNING session_id");
  auto trial = db.Prepare(
      "INSERT INTO trials(trial_key, athlete_id, session_id, round, distance, speed, total_mass, trial_file, registered_at) "
      "VALUES(?, ?, ?, ?, ?, ?, ?, ?, strftime('%Y-%m-%dT%H:%M:%SZ', 'now')) "
      "ON CONFLICT(trial_key) DO UPDATE SET athlete_id = excluded.athlete_id, "
      "session_id = COALESCE(excluded.session_id, session_id), round = COALESCE(excluded.round, round), "
      "distance = COALESCE(excluded.distance, distance), speed = COALESCE(excluded.speed, speed), "
      "total_mass = COALESCE(excluded.total_mass, total_mass), trial_file = COALESCE(excluded.trial_file, trial_file) "
      "RETURNING trial_id");
  auto file = db.Prepare(
      "INSERT INTO trial_files(trial_id, role, path, sha256) VALUES(?, ?, ?, ?) "
      "ON CONFLICT(trial_id, role) DO UPDATE SET path = excluded.path, sha256 = excluded.sha256");
  for (const auto& row : rows) {
    athlete.Reset();
    athlete.Bind(1, row.athlete).Bind(2, row.height).Bind(3, row.body_mass).Bind(4, std::optional<double>());
    athlete.Step();
    const int64_t athlete_id = athlete.Int(0);
    athlete.Run();
    std::optional<int64_t> session_id;
    if (!row.date.empty() || !row.hill.empty()) {
      session.Reset();
      session.Bind(1, row.date).Bind(2, row.hill).Bind(3, row.conditions);
      session.Step();
      session_id = session.Int(0);
      session.Run();
    }
    trial.Reset();
    trial.Bind(1, row.key).Bind(2, athlete_id);
    session_id ? trial.Bind(3, *session_id) : trial.BindNull(3);
    row.round ? trial.Bind(4, *row.round) : trial.BindNull(4);
    trial.Bind(5, row.distance).Bind(6, row.speed).Bind(7, row.total_mass);
    row.trial_file ? trial.Bind(8, row.trial_file->string()) : trial.BindNull(8);
    trial.Step();
    const int64_t trial_id = trial.Int(0);
    trial.Run();
    for (const auto& [role, path] : row.files) {
      file.Reset();
      file.Bind(1, trial_id).Bind(2, role).Bind(3, path.string()).Bind(4, row.sha256.at(role)).Run();
    }
  }
  transaction.Commit();
  return rows.size();
}

}  // namespace skjump::study
