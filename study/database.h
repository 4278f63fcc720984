#pragma once
// The study database: one SQLite file (WAL mode, so readers work while one process writes),
// with a versioned schema (PRAGMA user_version) brought up to date by migrations when opened
// for writing. study/SCHEMA.md documents the tables. A database of a newer schema version than
// this build knows is refused (InputError) without being changed.
#include <functional>
#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

struct sqlite3;
struct sqlite3_stmt;

namespace skjump::study {

// The schema version this build writes and reads.
int CurrentSchemaVersion();

// The default database file: `skjump.db` in the folder of `next_to` (a file) or in `next_to`
// (a folder).
std::filesystem::path DefaultDatabasePath(const std::filesystem::path& next_to);

// A prepared statement. Bind indices are 1-based, column indices 0-based (as SQLite's).
class Statement {
 public:
  Statement(sqlite3* db, const std::string& sql, const std::string& db_name);
  ~Statement();
  Statement(Statement&& other) noexcept;
  Statement(const Statement&) = delete;
  Statement& operator=(const Statement&) = delete;

  Statement& Bind(int index, double value);  // NaN binds NULL
  Statement& Bind(int index, int64_t value);
  Statement& Bind(int index, int value) { return Bind(index, static_cast<int64_t>(value)); }
  Statement& Bind(int index, const std::string& value);
  Statement& Bind(int index, const char* value) { return Bind(index, std::string(value)); }
  Statement& Bind(int index, const std::optional<double>& value);
  Statement& Bind(int index, const std::optional<std::string>& value);
  Statement& BindNull(int index);
  // Steps once: true when a row is available.
  bool Step();
  // Steps to the end (for statements without rows).
  void Run();
  void Reset();

  int ColumnCount() const;
  std::string ColumnName(int column) const;
  bool IsNull(int column) const;
  bool IsNumber(int column) const;  // INTEGER or REAL value
  double Double(int column) const;  // NaN for NULL
  int64_t Int(int column) const;
  std::string Text(int column) const;  // "" for NULL

 private:
  sqlite3* db_ = nullptr;
  sqlite3_stmt* statement_ = nullptr;
  std::string db_name_;
};

class Database {
 public:
  enum class Mode {
    kReadOnly,   // the file must exist and be of the current version; nothing is changed
    kReadWrite,  // created when absent; migrated to the current version
  };
  Database(const std::filesystem::path& path, Mode mode);
  ~Database();
  Database(const Database&) = delete;
  Database& operator=(const Database&) = delete;

  const std::filesystem::path& path() const { return path_; }
  sqlite3* handle() const { return db_; }
  int SchemaVersion() const;

  void Execute(const std::string& sql);
  Statement Prepare(const std::string& sql) const;
  // Result of PRAGMA integrity_check ("ok" when sound).
  std::string IntegrityCheck() const;
  // Names of the tables (not views), sorted.
  std::vector<std::string> Tables() const;

  // A write transaction (BEGIN IMMEDIATE: the write lock is taken at once, waiting up to the
  // busy timeout for another writer). Rolled back unless Commit() is called, so an exception
  // leaves the database as it was; a killed process leaves it as it was too (SQLite's journal).
  class Transaction {
   public:
    explicit Transaction(Database& db);
    ~Transaction();
    Transaction(const Transaction&) = delete;
    Transaction& operator=(const Transaction&) = delete;
    void Commit();

   private:
    Database& db_;
    bool done_ = false;
  };

 private:
  void Migrate();
  void RefuseForeignDatabase(int version, const std::string& name) const;
  void RetryWhileBusy(const std::function<void()>& step);
  [[noreturn]] void Fail(const std::string& what) const;

  std::filesystem::path path_;
  sqlite3* db_ = nullptr;
};

// Applies the migrations 1..`version` only (for tests of the migration path).
void CreateDatabaseAtVersion(const std::filesystem::path& path, int version);

}  // namespace skjump::study
