#pragma once
// The intervals in the result tables: takeoff_posture.csv and by_distance.csv get, after their
// own columns, `<quantity>_lo`, `<quantity>_hi` (the 95 % interval) and `<quantity>_se` (standard
// error), in the quantity's unit, for every column the propagation covered (analysis/uncertainty.h).
// Added to the export tables (core/export_table.h) before they are written, so the CSV dialect,
// the units row, the rounding (the quantity's) and the workbook's sheets apply to them too.
#include <string>

#include "analysis/uncertainty.h"
#include "core/export_table.h"
#include "core/json_file.h"

namespace skjump {

// `name`: "takeoff_posture" (one row per trial) or "by_distance" (rows keyed by the column
// "distance", m). Leaves `table` unchanged without intervals.
void AddIntervalColumns(ExportTable& table, const UncertaintyResult* uncertainty, const std::string& name);

// The report's table of intervals (from results.json "uncertainty"): per take-off quantity and
// force metric its value, 95 % interval, standard error and the largest sources of its variance;
// a sentence when the intervals were not computed. HTML, escaped.
std::string IntervalTableHtml(const Json& results);

}  // namespace skjump
