#pragma once
// CSV tables with a header row. Reading reports the file and line of every bad cell;
// empty cells and "nan" read as NaN (a missing value), anything else non-numeric is an error.
#include <map>
#include <optional>
#include <string>
#include <vector>

namespace skjump {

class CsvTable {
 public:
  // Reads a comma-separated file whose first non-comment line is the header. Lines starting
  // with '#' are comments. Throws InputError on a missing file, ragged rows or an empty table.
  static CsvTable Read(const std::string& path);
  // Parses text already in memory; `name` is used in error messages.
  static CsvTable Parse(const std::string& text, const std::string& name);

  const std::string& name() const { return name_; }
  const std::vector<std::string>& header() const { return header_; }
  size_t rows() const { return cells_.size(); }
  bool HasColumn(const std::string& column) const { return index_.count(column) > 0; }
  // Index of a column; throws InputError naming the file and the missing column.
  size_t Column(const std::string& column) const;
  const std::string& Cell(size_t row, size_t column) const { return cells_[row][column]; }
  // The file line a data row came from (1-based), for messages.
  size_t LineOf(size_t row) const { return lines_[row]; }
  // Numeric value; NaN for an empty cell or "nan"; throws InputError for anything else.
  double Number(size_t row, size_t column) const;
  // A whole column as numbers.
  std::vector<double> Numbers(const std::string& column) const;

 private:
  std::string name_;
  std::vector<std::string> header_;
  std::map<std::string, size_t> index_;
  std::vector<std::vector<std::string>> cells_;
  std::vector<size_t> lines_;
};

// Writes a CSV table: numbers with full precision (17 significant digits where needed),
// NaN as an empty cell.
class CsvWriter {
 public:
  explicit CsvWriter(std::vector<std::string> header);
  void AddRow(const std::vector<double>& values);
  // A row whose cells are already text (e.g. names).
  void AddTextRow(const std::vector<std::string>& cells);
  std::string ToString() const;
  const std::vector<std::string>& header() const { return header_; }

 private:
  std::vector<std::string> header_;
  std::string body_;
};

// One CSV line split into trimmed cells (commas inside double quotes do not split).
std::vector<std::string> SplitCsvLine(const std::string& line);

// A cell as a number: NaN for an empty cell or "nan"; InputError naming `file` and `where`
// (e.g. "line 4, column 'x'") for anything else that is not a finite number.
double ParseCsvNumber(const std::string& text, const std::string& file, const std::string& where);

// Formats a number for CSV/JSON output: shortest text that reads back to the same double.
std::string FormatNumber(double value);

}  // namespace skjump
