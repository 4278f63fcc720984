#include "study/database.h"

#include <chrono>
#include <functional>
#include <thread>

#include <cmath>
#include <stdexcept>

#include <sqlite3.h>

#include "core/error.h"
#include "study/schema.h"

namespace fs = std::filesystem;

namespace skjump::study {
namespace {

// SQLite result codes the user can act on (a file that is not a database, a read-only or
// missing folder, a full disk, a lock held too long) are InputErrors; anything else is our bug.
// SQLITE_BUSY / SQLITE_LOCKED: an input error the opening may retry.
class DatabaseBusy : public InputError {
 public:
  using InputError::InputError;
};

[[noreturn]] void Throw(sqlite3* db, int code, const std::string& db_name, const std::string& what) {
  const std::string message = db ? sqlite3_errmsg(db) : sqlite3_errstr(code);
  switch (code & 0xff) {
    case SQLITE_NOTADB:
    case SQLITE_CORRUPT:
      throw InputError(db_name, "", "is not a sound SQLite database (" + message + ")",
                       "give the study database written by skjump (--db)");
    case SQLITE_CANTOPEN:
      throw InputError(db_name, "", "cannot be opened (" + message + ")", "check that the file's folder exists");
    case SQLITE_READONLY:
    case SQLITE_PERM:
      throw InputError(db_name, "", "cannot be written (" + message + ")", "check the file's permissions");
    case SQLITE_FULL:
      throw InputError(db_name, "", "the disk is full (" + message + ")", "free some space and retry");
    case SQLITE_BUSY:
    case SQLITE_LOCKED:
      throw DatabaseBusy(db_name, "", "is locked by another process (" + message + ")",
                       "wait for the other skjump command to finish and retry");
    default:
      throw std::runtime_error(db_name + ": SQLite error in " + what + ": " + message);
  }
}

void Check(sqlite3* db, int code, const std::string& db_name, const std::string& what) {
  if (code != SQLITE_OK && code != SQLITE_ROW && code != SQLITE_DONE) Throw(db, code, db_name, what);
}

int ReadUserVersion(sqlite3* db, const std::string& db_name) {
  Statement statement(db, "PRAGMA user_version", db_name);
  statement.Step();
  return static_cast<int>(statement.Int(0));
}

}  // namespace

int CurrentSchemaVersion() { return static_cast<int>(SchemaMigrations().size()); }

fs::path DefaultDatabasePath(const fs::path& next_to) {
  std::error_code ec;
  if (fs::is_directory(next_to, ec)) return next_to / "skjump.db";
  const fs::path parent = next_to.parent_path();
  return (parent.empty() ? fs::path(".") : parent) / "skjump.db";
}

// ---------------------------------------------------------------------------------------------
Statement::Statement(sqlite3* db, const std::string& sql, const std::string& db_name) : db_(db), db_name_(db_name) {
  Check(db_, sqlite3_prepare_v2(db_, sql.c_str(), static_cast<int>(sql.size()), &statement_, nullptr), db_name_,
        "preparing " + sql.substr(0, 60));
}

Statement::~Statement() {
  if (statement_) sqlite3_finalize(statement_);
}

Statement::Statement(Statement&& other) noexcept
    : db_(other.db_), statement_(other.statement_), db_name_(std::move(other.db_name_)) {
  other.statement_ = nullptr;
}

Statement& Statement::Bind(int index, double value) {
  if (!std::isfinite(value)) return BindNull(index);
  Check(db_, sqlite3_bind_double(statement_, index, value), db_name_, "bind");
  return *this;
}

Statement& Statement::Bind(int index, int64_t value) {
  Check(db_, sqlite3_bind_int64(statement_, index, value), db_name_, "bind");
  return *this;
}

Statement& Statement::Bind(int index, const std::string& value) {
  Check(db_, sqlite3_bind_text(statement_, index, value.c_str(), static_cast<int>(value.size()), SQLITE_TRANSIENT),
        db_name_, "bind");
  return *this;
}

Statement& Statement::Bind(int index, const std::optional<double>& value) {
  return value ? Bind(index, *value) : BindNull(index);
}

Statement& Statement::Bind(int index, const std::optional<std::string>& value) {
  return value ? Bind(index, *value) : BindNull(index);
}

Statement& Statement::BindNull(int index) {
  Check(db_, sqlite3_bind_null(statement_, index), db_name_, "bind");
  return *this;
}

bool Statement::Step() {
  const int code = sqlite3_step(statement_);
  if (code == SQLITE_ROW) return true;
  if (code == SQLITE_DONE) return false;
  Throw(db_, code, db_name_, std::string("step of ") + sqlite3_sql(statement_));
}

void Statement::Run() {
  while (Step()) {
  }
}

void Statement::Reset() {
  sqlite3_reset(statement_);
  sqlite3_clear_bindings(statement_);
}

int Statement::ColumnCount() const { return sqlite3_column_count(statement_); }
std::string Statement::ColumnName(int column) const { return sqlite3_column_name(statement_, column); }
bool Statement::IsNull(int column) const { return sqlite3_column_type(statement_, column) == SQLITE_NULL; }

bool Statement::IsNumber(int column) const {
  const int type = sqlite3_column_type(statement_, column);
  return type == SQLITE_INTEGER || type == SQLITE_FLOAT;
}

double Statement::Double(int column) const {
  return IsNull(column) ? std::nan("") : sqlite3_column_double(statement_, column);
}

int64_t Statement::Int(int column) const { return sqlite3_column_int64(statement_, column); }

std::string Statement::Text(int column) const {
  const auto* text = sqlite3_column_text(statement_, column);
  return text ? std::string(reinterpret_cast<const char*>(text), sqlite3_column_bytes(statement_, column)) : "";
}

// ---------------------------------------------------------------------------------------------
Database::Database(const fs::path& path, Mode mode) : path_(path) {
  const std::string name = path.string();
  std::error_code ec;
  const bool exists = fs::exists(path, ec);
  if (mode == Mode::kReadOnly && !exists)
    throw InputError(name, "", "no such study database",
                     "give an existing database with --db, or create one with skjump db add / db import-trials");
  if (exists && fs::is_directory(path, ec))
    throw InputError(name, "", "is a folder, not a database file", "give the database file with --db");
  if (!exists) {
    const fs::path parent = path.parent_path().empty() ? fs::path(".") : path.parent_path();
    if (!fs::is_directory(parent, ec))
      throw InputError(name, "", "its folder " + parent.string() + " does not exist", "create the folder first");
  }
  const int flags = mode == Mode::kReadOnly ? SQLITE_OPEN_READONLY : (SQLITE_OPEN_READWRITE | SQLITE_OPEN_CREATE);
  const int code = sqlite3_open_v2(name.c_str(), &db_, flags, nullptr);
  if (code != SQLITE_OK) {
    try {
      Throw(db_, code, name, "open");
    } catch (...) {
      sqlite3_close(db_);
      db_ = nullptr;
      throw;
    }
  }
  try {
    sqlite3_busy_timeout(db_, 60000);  // a loaded machine: the other run may hold the lock for long
    sqlite3_extended_result_codes(db_, 0);
    // Read the version before anything can change the file: a newer database stays untouched.
    const int version = ReadUserVersion(db_, name);
    if (version > CurrentSchemaVersion())
      throw InputError(name, "PRAGMA user_version",
                       "the database has schema version " + std::to_string(version) + ", newer than this skjump (" +
                           std::to_string(CurrentSchemaVersion()) + ")",
                       "use a newer skjump for this database; it was left unchanged");
    RefuseForeignDatabase(version, name);
    if (mode == Mode::kReadOnly) {
      if (version < CurrentSchemaVersion())
        throw InputError(name, "PRAGMA user_version",
                         "the database has the older schema version " + std::to_string(version) + " (current " +
                             std::to_string(CurrentSchemaVersion()) + ")",
                         "bring it up to date with: skjump db migrate --db " + name);
      Execute("PRAGMA foreign_keys = ON");
      return;
    }
    // WAL: readers see the last committed state while one writer works. synchronous=NORMAL in
    // WAL mode keeps the database consistent after any crash (a power cut may lose only the
    // last transactions, never half of one).
    RetryWhileBusy([this] {
      Execute("PRAGMA journal_mode = WAL");
      Execute("PRAGMA synchronous = NORMAL");
      Execute("PRAGMA foreign_keys = ON");
      Migrate();
    });
  } catch (...) {
    sqlite3_close(db_);
    db_ = nullptr;
    throw;
  }
}

// A database another program made (tables, no skjump schema version) is refused before anything
// (the WAL switch, a migration) changes it.
void Database::RefuseForeignDatabase(int version, const std::string& name) const {
  if (version != 0) return;
  const std::vector<std::string> tables = Tables();
  if (tables.empty()) return;
  throw InputError(name, "", "is an SQLite database of another program (tables " + tables.front() +
                                 (tables.size() > 1 ? ", ..." : "") + ", no skjump schema version); it was left unchanged",
                   "give a skjump study database with --db, or a new file name");
}

// Two first uses at once: switching to WAL or creating the schema can meet SQLITE_BUSY without
// the busy handler being asked (a lock upgrade); waiting and trying again then succeeds.
void Database::RetryWhileBusy(const std::function<void()>& step) {
  for (int attempt = 0;; ++attempt) {
    try {
      step();
      return;
    } catch (const DatabaseBusy&) {
      if (attempt >= 1500) throw;  // about 50 s
      std::this_thread::sleep_for(std::chrono::milliseconds(20 + (attempt * 7) % 31));
    }
  }
}

Database::~Database() {
  if (db_) sqlite3_close(db_);
}

int Database::SchemaVersion() const { return ReadUserVersion(db_, path_.string()); }

void Database::Fail(const std::string& what) const { Throw(db_, sqlite3_errcode(db_), path_.string(), what); }

void Database::Execute(const std::string& sql) {
  char* error = nullptr;
  const int code = sqlite3_exec(db_, sql.c_str(), nullptr, nullptr, &error);
  if (code != SQLITE_OK) {
    const std::string message = error ? error : "";
    sqlite3_free(error);
    Throw(db_, code, path_.string(), sql.substr(0, 60) + " (" + message + ")");
  }
}

Statement Database::Prepare(const std::string& sql) const { return Statement(db_, sql, path_.string()); }

std::string Database::IntegrityCheck() const {
  auto statement = Prepare("PRAGMA integrity_check");
  std::string result;
  while (statement.Step()) result += (result.empty() ? "" : "; ") + statement.Text(0);
  return result;
}

std::vector<std::string> Database::Tables() const {
  auto statement = Prepare("SELECT name FROM sqlite_master WHERE type = 'table' AND name NOT LIKE 'sqlite_%' ORDER BY name");
  std::vector<std::string> names;
  while (statement.Step()) names.push_back(statement.Text(0));
  return names;
}

void Database::Migrate() {
  const auto& migrations = SchemaMigrations();
  while (true) {
    Transaction transaction(*this);
    // re-read under the write lock: another process may have migrated meanwhile
    const int version = SchemaVersion();
    if (version >= CurrentSchemaVersion()) return;
    Execute(migrations[static_cast<size_t>(version)]);
    Execute("PRAGMA user_version = " + std::to_string(version + 1));
    transaction.Commit();
  }
}

Database::Transaction::Transaction(Database& db) : db_(db) { db_.Execute("BEGIN IMMEDIATE"); }

Database::Transaction::~Transaction() {
  if (!done_) sqlite3_exec(db_.handle(), "ROLLBACK", nullptr, nullptr, nullptr);
}

void Database::Transaction::Commit() {
  db_.Execute("COMMIT");
  done_ = true;
}

void CreateDatabaseAtVersion(const fs::path& path, int version) {
  sqlite3* db = nullptr;
  if (sqlite3_open(path.string().c_str(), &db) != SQLITE_OK) {
    sqlite3_close(db);
    throw std::runtime_error("cannot create " + path.string());
  }
  const auto& migrations = SchemaMigrations();
  for (int v = 0; v < version && v < static_cast<int>(migrations.size()); ++v) {
    const std::string sql = migrations[static_cast<size_t>(v)] + "\nPRAGMA user_version = " + std::to_string(v + 1) + ";";
    if (sqlite3_exec(db, sql.c_str(), nullptr, nullptr, nullptr) != SQLITE_OK) {
      const std::string message = sqlite3_errmsg(db);
      sqlite3_close(db);
      throw std::runtime_error("migration " + std::to_string(v + 1) + ": " + message);
    }
  }
  sqlite3_close(db);
}

}  // namespace skjump::study
