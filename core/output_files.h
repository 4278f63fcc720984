#pragma once
// Atomic outputs (README "Exit codes and outputs"). Nothing is half-written and nothing is
// replaced by accident:
// - every output is written under a temporary sibling name unique to the process
//   (`NAME.tmp-PID-N`, the extension kept) and renamed into place at the end;
// - the final rename refuses a target that appeared meanwhile (another run, another program),
//   unless --force; two runs to one target therefore cannot both succeed without --force;
// - temporaries are removed on an error, on SIGINT/SIGTERM/SIGHUP, and the next run to the same
//   target removes (with a note) those a kill -9 left behind;
// - a command checks all its outputs (CheckOutputs) before it writes any.
#include <filesystem>
#include <functional>
#include <ostream>
#include <memory>
#include <string>
#include <vector>

namespace skjump {

// Throws InputError when `path` exists and !force, is a folder, its name is too long, or its
// folder does not exist or cannot be written.
void CheckWritable(const std::filesystem::path& path, bool force);

// CheckWritable for each, and no two naming the same file.
void CheckOutputs(const std::vector<std::filesystem::path>& paths, bool force);

// A CSV to append to: it may exist (then it must be a file); its folder must exist and be writable.
void CheckAppendable(const std::filesystem::path& path);

// Writes `contents` to `path` atomically (temporary file, then rename; see above).
void WriteFileAtomically(const std::filesystem::path& path, const std::string& contents, bool force);

// The text of the CSV `path` with `rows` appended (the header written when the file is new or
// empty; `new_file_start` instead, when given: e.g. a byte-order mark, the header and a units
// row). Throws InputError when an existing header (without a byte-order mark or CR) differs
// from `header_line`.
std::string AppendedCsvText(const std::filesystem::path& path, const std::string& header_line, const std::string& rows,
                            const std::string& new_file_start = "");
// AppendedCsvText, written back atomically.
void AppendCsvAtomically(const std::filesystem::path& path, const std::string& header_line,
                         const std::string& rows);

// One output file written by a long step (a video encoder) under temporary(), then Commit()ed.
// Destroyed without Commit(): the temporary is removed and the target left as it was.
class StagedFile {
 public:
  StagedFile(std::filesystem::path final_path, bool force);
  ~StagedFile();
  StagedFile(const StagedFile&) = delete;
  StagedFile& operator=(const StagedFile&) = delete;

  const std::filesystem::path& temporary() const { return temporary_; }
  const std::filesystem::path& final_path() const { return final_; }
  void Commit();

 private:
  std::filesystem::path final_;
  std::filesystem::path temporary_;
  bool force_;
  int slot_ = -1;
  bool committed_ = false;
};

// Several output files of one command put in place together: Add() stages each at once,
// Commit() checks that none of the targets appeared meanwhile and then renames them all; if one
// rename fails the ones already placed are removed again.
class OutputFiles {
 public:
  explicit OutputFiles(bool force) : force_(force) {}
  // `replace`: the target is meant to be replaced (a CSV appended to), whatever --force says.
  void Add(const std::filesystem::path& path, const std::string& contents, bool replace = false);
  // The contents streamed by `write` (a large table without its whole text in memory).
  void Add(const std::filesystem::path& path, const std::function<void(std::ostream&)>& write, bool replace = false);
  void Commit();

 private:
  struct Entry {
    std::unique_ptr<StagedFile> file;
    bool replace;
  };
  bool force_;
  std::vector<Entry> entries_;
};

// A results folder written as one unit. Files are written under staging(); Commit() moves the
// folder to its final place (replacing an existing one only with force; an empty existing folder
// is taken, one that gained files during the run is refused). If the object is destroyed without
// Commit() (an error on the way), the staging folder is removed and an existing folder is left as
// it was.
class OutputDirectory {
 public:
  OutputDirectory(std::filesystem::path final_path, bool force);
  ~OutputDirectory();
  OutputDirectory(const OutputDirectory&) = delete;
  OutputDirectory& operator=(const OutputDirectory&) = delete;

  const std::filesystem::path& staging() const { return staging_; }
  const std::filesystem::path& final_path() const { return final_; }
  // Path of a file inside the staging folder (creates sub-folders as needed).
  std::filesystem::path File(const std::string& relative) const;
  void Write(const std::string& relative, const std::string& contents) const;
  void Commit();

 private:
  std::filesystem::path final_;
  std::filesystem::path staging_;
  bool force_;
  int slot_ = -1;
  bool committed_ = false;
};

}  // namespace skjump
