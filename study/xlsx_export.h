#pragma once
// Export of study tables to an .xlsx workbook, one sheet per table, for the spreadsheets users
// already keep (core/export_table.h writes it). Numbers stay numbers; NaN cells are left empty.
#include <filesystem>
#include <vector>

#include "core/export_table.h"
#include "study/study_report.h"

namespace skjump::study {

using skjump::SheetName;

// Writes the workbook to `path` (the caller makes it atomic). Throws InputError when the file
// cannot be written.
void WriteXlsx(const std::vector<Table>& tables, const std::filesystem::path& path);

}  // namespace skjump::study
