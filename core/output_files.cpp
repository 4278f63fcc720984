#include "core/output_files.h"

#include <fstream>
#include <random>
#include <sstream>
#include <unistd.h>

#include "core/error.h"

namespace fs = std::filesystem;

namespace skjump {
namespace {

std::string UniqueSuffix() {
  std::random_device device;
  return ".tmp-" + std::to_string(::getpid()) + "-" + std::to_string(device() % 1000000);
}

fs::path ParentOf(const fs::path& path) {
  const fs::path parent = path.parent_path();
  return parent.empty() ? fs::path(".") : parent;
}

}  // namespace

void CheckWritable(const fs::path& path, bool force) {
  std::error_code ec;
  if (fs::is_directory(path, ec))  // even with --force: a folder is never replaced by a file
    throw InputError(path.string(), "", "is a folder", "give a file name for the output");
  if (fs::exists(path, ec) && !force)
    throw InputError(path.string(), "", "already exists", "use --force to replace it, or choose another output");
  const fs::path parent = ParentOf(path);
  if (!fs::is_directory(parent, ec))
    throw InputError(path.string(), "", "its folder " + parent.string() + " does not exist", "create the folder first");
  if (::access(parent.c_str(), W_OK) != 0)
    throw InputError(path.string(), "", "its folder " + parent.string() + " is not writable", "choose a writable output folder");
}

void WriteFileAtomically(const fs::path& path, const std::string& contents, bool force) {
  CheckWritable(path, force);
  const fs::path temporary = path.string() + UniqueSuffix();
  {
    std::ofstream out(temporary, std::ios::binary);
    out << contents;
    out.flush();
    if (!out) {
      std::error_code ec;
      fs::remove(temporary, ec);
      throw InputError(path.string(), "", "could not be written (disk full?)");
    }
  }
  fs::rename(temporary, path);
}

void AppendCsvAtomically(const fs::path& path, const std::string& header_line, const std::string& rows) {
  std::string existing;
  if (fs::exists(path)) {
    std::ifstream in(path, std::ios::binary);
    std::stringstream buffer;
    buffer << in.rdbuf();
    existing = buffer.str();
  }
  if (existing.empty()) {
    WriteFileAtomically(path, header_line + "\n" + rows, true);
    return;
  }
  const std::string first_line = existing.substr(0, existing.find('\n'));
  if (first_line != header_line)
    throw InputError(path.string(), "line 1", "its header differs from the rows to append",
                     "append to a file written by the same command, or start a new file");
  if (existing.back() != '\n') existing += '\n';
  WriteFileAtomically(path, existing + rows, true);
}

OutputDirectory::OutputDirectory(fs::path final_path, bool force)
    : final_(std::move(final_path)), force_(force) {
  std::error_code ec;
  if (fs::exists(final_) && !fs::is_directory(final_))
    throw InputError(final_.string(), "", "exists and is not a folder", "choose another --out");
  if (fs::exists(final_) && !force_ && !fs::is_empty(final_, ec))
    throw InputError(final_.string(), "", "already exists", "use --force to replace it, or choose another --out");
  const fs::path parent = ParentOf(fs::absolute(final_));
  if (!fs::is_directory(parent))
    throw InputError(final_.string(), "", "its parent folder " + parent.string() + " does not exist", "create it first");
  if (::access(parent.c_str(), W_OK) != 0)
    throw InputError(final_.string(), "", "its parent folder " + parent.string() + " is not writable", "choose a writable --out");
  staging_ = fs::absolute(final_).string() + UniqueSuffix();
  fs::create_directories(staging_);
}

OutputDirectory::~OutputDirectory() {
  if (!committed_) {
    std::error_code ec;
    fs::remove_all(staging_, ec);
  }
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
  if (fs::exists(final_)) {
    const fs::path old = fs::absolute(final_).string() + UniqueSuffix() + ".old";
    fs::rename(final_, old);
    fs::rename(staging_, final_);
    fs::remove_all(old, ec);
  } else {
    fs::rename(staging_, final_);
  }
  committed_ = true;
}

}  // namespace skjump
