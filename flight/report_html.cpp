#include "flight/report_html.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "core/report_page.h"
#include "flight/stick_figure.h"

namespace skjump::flight {
namespace {

std::string Num(double v, int digits = 3) {
  char buffer[48];
  std::snprintf(buffer, sizeof buffer, "%.*f", digits, v);
  return buffer;
}

// Interpolated CoG and velocity angle at time t from the step rows.
TrajectoryPoint PointAt(const Trajectory& tr, double t) {
  const auto& p = tr.points;
  if (t <= p.front().t) return p.front();
  for (size_t i = 1; i < p.size(); ++i)
    if (p[i].t >= t) {
      const double w = (t - p[i - 1].t) / (p[i].t - p[i - 1].t);
      TrajectoryPoint q = p[i - 1];
      q.t = t;
      q.CGx += w * (p[i].CGx - p[i - 1].CGx);
      q.CGy += w * (p[i].CGy - p[i - 1].CGy);
      q.beta += w * (p[i].beta - p[i - 1].beta);
      return q;
    }
  return p.back();
}

std::string Table(const std::vector<std::vector<std::string>>& rows) {
  if (rows.empty()) return "";
  std::string out = "<table>";
  for (size_t r = 0; r < rows.size(); ++r) {
    out += "<tr>";
    for (size_t c = 0; c < rows[r].size(); ++c) {
      const std::string tag = r == 0 ? "th" : "td";
      out += "<" + tag + (c == 0 && r > 0 ? " class=\"l\"" : "") + ">" + EscapeHtml(rows[r][c]) + "</" + tag + ">";
    }
    out += "</tr>";
  }
  return out + "</table>\n";
}

// The picture times: 0, interval, ... up to min(until, landing).
std::vector<double> PictureTimes(const SimulationReport& report) {
  const double until = std::min(report.stick_until, report.trajectory->landing.t);
  const int pictures = static_cast<int>(std::floor(until / report.stick_interval + 1e-9));
  std::vector<double> times;
  for (int n = 0; n <= pictures; ++n) times.push_back(std::round(n * report.stick_interval * 1e9) / 1e9);
  return times;
}

// Quantitative x/y encodings on fixed domains (no "nice" rounding, no zero), for equal scales.
Json Axis(const std::string& field, const std::string& title, double lo, double hi) {
  return {{"field", field}, {"type", "quantitative"}, {"title", title},
          {"scale", {{"domain", {lo, hi}}, {"nice", false}, {"zero", false}}}};
}

// A layered chart whose x and y scales have the same metres per pixel: the plot area's sides are
// in the ratio of the domains' spans, so the stick figures and the hill are not distorted.
Json EqualScaleChart(const std::string& title, double x0, double x1, double y0, double y1, double width, Json layers) {
  const double height = std::round(width * (y1 - y0) / (x1 - x0));
  return {{"$schema", kVegaLiteSchema}, {"title", title}, {"width", width}, {"height", height}, {"layer", std::move(layers)},
          {"resolve", {{"scale", {{"color", "independent"}}}}}};
}

Json LineLayer(const std::string& data, const Json& x, const Json& y, const Json& mark) {
  return {{"data", {{"name", data}}}, {"mark", mark}, {"encoding", {{"x", x}, {"y", y}, {"order", {{"field", "x"}}}}}};
}

}  // namespace

Json StickPictureRows(const SimulationReport& report) {
  Json rows = Json::array();
  if (!report.posture) return rows;
  for (const double t : PictureTimes(report)) {
    const TrajectoryPoint p = PointAt(*report.trajectory, t);
    const StickFigure s = MakeStickFigure(report.posture->At(t), p.beta, {p.CGx, p.CGy});
    const std::pair<const char*, std::pair<Point2, Point2>> segments[] = {{"skis", {s.ski_tail, s.ski_tip}},
                                                                          {"leg", {s.ankle, s.hip}},
                                                                          {"trunk", {s.hip, s.shoulder}},
                                                                          {"head", {s.shoulder, s.head}},
                                                                          {"arms", {s.shoulder, s.hand}}};
    for (const auto& [name, ends] : segments)
      rows.push_back({{"t", t}, {"segment", name}, {"x", ends.first.x}, {"y", ends.first.y}, {"x2", ends.second.x}, {"y2", ends.second.y}});
  }
  return rows;
}

std::string SimulationReportHtml(const SimulationReport& report) {
  const Trajectory& tr = *report.trajectory;
  const HillProfile& hill = *report.hill;
  ReportPage page(report.title);

  std::string html = "<table>";
  for (const auto& [label, value] : report.summary)
    html += "<tr><td class=\"l\">" + EscapeHtml(label) + "</td><td class=\"l\">" + EscapeHtml(value) + "</td></tr>";
  html += "</table>\n" + Table(report.comparison);
  page.AddHtml(html);

  // Data: the hill (the take-off table's level before the edge, then the landing hill), the CoG
  // path, the CoG and the figure at each picture time, the landing.
  const double path_x1 = std::max(tr.landing.x + 10.0, 20.0);
  Json hill_rows = Json::array();
  for (double x = std::min(-5.0, hill.x_min()); x < 0.0; x += 0.5) hill_rows.push_back({{"part", "take-off table"}, {"x", x}, {"y", 0.0}});
  hill_rows.push_back({{"part", "take-off table"}, {"x", 0.0}, {"y", 0.0}});
  const double hill_x1 = std::min(hill.x_max(), path_x1);
  for (double x = hill.x_min(); x <= hill_x1 + 1e-9; x += 0.25)
    hill_rows.push_back({{"part", "landing hill"}, {"x", x}, {"y", hill.HeightAt(std::min(x, hill_x1))}});
  Json path = Json::array();
  for (const auto& p : tr.points) path.push_back({{"t", p.t}, {"x", p.CGx}, {"y", p.CGy}});
  path.push_back({{"t", tr.landing.t}, {"x", tr.landing.x}, {"y", tr.landing.y}});
  const std::vector<double> times = PictureTimes(report);
  const double until = times.back();
  Json early_path = Json::array(), marks = Json::array();
  for (const auto& p : tr.points)
    if (p.t <= until + 1e-9) early_path.push_back({{"t", p.t}, {"x", p.CGx}, {"y", p.CGy}});
  for (const double t : times) {
    const TrajectoryPoint p = PointAt(tr, t);
    marks.push_back({{"t", t}, {"x", p.CGx}, {"y", p.CGy}, {"label", Num(t, 1) + " s"}});
  }
  page.AddDataset("hill", hill_rows);
  page.AddDataset("path", path);
  page.AddDataset("early_path", early_path);
  page.AddDataset("cog_marks", marks);
  page.AddDataset("sticks", StickPictureRows(report));
  page.AddDataset("landing", Json::array({{{"x", tr.landing.x}, {"y", tr.landing.y},
                                           {"label", "landing: " + Num(tr.landing.distance, 2) + " m along the profile (" +
                                                         Num(tr.landing.distance_rounded, 1) + " m)"}}}));

  // 1. Stick pictures of the first second (Fig. 47), equal scales.
  const TrajectoryPoint first = tr.points.front(), last = PointAt(tr, until);
  const double x0 = std::floor(first.CGx - 2.0), x1 = std::ceil(last.CGx + 2.5);
  const double y0 = std::floor(last.CGy - 2.0), y1 = std::ceil(first.CGy + 1.5);
  const Json hill_mark = {{"type", "line"}, {"color", "#7a5"}, {"strokeWidth", 2}, {"clip", true}};
  Json hill_layer = LineLayer("hill", Axis("x", "X (m)", x0, x1), Axis("y", "Y (m)", y0, y1), hill_mark);
  hill_layer["encoding"]["detail"] = {{"field", "part"}};
  Json stick_layers = Json::array();
  stick_layers.push_back(hill_layer);
  stick_layers.push_back(LineLayer("early_path", {{"field", "x"}, {"type", "quantitative"}}, {{"field", "y"}, {"type", "quantitative"}},
                                   {{"type", "line"}, {"color", "#888"}, {"strokeDash", {3, 3}}}));
  stick_layers.push_back(
      {{"data", {{"name", "sticks"}}},
       {"mark", {{"type", "rule"}, {"strokeWidth", 2}, {"strokeCap", "round"}}},
       {"encoding",
        {{"x", {{"field", "x"}, {"type", "quantitative"}}},
         {"y", {{"field", "y"}, {"type", "quantitative"}}},
         {"x2", {{"field", "x2"}}},
         {"y2", {{"field", "y2"}}},
         {"color", {{"field", "segment"}, {"type", "nominal"}, {"title", "segment"},
                    {"scale", {{"domain", {"skis", "leg", "trunk", "head", "arms"}}, {"range", {"#235", "#c33", "#333", "#777", "#36c"}}}}}},
         {"detail", {{"field", "t"}}},
         {"tooltip", Json::array({{{"field", "t"}, {"title", "t (s)"}}, {{"field", "segment"}}})}}}});
  stick_layers.push_back({{"data", {{"name", "cog_marks"}}},
                          {"mark", {{"type", "point"}, {"filled", true}, {"color", "#000"}, {"size", 20}}},
                          {"encoding", {{"x", {{"field", "x"}, {"type", "quantitative"}}}, {"y", {{"field", "y"}, {"type", "quantitative"}}}}}});
  stick_layers.push_back({{"data", {{"name", "cog_marks"}}},
                          {"mark", {{"type", "text"}, {"fontSize", 10}, {"dy", -4}, {"baseline", "bottom"}}},
                          {"encoding", {{"x", {{"field", "x"}, {"type", "quantitative"}}}, {"y", {{"datum", y0}, {"type", "quantitative"}}},
                                        {"text", {{"field", "label"}}}}}});
  page.AddHtml("<h2>Stick pictures every " + Num(report.stick_interval, 2) +
               " s (Fig. 47; CoG dotted, the dots are the CoG at the picture times)</h2>\n");
  page.AddChart("flight-sticks", EqualScaleChart("Stick pictures of the simulated flight, 0 to " + Num(until, 1) + " s", x0, x1, y0,
                                                 y1, 780, stick_layers));

  // 2. The whole flight to the landing over the hill profile, equal scales.
  const double gx0 = std::min(-5.0, hill.x_min()), gx1 = std::ceil(path_x1);
  const double gy0 = std::floor(std::min(tr.landing.y, hill.HeightAt(hill_x1)) - 5.0), gy1 = 5.0;
  Json path_layers = Json::array();
  Json full_hill = LineLayer("hill", Axis("x", "X (m)", gx0, gx1), Axis("y", "Y (m)", gy0, gy1), hill_mark);
  full_hill["encoding"]["detail"] = {{"field", "part"}};
  path_layers.push_back(full_hill);
  path_layers.push_back(LineLayer("path", {{"field", "x"}, {"type", "quantitative"}}, {{"field", "y"}, {"type", "quantitative"}},
                                  {{"type", "line"}, {"color", "#c33"}, {"strokeWidth", 1.5}}));
  path_layers.push_back({{"data", {{"name", "landing"}}},
                         {"mark", {{"type", "point"}, {"shape", "circle"}, {"size", 80}, {"color", "#000"}, {"filled", false}}},
                         {"encoding", {{"x", {{"field", "x"}, {"type", "quantitative"}}}, {"y", {{"field", "y"}, {"type", "quantitative"}}}}}});
  path_layers.push_back({{"data", {{"name", "landing"}}},
                         {"mark", {{"type", "text"}, {"align", "right"}, {"dx", -10}, {"dy", 4}, {"fontSize", 11}}},
                         {"encoding", {{"x", {{"field", "x"}, {"type", "quantitative"}}}, {"y", {{"field", "y"}, {"type", "quantitative"}}},
                                       {"text", {{"field", "label"}}}}}});
  page.AddHtml("<h2>Flight path and landing-hill profile (" + EscapeHtml(hill.name()) + ")</h2>\n");
  page.AddChart("flight-path", EqualScaleChart("CoG path to the landing", gx0, gx1, gy0, gy1, 780, path_layers));
  if (!report.notes.empty()) {
    std::string notes = "<ul class=\"note\">";
    for (const auto& note : report.notes) notes += "<li>" + EscapeHtml(note) + "</li>";
    page.AddHtml(notes + "</ul>\n");
  }
  return page.Render();
}

std::string FitResidualsHtml(const std::string& title, const WindTunnelTable& table, const AeroFitResult& fit) {
  ReportPage page(title);
  std::vector<std::vector<std::string>> rows{{"output", "n", "terms", "R^2", "standard error", "RMSE", "max |residual|", "slope"}};
  for (const auto& s : fit.stats)
    rows.push_back({s.output, std::to_string(s.n), std::to_string(s.p), Num(s.R2, 5), Num(s.standard_error, 5),
                    Num(s.rmse, 5), Num(s.max_abs_residual, 5), Num(s.slope, 4)});
  page.AddHtml(Table(rows));
  const Json origin_color = {{"field", "origin"}, {"type", "nominal"}, {"title", "posture"},
                             {"scale", {{"domain", {"measured", "interpolated"}}, {"range", {"#25a", "#e90"}}}}};
  for (size_t o = 0; o < fit.stats.size(); ++o) {
    const std::string output = fit.stats[o].output, unit = o == 2 ? "m^3" : "m^2", name = "fit" + std::to_string(o);
    Json data = Json::array();
    double lo = INFINITY, hi = -INFINITY;
    for (size_t r = 0; r < table.rows.size(); ++r) {
      const auto& row = table.rows[r];
      const double measured = o == 0 ? row.S_L : o == 1 ? row.S_D : row.Q_M;
      const double fitted = o == 0 ? fit.fitted[r].S_L : o == 1 ? fit.fitted[r].S_D : fit.fitted[r].Q_M;
      if (!std::isfinite(measured) || !std::isfinite(fitted)) continue;
      lo = std::min({lo, measured, fitted});
      hi = std::max({hi, measured, fitted});
      data.push_back({{"fitted", fitted}, {"measured", measured}, {"residual", measured - fitted},
                      {"origin", row.origin == "measured" ? "measured" : "interpolated"}});
    }
    if (data.empty()) continue;
    page.AddDataset(name, data);
    page.AddDataset(name + "_diagonal", Json::array({{{"lo", lo}, {"hi", hi}}}));
    const Json fitted_x = {{"field", "fitted"}, {"type", "quantitative"}, {"title", "fitted " + output + " (" + unit + ")"},
                           {"scale", {{"domain", {lo, hi}}, {"nice", false}, {"zero", false}}}};
    const Json points = {{"type", "point"}, {"filled", true}, {"size", 8}, {"opacity", 0.6}};
    page.AddHtml("<h2>" + EscapeHtml(output) + "</h2>\n<div class=\"plots\">");
    page.AddChart(name + "-residual",
                  {{"$schema", kVegaLiteSchema}, {"title", "Residual against fitted " + output}, {"width", 320}, {"height", 260},
                   {"layer", Json::array({{{"data", {{"name", name}}}, {"mark", points},
                                           {"encoding", {{"x", fitted_x},
                                                         {"y", {{"field", "residual"}, {"type", "quantitative"}, {"title", "residual (" + unit + ")"}}},
                                                         {"color", origin_color}}}},
                                          {{"mark", {{"type", "rule"}, {"color", "#888"}}}, {"encoding", {{"y", {{"datum", 0}}}}}}})}});
    page.AddChart(name + "-measured",
                  {{"$schema", kVegaLiteSchema}, {"title", "Measured against fitted " + output + " (line: 1:1)"}, {"width", 260}, {"height", 260},
                   {"layer", Json::array({{{"data", {{"name", name}}}, {"mark", points},
                                           {"encoding", {{"x", fitted_x},
                                                         {"y", {{"field", "measured"}, {"type", "quantitative"}, {"title", "measured " + output + " (" + unit + ")"},
                                                                {"scale", {{"domain", {lo, hi}}, {"nice", false}, {"zero", false}}}}},
                                                         {"color", origin_color}}}},
                                          {{"data", {{"name", name + "_diagonal"}}}, {"mark", {{"type", "rule"}, {"color", "#888"}}},
                                           {"encoding", {{"x", {{"field", "lo"}, {"type", "quantitative"}}}, {"y", {{"field", "lo"}, {"type", "quantitative"}}},
                                                         {"x2", {{"field", "hi"}}}, {"y2", {{"field", "hi"}}}}}}})}});
    page.AddHtml("</div>\n");
  }
  page.AddHtml("<p class=\"note\">Blue: measured postures; orange: interpolated postures.</p>\n");
  return page.Render();
}

}  // namespace skjump::flight
