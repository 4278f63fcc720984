#pragma once
// Atomic outputs. Nothing is half-written and nothing is overwritten by accident:
// a file is written to a temporary sibling and renamed into place; a directory of results is
// staged in a temporary sibling folder and renamed into place as a whole by Commit().
#include <filesystem>
#include <string>

namespace skjump {

// Throws InputError when `path` exists and !force, or when its folder cannot be written.
void CheckWritable(const std::filesystem::path& path, bool force);

// Writes `contents` to `path` atomically (temporary file, then rename).
void WriteFileAtomically(const std::filesystem::path& path, const std::string& contents, bool force);

// Appends text rows to a CSV, writing the header when the file is new or empty; the whole file
// is rewritten atomically. Throws InputError when an existing header differs from `header_line`.
void AppendCsvAtomically(const std::filesystem::path& path, const std::string& header_line,
                         const std::string& rows);

// A results folder written as one unit. Files are written under staging(); Commit() moves the
// folder to its final place (replacing an existing one only with force). If the object is
// destroyed without Commit() (an error on the way), the staging folder is removed and an
// existing folder is left as it was.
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
  bool committed_ = false;
};

}  // namespace skjump
