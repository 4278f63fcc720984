// skjump db: the study database — store results documents, register a competition's trials
// from a CSV table, export tables to CSV / XLSX, show what is in it, migrate its schema.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <iostream>
#include <unistd.h>

#include "apps/commands.h"
#include "core/error.h"
#include "core/json_file.h"
#include "core/output_files.h"
#include "study/database.h"
#include "study/results_store.h"
#include "study/study_data.h"
#include "study/study_report.h"
#include "study/xlsx_export.h"

namespace fs = std::filesystem;

namespace skjump::apps {
namespace {

fs::path DatabaseOrDefault(const std::string& db, const fs::path& next_to) {
  return db.empty() ? study::DefaultDatabasePath(next_to) : fs::path(db);
}

// A database table (or "study_trials", the study's wide per-trial table) as a study Table.
study::Table ExportTable(const study::Database& db, const std::string& name) {
  if (name == "study_trials") {
    auto table = study::TrialTable(study::LoadStudyData(db));
    table.name = "study_trials";
    return table;
  }
  const auto tables = db.Tables();
  if (std::find(tables.begin(), tables.end(), name) == tables.end()) {
    std::string all = "study_trials";
    for (const auto& t : tables) all += ", " + t;
    throw UsageError("--table: no table '" + name + "' in " + db.path().string() + " (tables: " + all + ")");
  }
  study::Table table;
  table.name = table.title = name;
  auto statement = db.Prepare("SELECT * FROM \"" + name + "\"");  // name checked against the schema above
  for (int c = 0; c < statement.ColumnCount(); ++c) table.header.push_back(statement.ColumnName(c));
  while (statement.Step()) {
    std::vector<study::Cell> row;
    for (int c = 0; c < statement.ColumnCount(); ++c) {
      if (statement.IsNull(c)) {
        row.emplace_back(std::nan(""));
      } else if (statement.IsNumber(c)) {
        row.emplace_back(statement.Double(c));
      } else {
        row.emplace_back(statement.Text(c));
      }
    }
    table.rows.push_back(std::move(row));
  }
  return table;
}

}  // namespace

void AddDbCommand(CLI::App& app) {
  auto* db_cmd = app.add_subcommand("db", "The study database: store results, register trials, export tables");
  db_cmd->require_subcommand(1);

  // --- db add ---------------------------------------------------------------------------------
  {
    auto* cmd = db_cmd->add_subcommand("add", "Store results.json documents of skjump analyze (one transaction for all)");
    struct Options {
      std::vector<std::string> files;
      std::string db;
      bool json = false;
    };
    auto options = std::make_shared<Options>();
    cmd->add_option("results", options->files, "results.json files")->required()->check(CLI::ExistingFile);
    cmd->add_option("--db", options->db, "Study database (default: skjump.db next to the first results file)");
    cmd->add_flag("--json", options->json, "Print what was stored as JSON");
    cmd->callback([options] {
      const fs::path path = DatabaseOrDefault(options->db, options->files.front());
      std::vector<fs::path> files(options->files.begin(), options->files.end());
      // Parse errors are reported before the database is opened (nothing is created or changed).
      for (const auto& f : files) ReadJsonFile(f);
      study::Database db(path, study::Database::Mode::kReadWrite);
      const bool verbose = std::getenv("SKJUMP_TEST_STORE_DELAY_MS") != nullptr;
      study::StoreResultsBatch(db, files, [&](size_t i, size_t n) {
        if (verbose || i == n || i % std::max<size_t>(1, n / 20) == 0)
          std::cerr << "stored " << i << "/" << n << "\n";
      });
      if (options->json) {
        std::cout << DumpJson({{"db", path.string()}, {"stored", files.size()}, {"schema_version", db.SchemaVersion()}});
      } else {
        std::cout << "stored " << files.size() << " results document(s) in " << path.string() << "\n";
      }
    });
  }

  // --- db import-trials -----------------------------------------------------------------------
  {
    auto* cmd = db_cmd->add_subcommand(
        "import-trials",
        "Register a table of trials (CSV: athlete, round, distance, speed, mass, files) in one transaction");
    struct Options {
      std::string csv, db;
      bool json = false;
    };
    auto options = std::make_shared<Options>();
    std::string columns;
    for (const auto& c : study::TrialTableColumns()) columns += (columns.empty() ? "" : ", ") + c;
    cmd->add_option("csv", options->csv, "Trial table; columns: " + columns + " (athlete required)")
        ->required()
        ->check(CLI::ExistingFile);
    cmd->add_option("--db", options->db, "Study database (default: skjump.db next to the CSV)");
    cmd->add_flag("--json", options->json, "Print what was registered as JSON");
    cmd->callback([options] {
      const auto rows = study::ReadTrialTable(options->csv);  // validated before the database is touched
      const fs::path path = DatabaseOrDefault(options->db, options->csv);
      study::Database db(path, study::Database::Mode::kReadWrite);
      const size_t n = study::RegisterTrials(db, rows);
      if (options->json) {
        Json ids = Json::array();
        for (const auto& r : rows) ids.push_back(r.key);
        std::cout << DumpJson({{"db", path.string()}, {"registered", n}, {"trials", ids}});
      } else {
        std::cout << "registered " << n << " trial(s) in " << path.string() << "\n";
      }
    });
  }

  // --- db export ------------------------------------------------------------------------------
  {
    auto* cmd = db_cmd->add_subcommand("export", "Export tables to CSV (--out) or an XLSX workbook (--xlsx)");
    struct Options {
      std::string db = "skjump.db", out, xlsx;
      std::vector<std::string> tables;
      bool force = false;
    };
    auto options = std::make_shared<Options>();
    cmd->add_option("--db", options->db, "Study database")->capture_default_str();
    cmd->add_option("--table", options->tables,
                    "Table(s): a database table (trials, takeoff_posture, by_distance, force_metrics, ...) or "
                    "study_trials (every trial with every study metric); default: all (XLSX) / study_trials (CSV)");
    cmd->add_option("--out", options->out, "CSV file (one table)");
    cmd->add_option("--xlsx", options->xlsx, "XLSX workbook (one sheet per table)");
    cmd->add_flag("--force", options->force, "Replace existing output files");
    cmd->callback([options] {
      if (options->out.empty() == options->xlsx.empty()) throw UsageError("give exactly one of --out FILE.csv or --xlsx FILE.xlsx");
      if (!options->out.empty() && options->tables.size() > 1)
        throw UsageError("--out writes one table; use --xlsx for several");
      const fs::path target = options->out.empty() ? fs::path(options->xlsx) : fs::path(options->out);
      CheckWritable(target, options->force);
      study::Database db(options->db, study::Database::Mode::kReadOnly);
      std::vector<std::string> names = options->tables;
      if (names.empty()) {
        names = {"study_trials"};
        if (!options->xlsx.empty())
          for (const auto& t : db.Tables())
            if (t != "results_documents") names.push_back(t);
      }
      std::vector<study::Table> tables;
      for (const auto& n : names) tables.push_back(ExportTable(db, n));
      if (!options->out.empty()) {
        WriteFileAtomically(target, study::TableCsv(tables.front()), options->force);
      } else {
        const fs::path temporary = target.string() + ".tmp-" + std::to_string(::getpid()) + ".xlsx";
        try {
          study::WriteXlsx(tables, temporary);
          fs::rename(temporary, target);
        } catch (...) {
          std::error_code ec;
          fs::remove(temporary, ec);
          throw;
        }
      }
      std::cout << "exported " << tables.size() << " table(s) to " << target.string() << "\n";
    });
  }

  // --- db info / migrate ----------------------------------------------------------------------
  {
    auto* cmd = db_cmd->add_subcommand("info", "Schema version, integrity and row counts of a study database");
    struct Options {
      std::string db = "skjump.db";
      bool json = false;
    };
    auto options = std::make_shared<Options>();
    cmd->add_option("--db", options->db, "Study database")->capture_default_str();
    cmd->add_flag("--json", options->json, "Print as JSON");
    cmd->callback([options] {
      study::Database db(options->db, study::Database::Mode::kReadOnly);
      Json counts = Json::object();
      for (const auto& t : db.Tables()) {
        auto s = db.Prepare("SELECT COUNT(*) FROM \"" + t + "\"");
        s.Step();
        counts[t] = s.Int(0);
      }
      auto journal = db.Prepare("PRAGMA journal_mode");
      journal.Step();
      const Json info = {{"db", options->db},
                         {"schema_version", db.SchemaVersion()},
                         {"journal_mode", journal.Text(0)},
                         {"integrity_check", db.IntegrityCheck()},
                         {"rows", counts}};
      if (options->json) {
        std::cout << DumpJson(info);
        return;
      }
      std::cout << options->db << ": schema version " << db.SchemaVersion() << ", " << journal.Text(0)
                << ", integrity " << db.IntegrityCheck() << "\n";
      for (const auto& [name, n] : counts.items()) std::printf("  %-24s %8lld rows\n", name.c_str(), n.get<long long>());
    });
  }
  {
    auto* cmd = db_cmd->add_subcommand("migrate", "Bring a study database to this skjump's schema version");
    auto db_path = std::make_shared<std::string>("skjump.db");
    cmd->add_option("--db", *db_path, "Study database")->capture_default_str()->check(CLI::ExistingFile);
    cmd->callback([db_path] {
      study::Database db(*db_path, study::Database::Mode::kReadWrite);
      std::cout << *db_path << ": schema version " << db.SchemaVersion() << "\n";
    });
  }
}

}  // namespace skjump::apps
