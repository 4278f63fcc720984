#include "analysis/report_parts.h"

#include <cmath>

#include "core/html_escape.h"
#include "core/quantities.h"
#include "core/report_page.h"

namespace skjump {
namespace {

std::string Definition(const std::string& key) {
  const Quantity* q = FindQuantity(key);
  return q ? QuantityLabel(key) + ": " + std::string(q->definition) : key;
}

double Rounded(double value, int decimals) {
  const double factor = std::pow(10.0, decimals);
  return std::round(value * factor) / factor;
}

// The label of a photocell named "pc6": "6 m" (before the edge); other names as they are.
std::string PhotocellLabel(const std::string& name) {
  if (name.size() > 2 && name.compare(0, 2, "pc") == 0 && name.find_first_not_of("0123456789", 2) == std::string::npos)
    return name.substr(2) + " m";
  return name;
}

}  // namespace

std::string QuantityTable(const std::vector<std::string>& keys, const std::vector<QuantityColumn>& columns, const std::string& id,
                          std::set<std::string>* used) {
  std::string html = "<table class=\"quantities\"" + (id.empty() ? std::string() : " id=\"" + id + "\"") + "><tr><th>quantity</th>";
  for (const QuantityColumn& column : columns) html += "<th>" + column.header + "</th>";
  html += "</tr>";
  int rows = 0;
  for (const std::string& key : keys) {
    std::string cells;
    bool any = false;
    for (const QuantityColumn& column : columns) {
      const std::string cell = column.cell(key);
      any = any || !cell.empty();
      cells += "<td>" + cell + "</td>";
    }
    if (!any) continue;
    ++rows;
    if (used) used->insert(key);
    html += "<tr data-key=\"" + EscapeHtml(key) + "\"><th title=\"" + EscapeHtml(Definition(key)) + "\">" + EscapeHtml(QuantityLabel(key)) +
            "</th>" + cells + "</tr>";
  }
  return rows ? html + "</table>\n" : std::string();
}

std::string QuantityCell(const Json& object, const std::string& key, const std::string& unit_key) {
  if (!object.is_object() || !object.contains(key)) return "";
  const Json& value = object.at(key);
  if (value.is_string()) return EscapeHtml(value.get<std::string>());
  if (value.is_boolean()) return value.get<bool>() ? "yes" : "no";
  return EscapeHtml(FormatQuantity(unit_key.empty() ? key : unit_key, value.is_number() ? value.get<double>() : NAN));
}

std::string QuantityLegend(const std::set<std::string>& keys) {
  std::string html = "<section id=\"quantities\"><h2>Quantities in this report</h2><dl class=\"legend\">";
  for (const Quantity& q : AllQuantities()) {
    if (!keys.count(std::string(q.key))) continue;
    html += "<dt>" + EscapeHtml(QuantityLabel(q.key)) + "</dt><dd>" + EscapeHtml(std::string(q.definition)) + "</dd>";
  }
  return html + "</dl><p class=\"note\">Times are seconds from the take-off (the instant the ankle crosses the edge, X = 0); "
                "angles are counter-clockwise positive as seen from the right side.</p></section>\n";
}

Json ShownRows(const Json& rows, double t_zero, const std::vector<std::string>& keys, const Json& extra) {
  Json out = Json::array();
  if (!rows.is_array()) return out;
  for (const Json& row : rows) {
    if (!row.contains("t") || !row.at("t").is_number()) continue;
    Json shown = extra;
    shown["time"] = Rounded(row.at("t").get<double>() - t_zero, 5);
    for (const std::string& key : keys) {
      const Json value = row.value(key, Json());
      const Quantity* q = FindQuantity(key);
      shown[key] = value.is_number() && std::isfinite(value.get<double>())
                       ? Json(Rounded(ShownValue(key, value.get<double>()), (q ? q->decimals : 3) + 1))
                       : Json(nullptr);
    }
    out.push_back(shown);
  }
  return out;
}

Json TimeMarks(const Json& photocells, double t_zero, bool with_takeoff) {
  Json marks = Json::array();
  if (photocells.is_array())
    for (const Json& cell : photocells)
      if (cell.value("t", Json()).is_number())
        marks.push_back({{"t", cell.at("t").get<double>() - t_zero}, {"label", PhotocellLabel(cell.value("name", ""))}, {"y", 8},
                         {"what", "photocell " + PhotocellLabel(cell.value("name", "")) + " before the edge"}});
  if (with_takeoff) marks.push_back({{"t", 0.0}, {"label", "take-off"}, {"y", 190}, {"what", "take-off: the ankle crosses the edge"}});
  return marks;
}

std::pair<double, double> TimeRange(const Json& rows) {
  double lo = INFINITY, hi = -INFINITY;
  for (const Json& row : rows)
    if (row.value("time", Json()).is_number()) {
      lo = std::min(lo, row.at("time").get<double>());
      hi = std::max(hi, row.at("time").get<double>());
    }
  return std::isfinite(lo) ? std::make_pair(lo, hi) : std::make_pair(0.0, 0.0);
}

Json TimeChartSpec(const TimeChart& chart, const Json& marks) {
  const Json domain = Json::array({chart.t_min, chart.t_max});
  const Json x = {{"field", "time"}, {"type", "quantitative"}, {"title", QuantityLabel("time")}, {"scale", {{"domain", domain}, {"nice", false}}}};
  Json names = Json::object();
  for (const std::string& key : chart.keys) names[key] = QuantityLabel(key);
  Json colour;
  if (chart.colour_by == "jump") {
    Json domain_j = Json::array(), range = Json::array();
    for (const Json& j : chart.jump_colours) {
      domain_j.push_back(j.at("jump"));
      range.push_back(j.at("colour"));
    }
    colour = {{"field", "jump"}, {"type", "nominal"}, {"title", nullptr}, {"scale", {{"domain", domain_j}, {"range", range}}},
              {"legend", {{"orient", "bottom"}, {"direction", "vertical"}}}};
  } else {
    colour = {{"field", "quantity_name"}, {"type", "nominal"}, {"title", nullptr},
              {"legend", chart.keys.size() > 1 ? Json({{"orient", "bottom"}, {"columns", 2}, {"labelLimit", 280}}) : Json(nullptr)}};
  }
  Json line = {{"transform", Json::array({{{"fold", chart.keys}, {"as", {"quantity", "value"}}},
                                         {{"filter", "isValid(datum.value)"}},
                                         {{"calculate", names.dump() + "[datum.quantity]"}, {"as", "quantity_name"}}})},
               {"mark", {{"type", "line"}, {"clip", true}}},
               {"encoding",
                {{"x", x},
                 {"y", {{"field", "value"}, {"type", "quantitative"},
                        {"title", chart.y_title.empty() && !chart.keys.empty() ? QuantityLabel(chart.keys[0]) : chart.y_title},
                        {"scale", {{"zero", false}}}}},
                 {"color", colour},
                 {"detail", {{"field", "quantity"}}}}}};
  Json layers = Json::array({line});
  if (marks.is_array() && !marks.empty()) {
    const Json in_view = {{"filter", "datum.t >= " + std::to_string(chart.t_min) + " && datum.t <= " + std::to_string(chart.t_max)}};
    const Json mark_x = {{"field", "t"}, {"type", "quantitative"}, {"title", QuantityLabel("time")}};
    layers.push_back({{"data", {{"values", marks}}}, {"transform", Json::array({in_view})},
                      {"mark", {{"type", "rule"}, {"strokeDash", {4, 3}}, {"color", "#777"}}},
                      {"encoding", {{"x", mark_x}, {"tooltip", {{"field", "what"}}}}}});
    layers.push_back({{"data", {{"values", marks}}}, {"transform", Json::array({in_view})},
                      {"mark", {{"type", "text"}, {"align", "left"}, {"dx", 3}, {"fontSize", 10}, {"color", "#444"}}},
                      {"encoding", {{"x", mark_x},
                                    {"y", {{"field", "y"}, {"type", "quantitative"}, {"scale", nullptr}}},
                                    {"text", {{"field", "label"}}}}}});
  }
  return {{"$schema", kVegaLiteSchema}, {"title", chart.title}, {"width", 540}, {"height", 200},
          {"data", {{"name", chart.dataset}}}, {"layer", layers}};
}

}  // namespace skjump
