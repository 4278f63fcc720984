#pragma once
// Error types of skjump. Library code throws; only apps/ turns them into exit codes:
// InputError and UsageError -> 2 (the user can fix it), anything else -> 1 (our bug).
#include <stdexcept>
#include <string>

namespace skjump {

// Bad input data: names the file, the place in it (line, column, field) and how to fix it.
class InputError : public std::runtime_error {
 public:
  InputError(std::string file, std::string where, std::string problem, std::string fix = "");
  const std::string& file() const { return file_; }
  const std::string& where() const { return where_; }
  const std::string& problem() const { return problem_; }
  const std::string& fix() const { return fix_; }

 private:
  std::string file_, where_, problem_, fix_;
};

// Bad command-line usage (an option out of range, a missing argument).
class UsageError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// Builds "file:where: problem (fix)" as printed to the user.
std::string FormatInputError(const std::string& file, const std::string& where,
                             const std::string& problem, const std::string& fix);

}  // namespace skjump
