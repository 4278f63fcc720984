#pragma once
// Tables written for people as well as programs (takeoff_posture.csv, by_distance.csv,
// force_metrics.csv, trial.xlsx): every column has a unit and a rounding, a units row follows
// the header, and the CSV can be written in the dialect a German-locale spreadsheet opens
// directly (semicolons, decimal commas, CRLF, UTF-8 byte-order mark). Column names are those of
// docs/file_formats.md; the units row starts with '#' so that skjump's own CSV reader skips it as a comment.
#include <filesystem>
#include <string>
#include <variant>
#include <vector>

namespace skjump {

using ExportCell = std::variant<std::string, double>;

struct ExportColumn {
  std::string name;
  std::string unit;   // "m", "deg", "m/s", "N/kg", ...; empty when dimensionless or text
  int decimals = -1;  // digits after the decimal point; -1: the shortest text that reads back exactly
};

struct ExportTable {
  std::string name;  // sheet name in a workbook
  std::vector<ExportColumn> columns;
  std::vector<std::vector<ExportCell>> rows;  // one cell per column; NaN is an empty cell
  bool units_row = true;
};

// How a CSV is written: kPlain is skjump's format (',' and '.'), kExcelDe semicolon-separated
// with decimal commas, CRLF line ends and a UTF-8 byte-order mark.
enum class CsvStyle { kPlain, kExcelDe };

// "plain" or "excel-de" (the --csv-dialect option); UsageError naming the option otherwise.
CsvStyle ParseCsvStyle(const std::string& text);
const char* CsvStyleName(CsvStyle style);

// A number as written in a cell: rounded to `decimals` (or the shortest exact text), a decimal
// comma in kExcelDe; NaN is the empty string.
std::string ExportNumberText(double value, int decimals, CsvStyle style);

// The header line and the units line ("# units;...") without line ends, and the rows' lines
// each with its line end, so that rows can be appended to an existing file.
std::string ExportHeaderLine(const ExportTable& table, CsvStyle style);
std::string ExportUnitsLine(const ExportTable& table, CsvStyle style);
std::string ExportRowsText(const ExportTable& table, CsvStyle style);
// The whole file: byte-order mark (kExcelDe), header, units row (when table.units_row), rows.
std::string ExportCsvText(const ExportTable& table, CsvStyle style);

// Plain CSV text (any skjump CSV writer's output) rewritten in `style`: numbers get decimal
// commas, cells are joined by ';', lines end in CRLF. kPlain returns the text unchanged.
std::string ConvertCsvText(const std::string& plain, CsvStyle style);

// A valid, unique sheet name (at most 31 characters, none of []:*?/\).
std::string SheetName(const std::string& name, const std::vector<std::string>& taken);

// Writes an .xlsx workbook (libxlsxwriter), one sheet per table: the header in bold, the units
// row in italics (when units_row), numbers as numbers with the column's rounding as the display
// format (the stored value is the rounded one, as in the CSV). The caller makes it atomic.
// Throws InputError when the file cannot be written.
void WriteXlsxWorkbook(const std::vector<ExportTable>& tables, const std::filesystem::path& path);

}  // namespace skjump
