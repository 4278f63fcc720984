#include "analysis/uncertainty_output.h"

#include <algorithm>
#include <cmath>
#include <sstream>
#include <vector>

#include "core/csv.h"
#include "core/html_escape.h"

namespace skjump {
namespace {

std::string Cell(double value, char delimiter) {
  if (!std::isfinite(value)) return "";
  std::string text = FormatNumber(value);
  if (delimiter == ';')
    for (char& c : text)
      if (c == '.') c = ',';
  return text;
}

// The distance of a by_distance row as the propagation names it ("2", "2.50").
std::string DistanceKey(const std::string& cell, char delimiter) {
  std::string text = cell;
  if (delimiter == ';')
    for (char& c : text)
      if (c == ',') c = '.';
  char* end = nullptr;
  const double d = std::strtod(text.c_str(), &end);
  if (end == text.c_str() || !std::isfinite(d)) return "";
  char buffer[32];
  if (std::abs(d - std::round(d)) < 1e-9)
    std::snprintf(buffer, sizeof buffer, "%.0f", d);
  else
    std::snprintf(buffer, sizeof buffer, "%.2f", d);
  return buffer;
}

}  // namespace

std::string WithIntervalColumns(const std::string& csv, const UncertaintyResult* uncertainty, const std::string& table) {
  if (!uncertainty) return csv;
  std::vector<std::string> lines;
  std::istringstream in(csv);
  for (std::string line; std::getline(in, line);) lines.push_back(line);
  if (lines.empty()) return csv;
  const char delimiter = lines[0].find(',') == std::string::npos && lines[0].find(';') != std::string::npos ? ';' : ',';
  const std::vector<std::string> header = SplitCsvLine(lines[0], delimiter);
  const bool by_distance = table == "by_distance";
  // The row's quantity prefix: "takeoff_posture." or "by_distance.<d>.".
  auto prefix_of = [&](const std::vector<std::string>& cells) {
    if (!by_distance) return table + ".";
    return cells.empty() ? std::string() : "by_distance." + DistanceKey(cells[0], delimiter) + ".";
  };
  // The columns that have an interval in any row.
  std::vector<std::string> covered;
  for (const std::string& column : header) {
    bool any = false;
    for (size_t r = 1; r < lines.size() && !any; ++r) {
      const QuantityInterval* q = uncertainty->Find(prefix_of(SplitCsvLine(lines[r], delimiter)) + column);
      any = q && std::isfinite(q->se);
    }
    if (any && column != "t" && column != "frame") covered.push_back(column);
  }
  std::string out = lines[0];
  for (const std::string& column : covered) out += std::string(1, delimiter) + column + "_lo" + delimiter + column + "_hi" + delimiter + column + "_se";
  out += "\n";
  for (size_t r = 1; r < lines.size(); ++r) {
    if (lines[r].empty()) continue;
    std::string line = lines[r];
    const std::string prefix = prefix_of(SplitCsvLine(lines[r], delimiter));
    for (const std::string& column : covered) {
      const QuantityInterval* q = uncertainty->Find(prefix + column);
      const bool ok = q && std::isfinite(q->se);
      line += delimiter + Cell(ok ? q->lo : NAN, delimiter) + delimiter + Cell(ok ? q->hi : NAN, delimiter) + delimiter +
              Cell(ok ? q->se : NAN, delimiter);
    }
    out += line + "\n";
  }
  return out;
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
