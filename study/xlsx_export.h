#pragma once
// Export of study tables to an .xlsx workbook (libxlsxwriter), one sheet per table, for the
// spreadsheets users already keep. Numbers stay numbers; NaN cells are left empty.
#include <filesystem>
#include <vector>

#include "study/study_report.h"

namespace skjump::study {

// A valid, unique sheet name (at most 31 characters, none of []:*?/\).
std::string SheetName(const std::string& name, const std::vector<std::string>& taken);

// Writes the workbook to `path` (the caller makes it atomic). Throws InputError when the file
// cannot be written.
void WriteXlsx(const std::vector<Table>& tables, const std::filesystem::path& path);

}  // namespace skjump::study
