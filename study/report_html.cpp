#include "study/report_html.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "core/report_page.h"

namespace skjump::study {
namespace {

std::string Num(double v, int digits = 4) {
  if (!std::isfinite(v)) return "";
  char buffer[64];
  std::snprintf(buffer, sizeof buffer, "%.*g", digits, v);
  return buffer;
}

bool IsLongTable(const std::string& name) { return name == "trials" || name == "force_curves"; }

const Table* FindTable(const StudyReport& report, const std::string& name) {
  for (const auto& t : report.tables)
    if (t.name == name) return &t;
  return nullptr;
}

// Index of a column, or -1.
int Column(const Table& table, const std::string& name) {
  const auto it = std::find(table.header.begin(), table.header.end(), name);
  return it == table.header.end() ? -1 : static_cast<int>(it - table.header.begin());
}

Json CellJson(const std::vector<Cell>& row, int column) {
  if (column < 0 || static_cast<size_t>(column) >= row.size()) return Json();
  const Cell& cell = row[static_cast<size_t>(column)];
  if (const auto* text = std::get_if<std::string>(&cell)) return *text;
  const double v = std::get<double>(cell);
  return std::isfinite(v) ? Json(v) : Json();
}

double CellNumber(const std::vector<Cell>& row, int column) {
  if (column < 0 || static_cast<size_t>(column) >= row.size()) return NAN;
  const auto* v = std::get_if<double>(&row[static_cast<size_t>(column)]);
  return v ? *v : NAN;
}

std::string CellText(const std::vector<Cell>& row, int column) {
  if (column < 0 || static_cast<size_t>(column) >= row.size()) return "";
  const auto* v = std::get_if<std::string>(&row[static_cast<size_t>(column)]);
  return v ? *v : Num(std::get<double>(row[static_cast<size_t>(column)]));
}

// The heat maps' rows: the metrics with a significant result (p < 0.05) in some round, in the
// order the table first lists them; every metric when none is. The tables hold all of them.
Json SignificantRows(const Json& rows, Json& metrics) {
  std::vector<std::string> significant;
  for (const Json& row : rows)
    if (row["p"].is_number() && row["p"].get<double>() < 0.05) significant.push_back(row["metric"].get<std::string>());
  Json out = Json::array();
  metrics = Json::array();
  for (const Json& row : rows) {
    const std::string metric = row["metric"].get<std::string>();
    if (!significant.empty() && std::find(significant.begin(), significant.end(), metric) == significant.end()) continue;
    if (std::find(metrics.begin(), metrics.end(), row["metric"]) == metrics.end()) metrics.push_back(metric);
    out.push_back(row);
  }
  return out;
}

// A heat map of `value` (diverging colours on [-limit, limit]) by round (x) and metric (y), with
// the significance marks written in the cells.
Json HeatMap(const std::string& title, const std::string& dataset, const Json& metrics, const std::string& value,
             const std::string& value_title, double limit) {
  const Json x = {{"field", "round"}, {"type", "ordinal"}, {"title", "round"}, {"axis", {{"orient", "top"}, {"labelAngle", 0}}}};
  const Json y = {{"field", "metric"}, {"type", "nominal"}, {"title", nullptr}, {"sort", metrics}};
  return {{"$schema", kVegaLiteSchema},
          {"title", title},
          {"data", {{"name", dataset}}},
          {"width", {{"step", 44}}},
          {"height", {{"step", 13}}},
          {"encoding", {{"x", x}, {"y", y}}},
          {"layer", Json::array({{{"mark", "rect"},
                                  {"encoding", {{"color", {{"field", value}, {"type", "quantitative"}, {"title", value_title},
                                                           {"scale", {{"scheme", "redblue"}, {"domain", {-limit, limit}}, {"clamp", true}}}}},
                                                {"tooltip", Json::array({{{"field", "metric"}}, {{"field", "round"}},
                                                                         {{"field", value}, {"format", ".3f"}}, {{"field", "p"}, {"format", ".4g"}}})}}}},
                                 {{"transform", Json::array({{{"filter", "indexof(datum.mark, '*') == 0"}}})},
                                  {"mark", {{"type", "text"}, {"fontSize", 9}}},
                                  {"encoding", {{"text", {{"field", "mark"}}}}}}})}};
}

}  // namespace

Json FigureRows(const Figure& figure) {
  Json rows = Json::array();
  for (size_t k = 0; k < figure.series.size(); ++k) {
    const auto& s = figure.series[k];
    for (size_t i = 0; i < s.x.size() && i < s.y.size(); ++i) {
      if (!std::isfinite(s.x[i]) || !std::isfinite(s.y[i])) continue;
      Json row = {{"series", s.name}, {"series_index", k}, {"i", i}, {"line", s.line}, {"x", s.x[i]}, {"y", s.y[i]}};
      if (i < s.error.size() && std::isfinite(s.error[i]) && s.error[i] > 0) {
        row["lo"] = s.y[i] - s.error[i];
        row["hi"] = s.y[i] + s.error[i];
      }
      rows.push_back(std::move(row));
    }
  }
  return rows;
}

Json FigureSpec(const Figure& figure, const std::string& dataset) {
  Json names = Json::array();
  bool any_error = false;
  for (const auto& s : figure.series) {
    names.push_back(s.name);
    any_error = any_error || !s.error.empty();
  }
  const Json x = {{"field", "x"}, {"type", "quantitative"}, {"title", figure.x_label}, {"scale", {{"zero", false}}}};
  const Json y = {{"field", "y"}, {"type", "quantitative"}, {"title", figure.y_label}, {"scale", {{"zero", false}}}};
  const Json color = {{"field", "series"}, {"type", "nominal"}, {"title", nullptr},
                      {"scale", {{"domain", names}, {"scheme", names.size() > 10 ? "tableau20" : "category10"}}},
                      {"legend", {{"labelLimit", 160}}}};
  const Json tooltip = Json::array({{{"field", "series"}}, {{"field", "x"}, {"format", ".4g"}}, {{"field", "y"}, {"format", ".4g"}}});
  Json layers = Json::array();
  layers.push_back({{"transform", Json::array({{{"filter", "datum.line"}}})},
                    {"mark", {{"type", "line"}, {"strokeWidth", 1.5}}},
                    {"encoding", {{"x", x}, {"y", y}, {"color", color}, {"order", {{"field", "i"}, {"type", "quantitative"}}}}}});
  layers.push_back({{"transform", Json::array({{{"filter", "!datum.line || isValid(datum.lo)"}}})},
                    {"mark", {{"type", "point"}, {"filled", true}, {"size", 30}}},
                    {"encoding", {{"x", x}, {"y", y}, {"color", color}, {"tooltip", tooltip}}}});
  if (any_error)
    layers.push_back({{"transform", Json::array({{{"filter", "isValid(datum.lo)"}}})},
                      {"mark", "rule"},
                      {"encoding", {{"x", x}, {"y", {{"field", "lo"}, {"type", "quantitative"}}}, {"y2", {{"field", "hi"}}}, {"color", color}}}});
  return {{"$schema", kVegaLiteSchema}, {"title", figure.title}, {"width", 330}, {"height", 220},
          {"data", {{"name", dataset}}}, {"layer", layers}};
}

std::string StudyHtml(const StudyReport& report, const std::string& title, const std::string& subtitle) {
  ReportPage page(title);
  std::string html = "<p class=\"note\">" + EscapeHtml(subtitle) + "</p>\n";
  html += "<p>" + std::to_string(report.summary.value("trials", 0)) + " trials, " +
          std::to_string(report.summary.value("athletes", 0)) + " athletes.</p>\n<ul>";
  html += "<li><a href=\"#figures\">Figures</a></li>";
  for (const auto& t : report.tables)
    html += "<li><a href=\"#" + EscapeHtml(t.name) + "\">" + EscapeHtml(t.title) + "</a> (" + EscapeHtml(t.name) + ".csv, " +
            std::to_string(t.rows.size()) + " rows)</li>";
  html += "</ul>\n<h2 id=\"figures\">Figures</h2>\n";
  html += "<p class=\"note\">The heat maps show the metrics with p &lt; 0.05 in some round (all metrics when none is); "
          "the tables below list every one.</p>\n";
  page.AddHtml(html);

  // Correlations with the target, per round (Figs. 4-6 in numbers).
  if (const Table* t = FindTable(report, "correlations"); t && !t->rows.empty()) {
    const int metric = Column(*t, "metric"), round = Column(*t, "round"), r = Column(*t, "pearson_r"),
              p = Column(*t, "pearson_p"), mark = Column(*t, "pearson_mark");
    Json rows = Json::array();
    for (const auto& row : t->rows)
      rows.push_back({{"metric", CellText(row, metric)}, {"round", CellText(row, round)}, {"value", CellJson(row, r)},
                      {"p", CellJson(row, p)}, {"mark", CellText(row, mark)}});
    Json metrics;
    rows = SignificantRows(rows, metrics);
    page.AddDataset("correlations", rows);
    page.AddChart("chart-correlations", HeatMap(t->title + " per round (Pearson r; * p<0.05 ... **** p<0.0001)", "correlations",
                                                metrics, "value", "r", 1.0));
  }
  // Group comparisons: standardised mean difference (a - b) / sqrt((sd_a^2 + sd_b^2) / 2).
  for (const char* name : {"groups_longest_shortest", "groups_top_next"}) {
    const Table* t = FindTable(report, name);
    if (!t || t->rows.empty()) continue;
    const int metric = Column(*t, "metric"), round = Column(*t, "round"), mean_a = Column(*t, "mean_a"), mean_b = Column(*t, "mean_b"),
              sd_a = Column(*t, "sd_a"), sd_b = Column(*t, "sd_b"), p = Column(*t, "p"), mark = Column(*t, "mark");
    Json rows = Json::array();
    for (const auto& row : t->rows) {
      const double sa = CellNumber(row, sd_a), sb = CellNumber(row, sd_b);
      const double pooled = std::sqrt((sa * sa + sb * sb) / 2);
      const double d = pooled > 0 ? (CellNumber(row, mean_a) - CellNumber(row, mean_b)) / pooled : NAN;
      rows.push_back({{"metric", CellText(row, metric)}, {"round", CellText(row, round)}, {"value", std::isfinite(d) ? Json(d) : Json()},
                      {"p", CellJson(row, p)}, {"mark", CellText(row, mark)}});
    }
    Json metrics;
    rows = SignificantRows(rows, metrics);
    page.AddDataset(name, rows);
    page.AddChart(std::string("chart-") + name,
                  HeatMap(t->title + ": (mean a - mean b) / pooled SD, marks of the group test", name, metrics, "value", "d", 2.0));
  }
  // Per-athlete means +-SD (Table 5), one panel per metric.
  if (const Table* t = FindTable(report, "athlete_means"); t && !t->rows.empty()) {
    Json rows = Json::array();
    for (size_t c = 0; c < t->header.size(); ++c) {
      const std::string& h = t->header[c];
      if (h.size() < 6 || h.compare(h.size() - 5, 5, "_mean") != 0) continue;
      const std::string metric = h.substr(0, h.size() - 5);
      const int sd = Column(*t, metric + "_sd");
      for (const auto& row : t->rows) {
        const std::string athlete = CellText(row, 0);
        const double mean = CellNumber(row, static_cast<int>(c)), s = CellNumber(row, sd);
        if (athlete == "Total" || !std::isfinite(mean)) continue;
        Json out = {{"athlete", athlete}, {"metric", metric}, {"mean", mean}};
        if (std::isfinite(s)) out["lo"] = mean - s, out["hi"] = mean + s;
        rows.push_back(std::move(out));
      }
    }
    if (!rows.empty()) {
      page.AddDataset("athlete_means", rows);
      const Json x = {{"field", "athlete"}, {"type", "nominal"}, {"title", nullptr}, {"sort", nullptr}};
      page.AddChart("chart-athlete-means",
                    {{"$schema", kVegaLiteSchema},
                     {"title", t->title + ": mean +-SD of each athlete's trials"},
                     {"data", {{"name", "athlete_means"}}},
                     {"facet", {{"column", {{"field", "metric"}, {"type", "nominal"}, {"title", nullptr}}}}},
                     {"resolve", {{"scale", {{"y", "independent"}}}}},
                     {"spec", {{"width", 260}, {"height", 200},
                               {"layer", Json::array({{{"mark", "rule"}, {"encoding", {{"x", x}, {"y", {{"field", "lo"}, {"type", "quantitative"}, {"title", nullptr}, {"scale", {{"zero", false}}}}}, {"y2", {{"field", "hi"}}}}}},
                                                      {{"mark", {{"type", "point"}, {"filled", true}}},
                                                       {"encoding", {{"x", x}, {"y", {{"field", "mean"}, {"type", "quantitative"}, {"scale", {{"zero", false}}}}},
                                                                     {"tooltip", Json::array({{{"field", "athlete"}}, {{"field", "mean"}, {"format", ".4g"}}})}}}}})}}}});
    }
  }
  // The report's figures.
  page.AddHtml("<div class=\"plots\">");
  for (size_t k = 0; k < report.figures.size(); ++k) {
    const Figure& f = report.figures[k];
    const std::string name = "figure" + std::to_string(k);
    page.AddDataset(name, FigureRows(f));
    page.AddHtml("<div>");
    page.AddChart("chart-" + name, FigureSpec(f, name));
    if (!f.note.empty()) page.AddHtml("<p class=\"note\">" + EscapeHtml(f.note) + "</p>");
    page.AddHtml("</div>");
  }
  page.AddHtml("</div>\n");

  html.clear();
  for (const auto& t : report.tables) {
    html += "<h2 id=\"" + EscapeHtml(t.name) + "\">" + EscapeHtml(t.title) + "</h2>\n<p class=\"note\">" + EscapeHtml(t.note) +
            " &mdash; " + EscapeHtml(t.name) + ".csv</p>\n";
    if (IsLongTable(t.name)) {
      html += "<p class=\"note\">" + std::to_string(t.rows.size()) + " rows: see " + EscapeHtml(t.name) + ".csv</p>\n";
      continue;
    }
    if (t.rows.empty()) {
      html += "<p class=\"note\">no rows (not enough data)</p>\n";
      continue;
    }
    html += "<table><tr>";
    for (const auto& h : t.header) html += "<th>" + EscapeHtml(h) + "</th>";
    html += "</tr>\n";
    for (const auto& row : t.rows) {
      html += "<tr>";
      for (size_t i = 0; i < row.size(); ++i) {
        if (const auto* text = std::get_if<std::string>(&row[i])) {
          const bool mark = !text->empty() && (*text)[0] == '*';
          html += std::string(mark ? "<td class=\"l sig\">" : "<td class=\"l\">") + EscapeHtml(*text) + "</td>";
        } else {
          html += "<td>" + Num(std::get<double>(row[i])) + "</td>";
        }
      }
      html += "</tr>\n";
    }
    html += "</table>\n";
  }
  page.AddHtml(html);
  return page.Render();
}

}  // namespace skjump::study
