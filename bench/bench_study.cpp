// Study database speed: storing 1,000 trials' results documents (one transaction) and the study
// report over them (read + statistics + CSV + HTML). Baseline in the same run: parsing the
// same 1,000 JSON documents alone. Targets: insert < 2 s, report < 1 s.
#include <cmath>
#include <filesystem>
#include <random>
#include <string>
#include <unistd.h>
#include <vector>

#include <benchmark/benchmark.h>

#include "core/json_file.h"
#include "study/database.h"
#include "study/quantities.h"
#include "study/report_html.h"
#include "study/results_store.h"
#include "study/study_data.h"
#include "study/study_report.h"

namespace fs = std::filesystem;
using namespace skjump;

namespace {

constexpr int kTrials = 1000;

// 100 athletes x 10 trials (rounds 1-2), every section of results.json filled.
const std::vector<std::string>& Documents() {
  static const std::vector<std::string> documents = [] {
    std::mt19937 rng(42);
    std::normal_distribution<double> noise(0.0, 1.0);
    std::vector<std::string> out;
    for (int i = 0; i < kTrials; ++i) {
      const int athlete = i / 10;
      const double eps0 = 108 + 24 * ((athlete * 37) % 100) / 99.0 + noise(rng);
      Json by_distance = Json::array();
      for (int d = 0; d <= study::kMaxDistance; ++d) {
        Json row = {{"distance", d}, {"t", 0.0446 * d}};
        for (auto q : study::kPostureQuantities) row[std::string(q)] = 50 + 10 * noise(rng);
        row["epsilon"] = eps0 + 6 * d;
        for (auto q : study::kByDistanceExtras) row[std::string(q)] = 0.1 * d + 0.01 * noise(rng);
        by_distance.push_back(row);
      }
      Json takeoff = {{"t", 0.0}, {"frame", 170.5}};
      for (auto q : study::kPostureQuantities) takeoff[std::string(q)] = 50 + 10 * noise(rng);
      Json force = Json::object();
      for (auto q : study::kForceMetrics) force[std::string(q)] = 18 + noise(rng);
      force["F2_F1"] = 1.05 + 0.45 * (athlete % 12) / 11.0 + 0.03 * noise(rng);
      force["speeds"] = {{"v_12_10", 23.1}, {"v_6_0", 23.4}};
      std::vector<double> t(101), f(101);
      for (int k = 0; k <= 100; ++k) t[k] = k, f[k] = 1 + 0.5 * std::sin(M_PI * k / 100.0) + 0.01 * noise(rng);
      force["curve"] = {{"normalised_time_pct", t}, {"relative_force", f}};
      const Json doc = {
          {"software_version", "0.1.0"},
          {"trial",
           {{"id", "bench/" + std::to_string(i)},
            {"file", "trial" + std::to_string(i) + ".json"},
            {"athlete", {{"name", "Athlete " + std::to_string(athlete)}, {"height", 1.72}, {"body_mass", 61}, {"total_mass", 71.5}}},
            {"session", {{"date", "2024-01-" + std::to_string(10 + i % 5)}, {"hill", "hakuba_k90"}}},
            {"round", 1 + i % 2},
            {"distance", 80 + 5 * noise(rng)},
            {"speed", 23.4 + 0.2 * noise(rng)}}},
          {"inputs", {{"video", {{"path", "video.mp4"}, {"sha256", std::string(64, 'a')}}},
                      {"force", {{"path", "force.csv"}, {"sha256", std::string(64, 'b')}}}}},
          {"takeoff_posture", takeoff},
          {"photocell_0m", {{"t", 0.0}, {"knee_0m", 150 + noise(rng)}, {"hip_0m", 118 + noise(rng)}}},
          {"by_distance", by_distance},
          {"delta_kappa", 5 + noise(rng)},
          {"delta_tau", -20 + 0.3 * (eps0 - 120) + noise(rng)},
          {"force", force},
          {"sync", {{"offset_ms", noise(rng)}, {"offset_frames", 0.2 * noise(rng)}, {"flagged", false}}},
          {"calibration", {{"points", 4}, {"rms_px", 0.3}, {"max_px", 0.5}, {"rms_mm", 2}, {"max_mm", 3},
                           {"scale_error_05m_mm", {{"x", 33.4}, {"y", 23.6}}}}}};
      out.push_back(doc.dump());
    }
    return out;
  }();
  return documents;
}

fs::path TempDb(const std::string& name) {
  const fs::path path = fs::temp_directory_path() / ("bench_study_" + std::to_string(::getpid()) + "_" + name + ".db");
  for (const char* suffix : {"", "-wal", "-shm"}) fs::remove(path.string() + suffix);
  return path;
}

void RemoveDb(const fs::path& path) {
  for (const char* suffix : {"", "-wal", "-shm"}) fs::remove(path.string() + suffix);
}

// Baseline: parse the 1,000 documents.
void BM_ParseDocuments(benchmark::State& state) {
  const auto& documents = Documents();
  for (auto _ : state) {
    size_t n = 0;
    for (const auto& text : documents) n += Json::parse(text).size();
    benchmark::DoNotOptimize(n);
  }
  state.counters["documents"] = kTrials;
}
BENCHMARK(BM_ParseDocuments)->Unit(benchmark::kMillisecond);

// Parse + store the 1,000 documents in one transaction into a new database.
void BM_InsertResults(benchmark::State& state) {
  const auto& documents = Documents();
  for (auto _ : state) {
    state.PauseTiming();
    const fs::path path = TempDb("insert");
    state.ResumeTiming();
    {
      study::Database db(path, study::Database::Mode::kReadWrite);
      study::Database::Transaction transaction(db);
      study::ResultsStore store(db);
      for (const auto& text : documents) store.Store(Json::parse(text), "bench");
      transaction.Commit();
    }
    state.PauseTiming();
    RemoveDb(path);
    state.ResumeTiming();
  }
  state.counters["trials"] = kTrials;
}
BENCHMARK(BM_InsertResults)->Unit(benchmark::kMillisecond)->Iterations(3);

// Re-storing the same 1,000 trials (each replaces its old rows).
void BM_ReplaceResults(benchmark::State& state) {
  const auto& documents = Documents();
  const fs::path path = TempDb("replace");
  study::Database db(path, study::Database::Mode::kReadWrite);
  auto store_all = [&] {
    study::Database::Transaction transaction(db);
    study::ResultsStore store(db);
    for (const auto& text : documents) store.Store(Json::parse(text), "bench");
    transaction.Commit();
  };
  store_all();
  for (auto _ : state) store_all();
  RemoveDb(path);
}
BENCHMARK(BM_ReplaceResults)->Unit(benchmark::kMillisecond)->Iterations(3);

// The study report over the 1,000 trials: read, every table, CSV text and the HTML page.
void BM_StudyReport(benchmark::State& state) {
  const auto& documents = Documents();
  const fs::path path = TempDb("report");
  {
    study::Database db(path, study::Database::Mode::kReadWrite);
    study::Database::Transaction transaction(db);
    study::ResultsStore store(db);
    for (const auto& text : documents) store.Store(Json::parse(text), "bench");
    transaction.Commit();
  }
  size_t rows = 0;
  for (auto _ : state) {
    study::Database db(path, study::Database::Mode::kReadOnly);
    const auto data = study::LoadStudyData(db);
    const auto report = study::BuildStudyReport(data, study::StudyOptions());
    size_t bytes = 0;
    rows = 0;
    for (const auto& table : report.tables) bytes += study::TableCsv(table).size(), rows += table.rows.size();
    bytes += study::StudyHtml(report, "bench", "").size();
    benchmark::DoNotOptimize(bytes);
  }
  state.counters["table_rows"] = static_cast<double>(rows);
  RemoveDb(path);
}
BENCHMARK(BM_StudyReport)->Unit(benchmark::kMillisecond)->Iterations(3);

}  // namespace

BENCHMARK_MAIN();
