// The study database: schema versions and migrations, storing and replacing results,
// all-or-nothing writes, trial tables.
#include "study/results_store.h"

#include <cmath>
#include <fstream>
#include <sstream>
#include <unistd.h>

#include <gtest/gtest.h>
#include <sqlite3.h>

#include "core/error.h"
#include "study/database.h"
#include "core/sha256.h"
#include "study/study_data.h"

namespace fs = std::filesystem;

namespace skjump::study {
namespace {

class TempDir {
 public:
  TempDir() {
    path_ = fs::temp_directory_path() / ("study_test_" + std::to_string(::getpid()) + "_" + std::to_string(counter_++));
    fs::remove_all(path_);
    fs::create_directories(path_);
  }
  ~TempDir() { fs::remove_all(path_); }
  const fs::path& path() const { return path_; }

 private:
  static inline int counter_ = 0;
  fs::path path_;
};

Json Results(const std::string& id, const std::string& athlete, double tau, int round = 1) {
  Json by_distance = Json::array();
  for (int d = 0; d <= 5; ++d) by_distance.push_back({{"distance", d}, {"tau", tau - 3 * d}, {"epsilon", 120 + 4 * d}, {"dVy", -0.1 * d}});
  return {{"software_version", "0.1.0"},
          {"trial",
           {{"id", id},
            {"file", id + "/trial.json"},
            {"athlete", {{"name", athlete}, {"height", 1.75}, {"body_mass", 61.6}, {"total_mass", 72.1}}},
            {"session", {{"date", "2024-01-15"}, {"hill", "hakuba_k90"}}},
            {"round", round},
            {"distance", 90.5},
            {"speed", 23.4}}},
          {"inputs", {{"video", {{"path", "video.mp4"}, {"sha256", "ab"}}}, {"landmarks", nullptr}}},
          {"takeoff_posture", {{"t", 0.0}, {"frame", 170.5}, {"tau", tau}, {"epsilon", 120.0}, {"kappa", nullptr}}},
          {"photocell_0m", {{"t", 0.0}, {"knee_0m", 150.0}, {"hip_0m", 118.0}}},
          {"by_distance", by_distance},
          {"delta_kappa", 4.0},
          {"delta_tau", -15.0},
          {"force",
           {{"Fmax1", 16.4}, {"Fmax2", 20.3}, {"F2_F1", 20.3 / 16.4}, {"speeds", {{"v_6_0", 23.4}}},
            {"curve", {{"normalised_time_pct", {0, 50, 100}}, {"relative_force", {1.0, 1.4, 1.0}}}}}},
          {"sync", {{"offset_ms", 0.5}, {"offset_frames", 0.12}, {"flagged", false}}},
          {"calibration", {{"points", 4}, {"rms_px", 0.3}, {"rms_mm", 2.0}, {"scale_error_05m_mm", {{"x", 33.4}, {"y", 23.6}}}}}};
}

int64_t Count(const Database& db, const std::string& table) {
  auto s = db.Prepare("SELECT COUNT(*) FROM " + table);
  s.Step();
  return s.Int(0);
}

double Value(const Database& db, const std::string& sql) {
  auto s = db.Prepare(sql);
  EXPECT_TRUE(s.Step()) << sql;
  return s.Double(0);
}

std::string FileBytes(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  std::stringstream buffer;
  buffer << in.rdbuf();
  return buffer.str();
}

TEST(DatabaseTest, NewDatabaseHasTheCurrentSchemaInWalMode) {
  TempDir dir;
  Database db(dir.path() / "s.db", Database::Mode::kReadWrite);
  EXPECT_EQ(db.SchemaVersion(), CurrentSchemaVersion());
  EXPECT_EQ(CurrentSchemaVersion(), 3);
  auto mode = db.Prepare("PRAGMA journal_mode");
  mode.Step();
  EXPECT_EQ(mode.Text(0), "wal");
  const auto tables = db.Tables();
  for (const char* t : {"athletes", "sessions", "trials", "trial_files", "takeoff_posture", "by_distance",
                        "force_metrics", "force_curves", "sync_quality", "calibration_quality", "results_documents", "intervals"})
    EXPECT_NE(std::find(tables.begin(), tables.end(), t), tables.end()) << t;
  EXPECT_EQ(db.IntegrityCheck(), "ok");
}

TEST(DatabaseTest, OlderDatabaseIsMigratedKeepingItsRows) {
  TempDir dir;
  const fs::path path = dir.path() / "v1.db";
  CreateDatabaseAtVersion(path, 1);
  {
    sqlite3* raw = nullptr;
    ASSERT_EQ(sqlite3_open(path.c_str(), &raw), SQLITE_OK);
    ASSERT_EQ(sqlite3_exec(raw,
                           "INSERT INTO athletes(name) VALUES('K.F.');"
                           "INSERT INTO trials(trial_key, athlete_id, distance, registered_at) VALUES('t1', 1, 95, 'x');",
                           nullptr, nullptr, nullptr),
              SQLITE_OK);
    sqlite3_close(raw);
  }
  // read-only refuses the old version, naming the fix
  try {
    Database ro(path, Database::Mode::kReadOnly);
    FAIL() << "an old schema must be refused read-only";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("db migrate"), std::string::npos);
  }
  Database db(path, Database::Mode::kReadWrite);
  EXPECT_EQ(db.SchemaVersion(), 3);
  EXPECT_EQ(Count(db, "trials"), 1);
  EXPECT_DOUBLE_EQ(Value(db, "SELECT distance FROM trials"), 95.0);
  EXPECT_EQ(Count(db, "force_curves"), 0);  // the table of version 2 exists
  EXPECT_EQ(Count(db, "intervals"), 0);     // and of version 3
  // and results can now be stored over the registered trial
  StoreResults(db, Results("t1", "K.F.", 74.0));
  EXPECT_EQ(Count(db, "trials"), 1);
  EXPECT_EQ(Count(db, "force_curves"), 3);
}

TEST(DatabaseTest, NewerSchemaVersionIsRefusedAndLeftUntouched) {
  TempDir dir;
  const fs::path path = dir.path() / "future.db";
  {
    sqlite3* raw = nullptr;
    ASSERT_EQ(sqlite3_open(path.c_str(), &raw), SQLITE_OK);
    ASSERT_EQ(sqlite3_exec(raw, "CREATE TABLE x(a); PRAGMA user_version = 99;", nullptr, nullptr, nullptr), SQLITE_OK);
    sqlite3_close(raw);
  }
  const std::string before = FileBytes(path);
  for (auto mode : {Database::Mode::kReadWrite, Database::Mode::kReadOnly}) {
    try {
      Database db(path, mode);
      FAIL() << "a newer schema must be refused";
    } catch (const InputError& e) {
      EXPECT_NE(std::string(e.what()).find("99"), std::string::npos) << e.what();
    }
  }
  EXPECT_EQ(FileBytes(path), before);
  EXPECT_FALSE(fs::exists(path.string() + "-wal"));
}

TEST(DatabaseTest, NotADatabaseOrMissingIsAnInputError) {
  TempDir dir;
  const fs::path junk = dir.path() / "junk.db";
  std::ofstream(junk) << "this is not sqlite, just text that is long enough to be a header........";
  EXPECT_THROW(Database(junk, Database::Mode::kReadWrite), InputError);
  EXPECT_THROW(Database(dir.path() / "none.db", Database::Mode::kReadOnly), InputError);
  EXPECT_FALSE(fs::exists(dir.path() / "none.db"));
  EXPECT_THROW(Database(dir.path() / "no" / "folder.db", Database::Mode::kReadWrite), InputError);
}

TEST(ResultsStoreTest, StoresEveryPartOfTheDocument) {
  TempDir dir;
  Database db(dir.path() / "s.db", Database::Mode::kReadWrite);
  StoreResults(db, Results("a/1", "K.F.", 74.0));
  EXPECT_EQ(Count(db, "athletes"), 1);
  EXPECT_EQ(Count(db, "sessions"), 1);
  EXPECT_EQ(Count(db, "trials"), 1);
  EXPECT_EQ(Count(db, "by_distance"), 6);
  EXPECT_EQ(Count(db, "trial_files"), 2);  // video and the trial file (landmarks null)
  EXPECT_EQ(Count(db, "force_speeds"), 1);
  EXPECT_EQ(Count(db, "calibration_scale_error"), 2);
  EXPECT_DOUBLE_EQ(Value(db, "SELECT tau FROM takeoff_posture"), 74.0);
  EXPECT_TRUE(std::isnan(Value(db, "SELECT kappa FROM takeoff_posture")));  // null stays NULL
  EXPECT_DOUBLE_EQ(Value(db, "SELECT tau FROM by_distance WHERE distance = 3"), 65.0);
  EXPECT_DOUBLE_EQ(Value(db, "SELECT F2_F1 FROM force_metrics"), 20.3 / 16.4);
  EXPECT_DOUBLE_EQ(Value(db, "SELECT flagged FROM sync_quality"), 0.0);
  EXPECT_DOUBLE_EQ(Value(db, "SELECT hip_0m FROM takeoff_posture"), 118.0);

  const auto data = LoadStudyData(db);
  ASSERT_EQ(data.trials.size(), 1u);
  EXPECT_DOUBLE_EQ(data.trials[0].values[MetricIndex("tau_3m")], 65.0);
  EXPECT_DOUBLE_EQ(data.trials[0].values[MetricIndex("epsilon_0m")], 120.0);
  EXPECT_DOUBLE_EQ(data.trials[0].values[MetricIndex("hip_0m")], 118.0);  // photocell value
  EXPECT_DOUBLE_EQ(data.trials[0].values[MetricIndex("distance")], 90.5);
  EXPECT_DOUBLE_EQ(data.trials[0].values[MetricIndex("dVy_5m")], -0.5);
  EXPECT_EQ(data.trials[0].curve_t.size(), 3u);
}

// results.json's "uncertainty" (docs/uncertainty.md) -> table intervals -> the trials' and the
// athlete means' measurement standard errors.
Json WithIntervals(Json results, double tau_se) {
  auto interval = [](double value, double se, const char* largest) {
    return Json{{"value", value}, {"se", se}, {"lo", value - 2 * se}, {"hi", value + 2 * se}, {"valid_draws", 200},
                {"shares", {{largest, 0.7}, {"tracking", 0.3}}}};
  };
  results["uncertainty"] = {{"draws", 200}, {"share_draws", 50}, {"seed", 1}, {"confidence", 0.95}, {"sources", Json::array()},
                            {"quantities", {{"takeoff_posture.tau", interval(results["takeoff_posture"]["tau"], tau_se, "seeds")},
                                            {"by_distance.2.tau", interval(60, 2 * tau_se, "calibration")},
                                            {"force.Fmax1", interval(16.4, 0.05, "equipment")}}}};
  return results;
}

TEST(ResultsStoreTest, IntervalsAreStoredAndCarriedIntoTheAthleteMeans) {
  TempDir dir;
  Database db(dir.path() / "s.db", Database::Mode::kReadWrite);
  StoreResults(db, WithIntervals(Results("t1", "K.F.", 74.0), 1.0));
  StoreResults(db, WithIntervals(Results("t2", "K.F.", 70.0, 2), 1.0));
  StoreResults(db, WithIntervals(Results("t1", "K.F.", 74.0), 1.0));  // again: replaced, not duplicated
  EXPECT_EQ(Count(db, "intervals"), 6);
  auto largest = db.Prepare("SELECT largest_source, lo, hi FROM intervals WHERE quantity = 'takeoff_posture.tau' ORDER BY trial_id");
  ASSERT_TRUE(largest.Step());
  EXPECT_EQ(largest.Text(0), "seeds");
  EXPECT_DOUBLE_EQ(largest.Double(1), 72.0);
  EXPECT_DOUBLE_EQ(largest.Double(2), 76.0);
  const StudyData data = LoadStudyData(db);
  ASSERT_EQ(data.trials.size(), 2u);
  EXPECT_DOUBLE_EQ(data.trials[0].se[MetricIndex("tau")], 1.0);
  EXPECT_DOUBLE_EQ(data.trials[0].se[MetricIndex("tau_2m")], 2.0);
  EXPECT_DOUBLE_EQ(data.trials[0].se[MetricIndex("Fmax1")], 0.05);
  EXPECT_TRUE(std::isnan(data.trials[0].se[MetricIndex("epsilon")]));  // not propagated
  const auto means = AthleteMeans(data);
  ASSERT_EQ(means.size(), 1u);
  EXPECT_NEAR(means[0].se[MetricIndex("tau")], std::sqrt(2.0) / 2, 1e-12);  // sqrt(1 + 1) / 2
}

TEST(ResultsStoreTest, RestoringATrialReplacesItsResults) {
  TempDir dir;
  Database db(dir.path() / "s.db", Database::Mode::kReadWrite);
  StoreResults(db, Results("a/1", "K.F.", 74.0));
  StoreResults(db, Results("a/2", "K.F.", 75.0, 2));
  auto changed = Results("a/1", "K.F.", 80.0);
  changed["by_distance"].erase(5);  // fewer rows this time
  changed["force"] = nullptr;       // no force recording any more
  StoreResults(db, changed);
  EXPECT_EQ(Count(db, "trials"), 2);
  EXPECT_EQ(Count(db, "athletes"), 1);
  EXPECT_EQ(Count(db, "takeoff_posture"), 2);
  EXPECT_EQ(Count(db, "by_distance"), 11);
  EXPECT_EQ(Count(db, "force_metrics"), 1);
  EXPECT_EQ(Count(db, "force_curves"), 3);
  EXPECT_EQ(Count(db, "results_documents"), 2);
  EXPECT_DOUBLE_EQ(Value(db, "SELECT p.tau FROM takeoff_posture p JOIN trials t USING(trial_id) WHERE trial_key = 'a/1'"), 80.0);
  EXPECT_DOUBLE_EQ(Value(db, "SELECT p.tau FROM takeoff_posture p JOIN trials t USING(trial_id) WHERE trial_key = 'a/2'"), 75.0);
}

TEST(ResultsStoreTest, ABadDocumentInABatchLeavesTheDatabaseAsItWas) {
  TempDir dir;
  Database db(dir.path() / "s.db", Database::Mode::kReadWrite);
  StoreResults(db, Results("a/1", "K.F.", 74.0));
  const fs::path good = dir.path() / "good.json", bad = dir.path() / "bad.json";
  std::ofstream(good) << Results("a/1", "K.F.", 99.0).dump();
  auto broken = Results("b/1", "N.K.", 70.0);
  broken["by_distance"][2]["tau"] = "seventy";  // wrong type: found while storing the 2nd document
  std::ofstream(bad) << broken.dump();
  try {
    StoreResultsBatch(db, {good, bad});
    FAIL() << "the bad document must be refused";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("by_distance[2].tau"), std::string::npos) << e.what();
  }
  EXPECT_EQ(Count(db, "trials"), 1);
  EXPECT_EQ(Count(db, "athletes"), 1);
  EXPECT_DOUBLE_EQ(Value(db, "SELECT tau FROM takeoff_posture"), 74.0);
  EXPECT_EQ(db.IntegrityCheck(), "ok");
}

