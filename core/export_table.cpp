#include "core/export_table.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>

#include <xlsxwriter.h>

#include "core/csv.h"
#include "core/error.h"

namespace skjump {
namespace {

char Delimiter(CsvStyle style) { return style == CsvStyle::kExcelDe ? ';' : ','; }
const char* LineEnd(CsvStyle style) { return style == CsvStyle::kExcelDe ? "\r\n" : "\n"; }

std::string QuotedCell(const std::string& text, CsvStyle style) {
  if (text.find_first_of(std::string(1, Delimiter(style)) + ",;\"\r\n") == std::string::npos) return text;
  std::string out = "\"";
  for (char c : text) out += c == '"' ? std::string("\"\"") : std::string(1, c);
  return out + "\"";
}

std::string Joined(const std::vector<std::string>& cells, CsvStyle style) {
  std::string line;
  for (size_t i = 0; i < cells.size(); ++i) line += (i ? std::string(1, Delimiter(style)) : std::string()) + cells[i];
  return line;
}

double Rounded(double value, int decimals) {
  if (decimals < 0 || !std::isfinite(value)) return value;
  const double scale = std::pow(10.0, decimals);
  return std::round(value * scale) / scale;
}

// A plain number cell with a fraction ("1.5", "-2.5e-3"), which gets a decimal comma.
bool IsDecimalNumber(const std::string& cell) {
  if (cell.find('.') == std::string::npos) return false;
  char* end = nullptr;
  std::strtod(cell.c_str(), &end);
  return end && *end == '\0' && end != cell.c_str();
}

std::string XlsxNumberFormat(int decimals) { return decimals <= 0 ? std::string("0") : "0." + std::string(decimals, '0'); }

}  // namespace

CsvStyle ParseCsvStyle(const std::string& text) {
  if (text == "plain") return CsvStyle::kPlain;
  if (text == "excel-de") return CsvStyle::kExcelDe;
  throw UsageError("--csv-dialect must be 'plain' (comma, decimal point) or 'excel-de' (semicolon, decimal comma), not '" +
                   text + "'");
}

const char* CsvStyleName(CsvStyle style) { return style == CsvStyle::kExcelDe ? "excel-de" : "plain"; }

std::string ExportNumberText(double value, int decimals, CsvStyle style) {
  if (!std::isfinite(value)) return "";
  std::string text;
  if (decimals < 0) {
    text = FormatNumber(value);
  } else {
    char buffer[64];
    std::snprintf(buffer, sizeof buffer, "%.*f", decimals, Rounded(value, decimals));
    text = buffer;
    if (text.find_first_not_of("-0.") == std::string::npos && text[0] == '-') text.erase(0, 1);  // no "-0.0"
  }
  if (style == CsvStyle::kExcelDe) std::replace(text.begin(), text.end(), '.', ',');
  return text;
}

std::string ExportHeaderLine(const ExportTable& table, CsvStyle style) {
  std::vector<std::string> cells;
  for (const ExportColumn& c : table.columns) cells.push_back(QuotedCell(c.name, style));
  return Joined(cells, style);
}

std::string ExportUnitsLine(const ExportTable& table, CsvStyle style) {
  std::vector<std::string> cells;
  for (size_t i = 0; i < table.columns.size(); ++i) {
    const std::string& unit = table.columns[i].unit;
    cells.push_back(QuotedCell(i == 0 ? "# units" + (unit.empty() ? std::string() : ": " + unit) : unit, style));
  }
  return Joined(cells, style);
}

std::string ExportRowsText(const ExportTable& table, CsvStyle style) {
  std::string text;
  for (const auto& row : table.rows) {
    std::vector<std::string> cells;
    for (size_t c = 0; c < table.columns.size(); ++c) {
      const ExportCell& cell = c < row.size() ? row[c] : ExportCell(std::nan(""));
      if (const auto* s = std::get_if<std::string>(&cell))
        cells.push_back(QuotedCell(*s, style));
      else
        cells.push_back(ExportNumberText(std::get<double>(cell), table.columns[c].decimals, style));
    }
    text += Joined(cells, style) + LineEnd(style);
  }
  return text;
}

std::string ExportCsvText(const ExportTable& table, CsvStyle style) {
  std::string text = style == CsvStyle::kExcelDe ? "\xEF\xBB\xBF" : "";
  text += ExportHeaderLine(table, style) + LineEnd(style);
  if (table.units_row) text += ExportUnitsLine(table, style) + LineEnd(style);
  return text + ExportRowsText(table, style);
}

std::string ConvertCsvText(const std::string& plain, CsvStyle style) {
  if (style == CsvStyle::kPlain) return plain;
  std::string text = "\xEF\xBB\xBF";
  for (const std::string& line : SplitCsvText(plain)) {
    if (line.empty() || line[0] == '#') {
      text += line + LineEnd(style);
      continue;
    }
    std::vector<std::string> cells = SplitCsvLine(line, ',');
    for (std::string& cell : cells) {
      if (IsDecimalNumber(cell)) std::replace(cell.begin(), cell.end(), '.', ',');
      else cell = QuotedCell(cell, style);
    }
    text += Joined(cells, style) + LineEnd(style);
  }
  return text;
}

std::string SheetName(const std::string& name, const std::vector<std::string>& taken) {
  std::string clean;
  const std::string forbidden = "[]:*?/\\";
  for (char c : name) clean.push_back(forbidden.find(c) == std::string::npos ? c : '_');
  if (clean.empty()) clean = "sheet";
  if (clean.size() > 31) clean.resize(31);
  std::string candidate = clean;
  for (int i = 2; std::find(taken.begin(), taken.end(), candidate) != taken.end(); ++i) {
    std::string suffix(1, '_');
    suffix += std::to_string(i);
    candidate = clean.substr(0, 31 - suffix.size());
    candidate.append(suffix);
  }
  return candidate;
}

namespace {

void WriteSheet(lxw_workbook* workbook, lxw_worksheet* sheet, const ExportTable& table, lxw_format* bold, lxw_format* italic) {
  std::vector<lxw_format*> formats;
  for (const ExportColumn& c : table.columns) {
    lxw_format* format = nullptr;
    if (c.decimals >= 0) {
      format = workbook_add_format(workbook);
      format_set_num_format(format, XlsxNumberFormat(c.decimals).c_str());
    }
    formats.push_back(format);
  }
  for (size_t c = 0; c < table.columns.size(); ++c) {
    const auto col = static_cast<lxw_col_t>(c);
    worksheet_write_string(sheet, 0, col, table.columns[c].name.c_str(), bold);
    const std::string unit = c == 0 && table.columns[c].unit.empty() ? "units" : table.columns[c].unit;
    if (table.units_row && !unit.empty()) worksheet_write_string(sheet, 1, col, unit.c_str(), italic);
  }
  const lxw_row_t first = table.units_row ? 2 : 1;
  for (size_t r = 0; r < table.rows.size() && r + first < LXW_ROW_MAX; ++r)
    for (size_t c = 0; c < table.columns.size() && c < table.rows[r].size(); ++c) {
      const auto row = static_cast<lxw_row_t>(r + first);
      const auto col = static_cast<lxw_col_t>(c);
      if (const auto* text = std::get_if<std::string>(&table.rows[r][c])) {
        if (!text->empty()) worksheet_write_string(sheet, row, col, text->c_str(), nullptr);
      } else if (const double v = std::get<double>(table.rows[r][c]); std::isfinite(v)) {
        worksheet_write_number(sheet, row, col, Rounded(v, table.columns[c].decimals), formats[c]);
      }
    }
  worksheet_freeze_panes(sheet, first, 0);
}

}  // namespace

void WriteXlsxWorkbook(const std::vector<ExportTable>& tables, const std::filesystem::path& path) {
  lxw_workbook* workbook = workbook_new(path.string().c_str());
  if (!workbook) throw InputError(path.string(), "", "cannot be created", "check that its folder is writable");
  lxw_format* bold = workbook_add_format(workbook);
  format_set_bold(bold);
  lxw_format* italic = workbook_add_format(workbook);
  format_set_italic(italic);
  std::vector<std::string> names;
  for (const ExportTable& table : tables) {
    names.push_back(SheetName(table.name, names));
    WriteSheet(workbook, workbook_add_worksheet(workbook, names.back().c_str()), table, bold, italic);
  }
  const lxw_error error = workbook_close(workbook);
  if (error != LXW_NO_ERROR)
    throw InputError(path.string(), "", std::string("could not be written: ") + lxw_strerror(error),
                     "check the folder and the free disk space");
}

}  // namespace skjump
