#pragma once
// The intervals in the result tables: takeoff_posture.csv and by_distance.csv get, after their
// own columns, `<quantity>_lo`, `<quantity>_hi` (the 95 % interval) and `<quantity>_se` (standard
// error), in the quantity's unit, for every column the propagation covered (analysis/uncertainty.h).
// A text transform of the finished table, so the tables' own writers stay as they are.
#include <string>

#include "analysis/uncertainty.h"
#include "core/json_file.h"

namespace skjump {

// `table`: "takeoff_posture" (one row per trial) or "by_distance" (rows keyed by the first
// column, the distance in m). Returns `csv` unchanged without intervals. The delimiter is the
// header's (',' or ';'; with ';' numbers are written with a decimal comma).
std::string WithIntervalColumns(const std::string& csv, const UncertaintyResult* uncertainty, const std::string& table);

// The report's table of intervals (from results.json "uncertainty"): per take-off quantity and
// force metric its value, 95 % interval, standard error and the largest sources of its variance;
// a sentence when the intervals were not computed. HTML, escaped.
std::string IntervalTableHtml(const Json& results);

}  // namespace skjump
