#include "analysis/uncertainty_output.h"

#include <algorithm>
#include <cmath>
#include <vector>

#include "core/csv.h"
#include "core/quantity_columns.h"
#include "core/html_escape.h"

namespace skjump {
namespace {

// The distance of a by_distance row as the propagation names it ("2", "2.50").
std::string DistanceKey(double d) {
  if (!std::isfinite(d)) return "";
  char buffer[32];
  if (std::abs(d - std::round(d)) < 1e-9)
    std::snprintf(buffer, sizeof buffer, "%.0f", d);
  else
    std::snprintf(buffer, sizeof buffer, "%.2f", d);
  return buffer;
}

// The quantity prefix of a row: "takeoff_posture." or "by_distance.<d>.".
std::string RowPrefix(const std::vector<ExportCell>& row, const std::string& name, int distance_column) {
  if (name != "by_distance") return name + ".";
  if (distance_column < 0 || !std::holds_alternative<double>(row[distance_column])) return "";
  return "by_distance." + DistanceKey(std::get<double>(row[distance_column])) + ".";
}

}  // namespace

void AddIntervalColumns(ExportTable& table, const UncertaintyResult* uncertainty, const std::string& name) {
  if (!uncertainty) return;
  int distance_column = -1;
  for (size_t c = 0; c < table.columns.size(); ++c)
    if (table.columns[c].name == "distance") distance_column = static_cast<int>(c);
  auto interval = [&](const std::vector<ExportCell>& row, const std::string& column) -> const QuantityInterval* {
    const QuantityInterval* q = uncertainty->Find(RowPrefix(row, name, distance_column) + column);
    return q && std::isfinite(q->se) ? q : nullptr;
  };
  // The columns that have an interval in any row (not the instant itself: t, frame).
  std::vector<std::string> covered;
  for (const ExportColumn& column : table.columns) {
    if (column.name == "t" || column.name == "frame") continue;
    if (std::any_of(table.rows.begin(), table.rows.end(), [&](const auto& row) { return interval(row, column.name) != nullptr; }))
      covered.push_back(column.name);
  }
  for (const std::string& column : covered)
    for (const char* suffix : {"_lo", "_hi", "_se"}) table.columns.push_back(QuantityColumn(column + suffix));
  for (auto& row : table.rows) {
    std::vector<ExportCell> added;
    for (const std::string& column : covered) {
      const QuantityInterval* q = interval(row, column);
      added.insert(added.end(), {q ? q->lo : NAN, q ? q->hi : NAN, q ? q->se : NAN});
    }
    row.insert(row.end(), added.begin(), added.end());
  }
}

namespace {

// "62 % calibration, 31 % tracking" from a quantity's shares (largest first, those of 5 % or more).
std::string SharesText(const Json& shares) {
  std::vector<std::pair<double, std::string>> order;
  for (const auto& [name, share] : shares.items())
    if (share.is_number()) order.emplace_back(-share.get<double>(), name);
  std::sort(order.begin(), order.end());
  std::string text;
  for (size_t i = 0; i < order.size() && i < 3; ++i) {
    if (i > 0 && -order[i].first < 0.05) break;
    char buffer[64];
    std::snprintf(buffer, sizeof buffer, "%s%.0f %% %s", i ? ", " : "", -order[i].first * 100, order[i].second.c_str());
    text += buffer;
  }
  return text;
}

std::string Decimal(double value, int digits) {
  if (!std::isfinite(value)) return "";
  char buffer[64];
  std::snprintf(buffer, sizeof buffer, "%.*f", digits, value);
  return buffer;
}

}  // namespace

std::string IntervalTableHtml(const Json& results) {
  const Json u = results.value("uncertainty", Json());
  if (!u.is_object())
    return "<p class=\"note\">No intervals: the analysis ran with --uncertainty off (docs/uncertainty.md).</p>\n";
  const Json& quantities = u.at("quantities");
  std::string html = "<h3>95 % intervals (" + std::to_string(u.value("draws", 0)) +
                     " Monte Carlo draws, docs/uncertainty.md)</h3>\n<table class=\"grid\"><tr><th>quantity</th><th>value</th>"
                     "<th>95 % interval</th><th>standard error</th><th>largest sources of the variance</th></tr>";
  const char* keys[] = {"takeoff_posture.epsilon", "takeoff_posture.theta", "takeoff_posture.tau", "takeoff_posture.kappa",
                        "takeoff_posture.gamma", "takeoff_posture.alpha", "takeoff_posture.beta", "takeoff_posture.knee",
                        "takeoff_posture.hip", "takeoff_posture.sigma", "takeoff_posture.CGx", "takeoff_posture.CGy",
                        "takeoff_posture.Vx", "takeoff_posture.Vy", "takeoff_posture.V", "takeoff_posture.knee_0m",
                        "takeoff_posture.hip_0m", "takeoff_posture.delta_kappa", "takeoff_posture.delta_tau", "force.Fmax1",
                        "force.Fmax2", "force.F2_F1", "force.Vmax", "force.DCG_min", "force.T1", "force.DCG_0m",
                        "force.F_mean_6_0", "force.Fz_peak", "force.I_6_0"};
  for (const char* key : keys) {
    if (!quantities.contains(key)) continue;
    const Json& q = quantities.at(key);
    const auto number = [&q](const char* field) { return q.value(field, Json()).is_number() ? q.at(field).get<double>() : NAN; };
    const std::string name = std::string(key).substr(std::string(key).find('.') + 1);
    const int digits = name[0] == 'V' || name[0] == 'C' || name[0] == 'D' || name[0] == 'F' || name[0] == 'I' || name[0] == 'T' ? 3 : 2;
    html += "<tr><th>" + EscapeHtml(name) + "</th><td>" + Decimal(number("value"), digits) + "</td><td>" +
            (std::isfinite(number("lo")) ? "[" + Decimal(number("lo"), digits) + ", " + Decimal(number("hi"), digits) + "]" : "not enough draws") +
            "</td><td>" + Decimal(number("se"), digits) + "</td><td>" + EscapeHtml(SharesText(q.value("shares", Json::object()))) +
            "</td></tr>";
  }
  return html + "</table>\n";
}

}  // namespace skjump
