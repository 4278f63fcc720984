#include "study/report_html.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>

namespace skjump::study {
namespace {

const char* const kPalette[] = {"#1f77b4", "#d62728", "#2ca02c", "#ff7f0e", "#9467bd", "#8c564b",
                                "#e377c2", "#7f7f7f", "#bcbd22", "#17becf"};

std::string Num(double v, int digits = 4) {
  if (!std::isfinite(v)) return "";
  char buffer[64];
  std::snprintf(buffer, sizeof buffer, "%.*g", digits, v);
  return buffer;
}

std::string Coord(double v) {
  char buffer[32];
  std::snprintf(buffer, sizeof buffer, "%.1f", v);
  return buffer;
}

// Round tick spacing covering [lo, hi] with about 5 ticks.
std::vector<double> Ticks(double lo, double hi) {
  const double span = hi - lo;
  const double raw = span / 5;
  const double magnitude = std::pow(10.0, std::floor(std::log10(raw)));
  double step = magnitude;
  for (double m : {1.0, 2.0, 2.5, 5.0, 10.0})
    if (m * magnitude >= raw) {
      step = m * magnitude;
      break;
    }
  std::vector<double> ticks;
  for (double t = std::ceil(lo / step) * step; t <= hi + 1e-9 * span; t += step) ticks.push_back(std::fabs(t) < 1e-12 * step ? 0 : t);
  return ticks;
}

bool IsLongTable(const std::string& name) { return name == "trials" || name == "force_curves"; }

}  // namespace

std::string FigureSvg(const Figure& figure) {
  const double width = 560, height = 340, left = 70, right = 150, top = 30, bottom = 50;
  double x0 = std::numeric_limits<double>::infinity(), x1 = -x0, y0 = x0, y1 = -x0;
  for (const auto& s : figure.series)
    for (size_t i = 0; i < s.x.size(); ++i) {
      if (!std::isfinite(s.x[i]) || !std::isfinite(s.y[i])) continue;
      const double e = i < s.error.size() && std::isfinite(s.error[i]) ? s.error[i] : 0;
      x0 = std::min(x0, s.x[i]);
      x1 = std::max(x1, s.x[i]);
      y0 = std::min(y0, s.y[i] - e);
      y1 = std::max(y1, s.y[i] + e);
    }
  std::string svg = "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"" + Coord(width) + "\" height=\"" + Coord(height) +
                    "\" viewBox=\"0 0 " + Coord(width) + " " + Coord(height) + "\" role=\"img\">";
  svg += "<title>" + EscapeHtml(figure.title) + "</title>";
  svg += "<text x=\"" + Coord(left) + "\" y=\"18\" class=\"ft\">" + EscapeHtml(figure.title) + "</text>";
  if (!std::isfinite(x0)) return svg + "<text x=\"80\" y=\"120\">no data</text></svg>";
  if (x1 - x0 < 1e-12) x0 -= 0.5, x1 += 0.5;
  if (y1 - y0 < 1e-12) y0 -= 0.5, y1 += 0.5;
  const double px = (x1 - x0) * 0.05, py = (y1 - y0) * 0.08;
  x0 -= px, x1 += px, y0 -= py, y1 += py;
  const double plot_w = width - left - right, plot_h = height - top - bottom;
  auto X = [&](double x) { return left + (x - x0) / (x1 - x0) * plot_w; };
  auto Y = [&](double y) { return top + (y1 - y) / (y1 - y0) * plot_h; };
  svg += "<rect x=\"" + Coord(left) + "\" y=\"" + Coord(top) + "\" width=\"" + Coord(plot_w) + "\" height=\"" + Coord(plot_h) +
         "\" fill=\"none\" stroke=\"#444\"/>";
  for (double t : Ticks(x0, x1))
    svg += "<line x1=\"" + Coord(X(t)) + "\" y1=\"" + Coord(top + plot_h) + "\" x2=\"" + Coord(X(t)) + "\" y2=\"" +
           Coord(top + plot_h + 5) + "\" stroke=\"#444\"/><text x=\"" + Coord(X(t)) + "\" y=\"" + Coord(top + plot_h + 18) +
           "\" text-anchor=\"middle\">" + Num(t) + "</text>";
  for (double t : Ticks(y0, y1))
    svg += "<line x1=\"" + Coord(left - 5) + "\" y1=\"" + Coord(Y(t)) + "\" x2=\"" + Coord(left) + "\" y2=\"" + Coord(Y(t)) +
           "\" stroke=\"#444\"/><text x=\"" + Coord(left - 8) + "\" y=\"" + Coord(Y(t) + 4) + "\" text-anchor=\"end\">" +
           Num(t) + "</text>";
  svg += "<text x=\"" + Coord(left + plot_w / 2) + "\" y=\"" + Coord(height - 8) + "\" text-anchor=\"middle\">" +
         EscapeHtml(figure.x_label) + "</text>";
  svg += "<text transform=\"translate(16," + Coord(top + plot_h / 2) + ") rotate(-90)\" text-anchor=\"middle\">" +
         EscapeHtml(figure.y_label) + "</text>";
  for (size_t k = 0; k < figure.series.size(); ++k) {
    const auto& s = figure.series[k];
    const std::string color = kPalette[k % 10];
    if (s.line) {
      std::string points;
      for (size_t i = 0; i < s.x.size(); ++i)
        if (std::isfinite(s.x[i]) && std::isfinite(s.y[i])) points += Coord(X(s.x[i])) + "," + Coord(Y(s.y[i])) + " ";
      svg += "<polyline fill=\"none\" stroke=\"" + color + "\" stroke-width=\"1.5\" points=\"" + points + "\"/>";
    }
    for (size_t i = 0; i < s.x.size(); ++i) {
      if (!std::isfinite(s.x[i]) || !std::isfinite(s.y[i])) continue;
      if (i < s.error.size() && std::isfinite(s.error[i]) && s.error[i] > 0)
        svg += "<line x1=\"" + Coord(X(s.x[i])) + "\" y1=\"" + Coord(Y(s.y[i] - s.error[i])) + "\" x2=\"" + Coord(X(s.x[i])) +
               "\" y2=\"" + Coord(Y(s.y[i] + s.error[i])) + "\" stroke=\"" + color + "\"/>";
      if (!s.line || !s.error.empty())
        svg += "<circle cx=\"" + Coord(X(s.x[i])) + "\" cy=\"" + Coord(Y(s.y[i])) + "\" r=\"3\" fill=\"" + color + "\"/>";
    }
    if (k < 14) {
      const double ly = top + 12 + 16 * static_cast<double>(k);
      svg += "<rect x=\"" + Coord(width - right + 10) + "\" y=\"" + Coord(ly - 8) + "\" width=\"10\" height=\"10\" fill=\"" +
             color + "\"/><text x=\"" + Coord(width - right + 25) + "\" y=\"" + Coord(ly + 1) + "\">" +
             EscapeHtml(s.name.size() > 22 ? s.name.substr(0, 21) + "…" : s.name) + "</text>";
    } else if (k == 14) {
      svg += "<text x=\"" + Coord(width - right + 10) + "\" y=\"" + Coord(top + 12 + 16 * 14.0) + "\">… " +
             std::to_string(figure.series.size() - 14) + " more</text>";
    }
  }
  return svg + "</svg>";
}

std::string StudyHtml(const StudyReport& report, const std::string& title, const std::string& subtitle) {
  std::string html =
      "<!DOCTYPE html>\n<html lang=\"en\"><head><meta charset=\"utf-8\"><title>" + EscapeHtml(title) +
      "</title>\n<style>\n"
      "body{font-family:sans-serif;margin:2em;color:#222;max-width:1320px}h1{font-size:1.5em}h2{font-size:1.2em;"
      "border-bottom:1px solid #ccc;margin-top:2em}table{border-collapse:collapse;font-size:0.8em;margin:0.5em 0}"
      "th,td{border:1px solid #ccc;padding:2px 6px;text-align:right}th{background:#f0f0f0}td.t{text-align:left}"
      ".note{color:#555;font-size:0.85em}.fig{display:inline-block;margin:0.5em}svg{font-size:11px}"
      "svg .ft{font-weight:bold;font-size:12px}.sig{font-weight:bold}\n</style></head><body>\n";
  html += "<h1>" + EscapeHtml(title) + "</h1>\n<p class=\"note\">" + EscapeHtml(subtitle) + "</p>\n";
  html += "<p>" + std::to_string(report.summary.value("trials", 0)) + " trials, " +
          std::to_string(report.summary.value("athletes", 0)) + " athletes.</p>\n<ul>";
  for (const auto& t : report.tables)
    html += "<li><a href=\"#" + EscapeHtml(t.name) + "\">" + EscapeHtml(t.title) + "</a> (" + EscapeHtml(t.name) + ".csv, " +
            std::to_string(t.rows.size()) + " rows)</li>";
  html += "<li><a href=\"#figures\">Figures</a></li></ul>\n";
  html += "<h2 id=\"figures\">Figures</h2>\n";
  for (const auto& f : report.figures) {
    html += "<div class=\"fig\">" + FigureSvg(f);
    if (!f.note.empty()) html += "<p class=\"note\">" + EscapeHtml(f.note) + "</p>";
    html += "</div>\n";
  }
  for (const auto& t : report.tables) {
    html += "<h2 id=\"" + EscapeHtml(t.name) + "\">" + EscapeHtml(t.title) + "</h2>\n<p class=\"note\">" + EscapeHtml(t.note) +
            " — " + EscapeHtml(t.name) + ".csv</p>\n";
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
          html += std::string(mark ? "<td class=\"t sig\">" : "<td class=\"t\">") + EscapeHtml(*text) + "</td>";
        } else {
          html += "<td>" + Num(std::get<double>(row[i])) + "</td>";
        }
      }
      html += "</tr>\n";
    }
    html += "</table>\n";
  }
  html += "</body></html>\n";
  return html;
}

}  // namespace skjump::study
