#include "study/xlsx_export.h"

namespace skjump::study {

void WriteXlsx(const std::vector<Table>& tables, const std::filesystem::path& path) {
  std::vector<ExportTable> sheets;
  for (const Table& table : tables) {
    ExportTable sheet;
    sheet.name = table.name;
    sheet.units_row = false;  // study tables carry their units in the column names
    for (const std::string& name : table.header) sheet.columns.push_back({name, "", -1});
    sheet.rows = table.rows;
    sheets.push_back(std::move(sheet));
  }
  WriteXlsxWorkbook(sheets, path);
}

}  // namespace skjump::study
