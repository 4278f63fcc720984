#include "study/xlsx_export.h"

#include <algorithm>
#include <cmath>

#include <xlsxwriter.h>

#include "core/error.h"

namespace skjump::study {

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

void WriteXlsx(const std::vector<Table>& tables, const std::filesystem::path& path) {
  lxw_workbook* workbook = workbook_new(path.string().c_str());
  if (!workbook) throw InputError(path.string(), "", "cannot be created", "check that its folder is writable");
  lxw_format* bold = workbook_add_format(workbook);
  format_set_bold(bold);
  std::vector<std::string> names;
  for (const auto& table : tables) {
    const std::string sheet_name = SheetName(table.name, names);
    names.push_back(sheet_name);
    lxw_worksheet* sheet = workbook_add_worksheet(workbook, sheet_name.c_str());
    for (size_t c = 0; c < table.header.size(); ++c)
      worksheet_write_string(sheet, 0, static_cast<lxw_col_t>(c), table.header[c].c_str(), bold);
    for (size_t r = 0; r < table.rows.size() && r + 1 < LXW_ROW_MAX; ++r)
      for (size_t c = 0; c < table.rows[r].size(); ++c) {
        const auto row = static_cast<lxw_row_t>(r + 1);
        const auto col = static_cast<lxw_col_t>(c);
        if (const auto* text = std::get_if<std::string>(&table.rows[r][c])) {
          if (!text->empty()) worksheet_write_string(sheet, row, col, text->c_str(), nullptr);
        } else if (std::isfinite(std::get<double>(table.rows[r][c]))) {
          worksheet_write_number(sheet, row, col, std::get<double>(table.rows[r][c]), nullptr);
        }
      }
    worksheet_freeze_panes(sheet, 1, 0);
  }
  const lxw_error error = workbook_close(workbook);
  if (error != LXW_NO_ERROR)
    throw InputError(path.string(), "", std::string("could not be written: ") + lxw_strerror(error),
                     "check the folder and the free disk space");
}

}  // namespace skjump::study