TEST(ResultsStoreTest, RequiresAnIdAndAnAthlete) {
  TempDir dir;
  Database db(dir.path() / "s.db", Database::Mode::kReadWrite);
  auto doc = Results("x", "K.F.", 74);
  doc["trial"].erase("id");
  doc["trial"].erase("file");
  EXPECT_THROW(StoreResults(db, doc), InputError);
  doc = Results("x", "K.F.", 74);
  doc["trial"]["athlete"].erase("name");
  EXPECT_THROW(StoreResults(db, doc), InputError);
  EXPECT_EQ(Count(db, "trials"), 0);
}

TEST(TrialTableTest, RegistersACompetitionAndKeepsItUnderResults) {
  TempDir dir;
  std::ofstream(dir.path() / "video1.mp4") << "abc";
  std::ofstream(dir.path() / "trials.csv") << "athlete,round,distance,speed,mass,date,hill,video\n"
                                              "K.F.,1,95,23.72,72.1,2024-01-15,hakuba_k90,video1.mp4\n"
                                              "N.K.,1,93,23.75,70.0,2024-01-15,hakuba_k90,\n"
                                              "K.F.,2,91.5,23.6,72.1,2024-01-15,hakuba_k90,\n";
  const auto rows = ReadTrialTable(dir.path() / "trials.csv");
  ASSERT_EQ(rows.size(), 3u);
  EXPECT_EQ(rows[0].key, "K.F./2024-01-15/1");
  // SHA-256 of "abc" (FIPS 180-2 example)
  EXPECT_EQ(rows[0].sha256.at("video"), "ba7816bf8f01cfea414140de5dae2223b00361a396177a9cb410ff61f20015ad");
  Database db(dir.path() / "s.db", Database::Mode::kReadWrite);
  EXPECT_EQ(RegisterTrials(db, rows), 3u);
  EXPECT_EQ(Count(db, "athletes"), 2);
  EXPECT_EQ(Count(db, "trials"), 3);
  // results without a distance keep the registered distance; a second import changes nothing else
  auto doc = Results("K.F./2024-01-15/1", "K.F.", 74.0);
  doc["trial"].erase("distance");
  StoreResults(db, doc);
  RegisterTrials(db, rows);
  EXPECT_EQ(Count(db, "trials"), 3);
  EXPECT_DOUBLE_EQ(Value(db, "SELECT distance FROM trials WHERE trial_key = 'K.F./2024-01-15/1'"), 95.0);
  EXPECT_EQ(Count(db, "takeoff_posture"), 1);
}

