#pragma once
// Parts shared by the trial report (analysis/report_html.h) and the comparison of jumps
// (analysis/compare_report.h): tables with one row per quantity (its name, symbol and unit from
// core/quantities.h, the definition on hover), the legend section of every quantity shown, and
// time charts on the reports' one time axis (seconds from the take-off) with the photocells
// marked and labelled.
#include <functional>
#include <set>
#include <string>
#include <vector>

#include "core/json_file.h"

namespace skjump {

// One column of a quantity table: its header (HTML, escaped) and the HTML of the cell of a key.
struct QuantityColumn {
  std::string header;
  std::function<std::string(const std::string& key)> cell;
};

// A table with one row per key: the quantity's label (definition in the title attribute) then one
// cell per column. Keys for which every cell is empty are left out (no table at all when none is
// left); `used` (when given) collects the keys shown, for the legend. `id`: the table's element id.
std::string QuantityTable(const std::vector<std::string>& keys, const std::vector<QuantityColumn>& columns,
                          const std::string& id = "", std::set<std::string>* used = nullptr);

// The value of object[key] (object[key] stored as the key says), rounded and scaled for `key`
// (`unit_key` when it differs: "trial.distance" for trial.distance), "" when absent, an en dash
// when null; strings and booleans as they are.
std::string QuantityCell(const Json& object, const std::string& key, const std::string& unit_key = "");

// "<section id="quantities">": every key of `keys` with its label and definition.
std::string QuantityLegend(const std::set<std::string>& keys);

// A time chart: the fields `keys` of `dataset` (values in the shown unit, see ShownRows)
// against "time" (s from the take-off) over [t_min, t_max], one colour per quantity (or, with
// `colour_by` "jump", per jump and the jumps' colours `jump_colours`), the `marks` ([{"t",
// "label"}]: photocells, take-off) drawn as labelled dashed rules.
struct TimeChart {
  std::string title, dataset;
  std::vector<std::string> keys;
  std::string y_title;  // empty: the one key's label
  double t_min = 0, t_max = 0;
  std::string colour_by = "quantity";
  Json jump_colours = Json::array();  // [{"jump", "colour"}] in order
};
Json TimeChartSpec(const TimeChart& chart, const Json& marks);

// Rows of a per-frame or per-sample series ready for the charts: "time" = t - t_zero (s), each
// of `keys` in its shown unit (core/quantities.h; mm for positions) rounded to one decimal more
// than shown; null for a missing value. `extra` fields are copied.
Json ShownRows(const Json& rows, double t_zero, const std::vector<std::string>& keys, const Json& extra = Json::object());

// The labelled marks of a time chart: each photocell ({"name": "pc6", "t"}) labelled "6 m" at
// t - t_zero along the top, and "take-off" at 0 along the bottom (`with_takeoff`).
Json TimeMarks(const Json& photocells, double t_zero, bool with_takeoff);

// [min, max] of the "time" field of rows (0, 0 when none).
std::pair<double, double> TimeRange(const Json& rows);

}  // namespace skjump
