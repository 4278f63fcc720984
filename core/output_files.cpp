#include "core/output_files.h"

#include <atomic>
#include <cerrno>
#include <csignal>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <iostream>
#include <random>
#include <set>
#include <sstream>
#include <fcntl.h>
#include <unistd.h>

#include "core/error.h"
#include "core/staging_registry.h"

namespace fs = std::filesystem;

namespace skjump {
namespace {

// Room a temporary name adds to an output's name (".tmp-PID-N" and the extension again).
constexpr size_t kTemporaryNameRoom = 48;
constexpr size_t kNameMax = 255;  // NAME_MAX of Linux file systems

fs::path ParentOf(const fs::path& path) {
  const fs::path parent = path.parent_path();
  return parent.empty() ? fs::path(".") : parent;
}

std::string TemporaryPrefix(const fs::path& final_path) { return final_path.filename().string() + ".tmp-"; }

// NAME.tmp-PID-N[.ext]: unique per process and per call; the extension kept for encoders that
// choose the container by it.
fs::path TemporaryPath(const fs::path& final_path, bool keep_extension) {
  static std::atomic<unsigned> counter{0};
  std::random_device device;
  const std::string name = TemporaryPrefix(final_path) + std::to_string(::getpid()) + "-" +
                           std::to_string(device() % 100000) + std::to_string(counter++) +
                           (keep_extension ? final_path.extension().string() : std::string());
  return fs::absolute(ParentOf(final_path)) / name;
}

bool ProcessAlive(long pid) { return pid > 0 && (::kill(static_cast<pid_t>(pid), 0) == 0 || errno == EPERM); }

// Removes the temporaries of `final_path` that dead processes (a kill -9, a power cut) left, with a
// note; returns the processes still alive that are writing the same target.
std::set<long> SweepStaleTemporaries(const fs::path& final_path) {
  std::set<long> writers;
  const std::string prefix = TemporaryPrefix(final_path);
  std::error_code ec;
  for (const fs::directory_entry& entry : fs::directory_iterator(fs::absolute(ParentOf(final_path)), ec)) {
    const std::string name = entry.path().filename().string();
    if (name.compare(0, prefix.size(), prefix) != 0) continue;
    const std::string rest = name.substr(prefix.size());
    const size_t digits = rest.find_first_not_of("0123456789");
    if (digits == 0 || digits == std::string::npos || rest[digits] != '-' || digits > 9) continue;
    const long pid = std::stol(rest.substr(0, digits));
    if (pid == ::getpid()) continue;
    if (ProcessAlive(pid)) {
      writers.insert(pid);
      continue;
    }
    std::error_code remove_ec;
    fs::remove_all(entry.path(), remove_ec);
    std::cerr << "skjump: note: removed " << entry.path().string() << ", left by an interrupted run (process " << pid
              << ")\n";
  }
  return writers;
}

// Of two runs that start writing one target at once, the one with the higher process number
// gives way at once (the other may still lose at the final rename if it started later).
void RefuseConcurrentWriter(const fs::path& final_path, const std::set<long>& writers) {
  for (long pid : writers)
    if (pid < ::getpid())
      throw InputError(final_path.string(), "", "is being written by another skjump run (process " + std::to_string(pid) + ")",
                       "wait for it to finish, or choose another output");
}

InputError Appeared(const fs::path& final_path) {
  return InputError(final_path.string(), "",
                    "appeared (or gained files) while this run was writing it; it was left as it is and this run's "
                    "result was discarded",
                    "use --force to replace it, or choose another output");
}

// rename() that never replaces: false when the target exists.
bool RenameNoReplace(const fs::path& from, const fs::path& to) {
  if (::renameat2(AT_FDCWD, from.c_str(), AT_FDCWD, to.c_str(), RENAME_NOREPLACE) == 0) return true;
  if (errno == EEXIST) return false;
  if (errno == EINVAL || errno == ENOSYS) {  // a file system without RENAME_NOREPLACE
    if (!fs::is_directory(from)) {
      if (::link(from.c_str(), to.c_str()) != 0) {
        if (errno == EEXIST) return false;
        throw fs::filesystem_error("cannot move into place", from, to, std::error_code(errno, std::generic_category()));
      }
      ::unlink(from.c_str());
      return true;
    }
    if (fs::exists(to)) return false;
    fs::rename(from, to);
    return true;
  }
  throw fs::filesystem_error("cannot move into place", from, to, std::error_code(errno, std::generic_category()));
}

void CheckNameLength(const fs::path& path) {
  const size_t length = path.filename().string().size();
  if (length + kTemporaryNameRoom > kNameMax)
    throw InputError(path.string().substr(0, 60) + "...", "",
                     "its name is " + std::to_string(length) + " characters long; at most " +
                         std::to_string(kNameMax - kTemporaryNameRoom) + " fit",
                     "choose a shorter output name");
}

void CheckFolderWritable(const fs::path& path, const std::string& what) {
  std::error_code ec;
  const fs::path parent = ParentOf(path);
  if (!fs::is_directory(parent, ec))
    throw InputError(path.string(), "", "its " + what + " " + parent.string() + " does not exist", "create the folder first");
  if (::access(parent.c_str(), W_OK) != 0)
    throw InputError(path.string(), "", "its " + what + " " + parent.string() + " is not writable",
                     "choose a writable output folder");
}

}  // namespace

void CheckWritable(const fs::path& path, bool force) {
  std::error_code ec;
  CheckNameLength(path);
  if (fs::is_directory(path, ec))  // even with --force: a folder is never replaced by a file
    throw InputError(path.string(), "", "is a folder", "give a file name for the output");
  if (fs::exists(path, ec) && !force)
    throw InputError(path.string(), "", "already exists", "use --force to replace it, or choose another output");
  CheckFolderWritable(path, "folder");
}

void CheckOutputs(const std::vector<fs::path>& paths, bool force) {
  std::set<fs::path> seen;
  for (const fs::path& path : paths) {
    if (path.empty()) continue;
    CheckWritable(path, force);
    if (!seen.insert(fs::weakly_canonical(fs::absolute(path))).second)
      throw InputError(path.string(), "", "is given for two different outputs", "give each output its own name");
  }
}

void CheckAppendable(const fs::path& path) {
  std::error_code ec;
  CheckNameLength(path);
  if (fs::exists(path, ec) && !fs::is_regular_file(path, ec))
    throw InputError(path.string(), "", "exists and is not a file", "give a CSV file to append to");
  CheckFolderWritable(path, "folder");
}

StagedFile::StagedFile(fs::path final_path, bool force) : final_(std::move(final_path)), force_(force) {
  CheckNameLength(final_);
  const std::set<long> writers = SweepStaleTemporaries(final_);
  temporary_ = TemporaryPath(final_, true);
  const int fd = ::open(temporary_.c_str(), O_WRONLY | O_CREAT | O_EXCL | O_CLOEXEC, 0666);  // visible to other runs
  if (fd < 0) throw InputError(final_.string(), "", "its temporary file could not be created: " + std::string(std::strerror(errno)));
  ::close(fd);
  slot_ = RegisterStaging(temporary_);
  try {
    RefuseConcurrentWriter(final_, writers);
  } catch (...) {
    ::unlink(temporary_.c_str());
    UnregisterStaging(slot_);
    throw;
  }
}

StagedFile::~StagedFile() {
  if (!committed_) {
    std::error_code ec;
    fs::remove_all(temporary_, ec);
  }
  UnregisterStaging(slot_);
}

void StagedFile::Commit() {
  if (!fs::exists(temporary_))
    throw InputError(final_.string(), "", "could not be written (the temporary file is missing)");
  if (fs::is_directory(final_)) throw InputError(final_.string(), "", "is a folder", "give a file name for the output");
  if (force_) {
    fs::rename(temporary_, final_);
  } else if (!RenameNoReplace(temporary_, final_)) {
    throw Appeared(final_);
  }
  committed_ = true;
}

void WriteFileAtomically(const fs::path& path, const std::string& contents, bool force) {
  CheckWritable(path, force);
  StagedFile staged(path, force);
  {
    std::ofstream out(staged.temporary(), std::ios::binary);
    out << contents;
    out.flush();
    if (!out) throw InputError(path.string(), "", "could not be written (disk full?)");
  }
  staged.Commit();
}

std::string AppendedCsvText(const fs::path& path, const std::string& header_line, const std::string& rows,
                            const std::string& new_file_start) {
  std::string existing;
  if (fs::exists(path)) {
    std::ifstream in(path, std::ios::binary);
    std::stringstream buffer;
    buffer << in.rdbuf();
    existing = buffer.str();
  }
  if (existing.empty()) return (new_file_start.empty() ? header_line + "\n" : new_file_start) + rows;
  std::string first_line = existing.substr(0, existing.find('\n'));
  if (first_line.rfind("\xEF\xBB\xBF", 0) == 0) first_line.erase(0, 3);
  if (!first_line.empty() && first_line.back() == '\r') first_line.pop_back();
  if (first_line != header_line)
    throw InputError(path.string(), "line 1", "its header differs from the rows to append",
                     "append to a file written by the same command, or start a new file");
  if (existing.back() != '\n') existing += '\n';
  return existing + rows;
}

void AppendCsvAtomically(const fs::path& path, const std::string& header_line, const std::string& rows) {
  WriteFileAtomically(path, AppendedCsvText(path, header_line, rows), true);
}

void OutputFiles::Add(const fs::path& path, const std::string& contents, bool replace) {
  Add(path, [&contents](std::ostream& out) { out << contents; }, replace);
}

void OutputFiles::Add(const fs::path& path, const std::function<void(std::ostream&)>& write, bool replace) {
  const bool force = force_ || replace;
  CheckWritable(path, force);
  auto staged = std::make_unique<StagedFile>(path, force);
  std::ofstream out(staged->temporary(), std::ios::binary);
  write(out);
  out.flush();
  if (!out) throw InputError(path.string(), "", "could not be written (disk full?)");
  entries_.push_back({std::move(staged), replace});
}

void OutputFiles::Commit() {
  for (const Entry& entry : entries_)  // before any rename: all or nothing as far as we can tell
    if (!force_ && !entry.replace && fs::exists(entry.file->final_path())) throw Appeared(entry.file->final_path());
  size_t placed = 0;
  try {
    for (; placed < entries_.size(); ++placed) entries_[placed].file->Commit();
  } catch (...) {
    std::error_code ec;
    for (size_t i = 0; i < placed; ++i)
      if (!force_ && !entries_[i].replace) fs::remove(entries_[i].file->final_path(), ec);
    throw;
  }
}

OutputDirectory::OutputDirectory(fs::path final_path, bool force) : final_(std::move(final_path)), force_(force) {
  std::error_code ec;
  CheckNameLength(final_);
  if (fs::exists(final_) && !fs::is_directory(final_))
    throw InputError(final_.string(), "", "exists and is not a folder", "choose another --out");
  if (fs::exists(final_) && !force_ && !fs::is_empty(final_, ec))
    throw InputError(final_.string(), "", "already exists", "use --force to replace it, or choose another --out");
  CheckFolderWritable(fs::absolute(final_), "parent folder");
  const std::set<long> writers = SweepStaleTemporaries(final_);
  staging_ = TemporaryPath(final_, false);
  fs::create_directories(staging_);
  slot_ = RegisterStaging(staging_);
  try {
    RefuseConcurrentWriter(final_, writers);
  } catch (...) {
    fs::remove_all(staging_, ec);
    UnregisterStaging(slot_);
    throw;
  }
}

OutputDirectory::~OutputDirectory() {
  if (!committed_) {
    std::error_code ec;
    fs::remove_all(staging_, ec);
  }
  UnregisterStaging(slot_);
}

fs::path OutputDirectory::File(const std::string& relative) const {
  const fs::path path = staging_ / relative;
  fs::create_directories(path.parent_path());
  return path;
}

void OutputDirectory::Write(const std::string& relative, const std::string& contents) const {
  WriteFileAtomically(File(relative), contents, true);
}

void OutputDirectory::Commit() {
  std::error_code ec;
  fs::path old;
  if (fs::exists(final_)) {
    if (!fs::is_directory(final_)) throw InputError(final_.string(), "", "exists and is not a folder", "choose another --out");
    if (force_) {
      old = TemporaryPath(final_, false).string() + ".old";
      fs::rename(final_, old);
    } else if (::rmdir(final_.c_str()) != 0) {  // an empty folder is taken; one that gained files is not
      throw Appeared(final_);
    }
  }
  if (!RenameNoReplace(staging_, final_)) {
    if (!old.empty()) RenameNoReplace(old, final_);
    throw Appeared(final_);
  }
  committed_ = true;
  if (!old.empty()) fs::remove_all(old, ec);
}

}  // namespace skjump