TEST(TrialTableTest, ATrialFileGivesTheIdAnalyzeUses) {
  TempDir dir;
  std::ofstream(dir.path() / "with_id.json") << R"({"id": "hakuba/2024/K.F./1"})";
  std::ofstream(dir.path() / "without_id.json") << "{}";
  std::ofstream(dir.path() / "t.csv") << "athlete,trial\nK.F.,with_id.json\nN.K.,without_id.json\n";
  const auto rows = ReadTrialTable(dir.path() / "t.csv");
  ASSERT_EQ(rows.size(), 2u);
  EXPECT_EQ(rows[0].key, "hakuba/2024/K.F./1");
  EXPECT_EQ(rows[1].key, fs::absolute(dir.path() / "without_id.json").lexically_normal().string());
  EXPECT_EQ(rows[1].sha256.at("trial"), Sha256Hex("{}"));
}

TEST(TrialTableTest, BadTablesAreRefusedWithTheirLine) {
  TempDir dir;
  auto expect_error = [&](const std::string& text, const std::string& expected) {
    std::ofstream(dir.path() / "t.csv") << text;
    try {
      ReadTrialTable(dir.path() / "t.csv");
      ADD_FAILURE() << "accepted: " << text;
    } catch (const InputError& e) {
      EXPECT_NE(std::string(e.what()).find(expected), std::string::npos) << e.what();
    }
  };
  expect_error("athlet,round,distance\nK.F.,1,95\n", "did you mean 'athlete'");
  expect_error("name,round\nK.F.,1\n", "unknown column 'name'");
  expect_error("round,distance\n1,95\n", "no 'athlete' column");
  expect_error("athlete,round,distance\nK.F.,1,95\n,2,90\n", "line 3");
  expect_error("athlete,round,distance\nK.F.,1.5,95\n", "whole number");
  expect_error("athlete,round,distance\nK.F.,1,far\n", "line 2");
  expect_error("athlete,round,speed\nK.F.,1,85\n", "m/s");
  expect_error("athlete,round\nK.F.,1\nK.F.,1\n", "appears twice");
  expect_error("athlete,round,video\nK.F.,1,missing.mp4\n", "does not exist");
}

TEST(MetricCatalogueTest, NamesResolveAndUnknownNamesAreUsageErrors) {
  EXPECT_EQ(Metrics()[MetricIndex("takeoff.tau")].name, "tau");
  EXPECT_EQ(Metrics()[MetricIndex("by_distance.tau_0m")].name, "tau_0m");
  EXPECT_EQ(Metrics()[MetricIndex("by_distance.knee_0m")].group, "by_distance");
  EXPECT_EQ(Metrics()[MetricIndex("knee_0m")].group, "photocell");
  EXPECT_THROW(MetricIndex("epsilon_6m"), UsageError);
  EXPECT_THROW(MetricIndex("F2F1"), UsageError);
  try {
    MetricIndex("Epsilon_0m");
  } catch (const UsageError& e) {
    EXPECT_NE(std::string(e.what()).find("epsilon_0m"), std::string::npos) << e.what();
  }
  EXPECT_EQ(MetricIndices({"tau, kappa", "tau"}).size(), 2u);
  EXPECT_EQ(MetricIndices({"all"}).size(), Metrics().size());
}

}  // namespace
}  // namespace skjump::study
