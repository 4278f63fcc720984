#pragma once
// CSV tables with a header row. Reading reports the file and line of every bad cell;
// empty cells and "nan" read as NaN (a missing value), anything else non-numeric is an error.
//
// Files exported where labs live are read as they come: a UTF-8 byte-order mark, CRLF line
// ends, ';' or tab as the delimiter, and decimal commas (with ';' or tab) are detected from the
// text (DetectCsvDialect) and stated in summaries (CsvDialect::Describe).
#include <map>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace skjump {

// How a CSV file is written. The default is the plain dialect skjump itself writes.
struct CsvDialect {
  char delimiter = ',';        // ',', ';' or '\t'
  bool decimal_comma = false;  // numbers written 1,5 (only with ';' or tab)
  bool bom = false;            // the text starts with a UTF-8 byte-order mark
  bool crlf = false;           // lines end in CR LF

  bool IsPlain() const { return delimiter == ',' && !decimal_comma && !bom && !crlf; }
  // "comma-separated" or e.g. "semicolon-separated, decimal comma, UTF-8 BOM, CRLF".
  std::string Describe() const;
};

// Detects the dialect of CSV text: the delimiter from the header line (the first line that is
// neither empty nor a '#' comment; ',' when it holds a single column), decimal commas from the
// data cells. Throws InputError naming `name` when the header line holds more than one of
// ',' ';' tab outside quotes, or the data mix decimal points and decimal commas.
CsvDialect DetectCsvDialect(std::string_view text, const std::string& name);

// The text's lines without a leading byte-order mark and without their line ends (LF or CR LF).
std::vector<std::string> SplitCsvText(std::string_view text);

// The whole file as bytes; InputError naming it when it cannot be opened.
std::string ReadCsvText(const std::string& path);

// The dialect of a CSV file (ReadCsvText, then DetectCsvDialect), e.g. to state it in a summary.
CsvDialect ReadCsvDialect(const std::string& path);

// Text for a message with invisible characters made visible: control characters as \r, \t,
// \xNN, a byte-order mark, no-break or zero-width space as \u{FEFF}, \u{00A0}, \u{200B}.
std::string VisibleText(std::string_view text);

class CsvTable {
 public:
  // Reads a CSV file (dialect detected) whose first non-comment line is the header. Lines
  // starting with '#' are comments. Throws InputError on a missing file, ragged rows, an
  // ambiguous dialect or an empty table.
  static CsvTable Read(const std::string& path);
  // Parses text already in memory; `name` is used in error messages.
  static CsvTable Parse(const std::string& text, const std::string& name);

  const std::string& name() const { return name_; }
  const CsvDialect& dialect() const { return dialect_; }
  const std::vector<std::string>& header() const { return header_; }
  // The header for messages: "a,b,c" with invisible characters made visible (VisibleText).
  std::string HeaderList() const;
  size_t rows() const { return lines_.size(); }
  bool HasColumn(const std::string& column) const { return index_.count(column) > 0; }
  // Index of a column; throws InputError naming the file and the missing column.
  size_t Column(const std::string& column) const;
  std::string Cell(size_t row, size_t column) const { return std::string(CellView(row, column)); }
  std::string_view CellView(size_t row, size_t column) const;
  // The file line a data row came from (1-based), for messages.
  size_t LineOf(size_t row) const { return lines_[row]; }
  // Numeric value; NaN for an empty cell or "nan"; throws InputError for anything else.
  double Number(size_t row, size_t column) const;
  // A whole column as numbers.
  std::vector<double> Numbers(const std::string& column) const;

 private:
  std::string name_;
  CsvDialect dialect_;
  std::vector<std::string> header_;
  std::map<std::string, size_t> index_;
  // The cells row by row, end to end in one text (compact for files of 10^6 rows): cell k
  // (row * columns + column) ends at ends_[k].
  std::string text_;
  std::vector<size_t> ends_;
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
  // The rows without the header.
  const std::string& Body() const { return body_; }
  const std::vector<std::string>& header() const { return header_; }

 private:
  std::vector<std::string> header_;
  std::string body_;
};

// One CSV line split into trimmed cells (delimiters inside double quotes do not split).
std::vector<std::string> SplitCsvLine(const std::string& line, char delimiter = ',');

// A cell as a number: NaN for an empty cell or "nan"; InputError naming `file` and `where`
// (e.g. "line 4, column 'x'") for anything else that is not a finite number. With
// `decimal_comma` the cell is read as 1,5 (a decimal point is then an error).
double ParseCsvNumber(const std::string& text, const std::string& file, const std::string& where,
                      bool decimal_comma = false);

// Formats a number for CSV/JSON output: shortest text that reads back to the same double.
std::string FormatNumber(double value);

}  // namespace skjump
