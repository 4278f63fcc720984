#include "flight/report_html.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <sstream>

#include "flight/stick_figure.h"

namespace skjump::flight {
namespace {

std::string Num(double v, int digits = 3) {
  char buffer[48];
  std::snprintf(buffer, sizeof buffer, "%.*f", digits, v);
  return buffer;
}

// The same look as the analyze report (analysis/report_html.cpp).
const char* kStyle =
    "<style>body{font-family:sans-serif;margin:1.5em;color:#222;max-width:1150px}h1{font-size:1.5em}"
    "h2{font-size:1.15em;margin-top:1.6em;border-bottom:1px solid #ccc}"
    "table{border-collapse:collapse;font-size:0.9em;margin:0.5em 0}td,th{padding:2px 8px;border-bottom:1px solid #eee;"
    "text-align:right}th{text-align:left;font-weight:600}td.l{text-align:left}svg{background:#fff;margin:0.5em 0}"
    ".note{color:#666;font-size:0.85em}</style>";

// Maps world coordinates into an SVG viewport (y up in the world, down in SVG).
struct Frame {
  double x0, x1, y0, y1;  // world ranges
  double width, height;   // px
  double margin = 40;
  double scale() const { return std::min((width - 2 * margin) / (x1 - x0), (height - 2 * margin) / (y1 - y0)); }
  double X(double x) const { return margin + (x - x0) * scale(); }
  double Y(double y) const { return height - margin - (y - y0) * scale(); }
};

void Line(std::ostringstream& out, const Frame& f, Point2 a, Point2 b, const char* style) {
  out << "<line x1='" << Num(f.X(a.x), 2) << "' y1='" << Num(f.Y(a.y), 2) << "' x2='" << Num(f.X(b.x), 2) << "' y2='"
      << Num(f.Y(b.y), 2) << "' style='" << style << "'/>";
}

void Polyline(std::ostringstream& out, const Frame& f, const std::vector<Point2>& points, const char* style) {
  out << "<polyline fill='none' style='" << style << "' points='";
  for (const auto& p : points) out << Num(f.X(p.x), 2) << "," << Num(f.Y(p.y), 2) << " ";
  out << "'/>";
}

void Text(std::ostringstream& out, double x, double y, const std::string& text, const char* extra = "") {
  out << "<text x='" << Num(x, 1) << "' y='" << Num(y, 1) << "' font-size='11' " << extra << ">" << EscapeHtml(text)
      << "</text>";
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

void Table(std::ostringstream& out, const std::vector<std::vector<std::string>>& rows) {
  if (rows.empty()) return;
  out << "<table>";
  for (size_t r = 0; r < rows.size(); ++r) {
    out << "<tr>";
    for (size_t c = 0; c < rows[r].size(); ++c) {
      const char* tag = r == 0 ? "th" : "td";
      out << "<" << tag << (c == 0 && r > 0 ? " class='l'" : "") << ">" << EscapeHtml(rows[r][c]) << "</" << tag << ">";
    }
    out << "</tr>";
  }
  out << "</table>";
}

}  // namespace

std::string SimulationReportHtml(const SimulationReport& report) {
  std::ostringstream out;
  out << "<!DOCTYPE html><html><head><meta charset='utf-8'><title>" << EscapeHtml(report.title) << "</title>" << kStyle
      << "</head><body><h1>" << EscapeHtml(report.title) << "</h1>";
  out << "<table>";
  for (const auto& [label, value] : report.summary)
    out << "<tr><td class='l'>" << EscapeHtml(label) << "</td><td class='l'>" << EscapeHtml(value) << "</td></tr>";
  out << "</table>";
  Table(out, report.comparison);
  const Trajectory& tr = *report.trajectory;
  const HillProfile& hill = *report.hill;

  // 1. Stick pictures of the first second (Fig. 47).
  const double until = std::min(report.stick_until, tr.landing.t);
  const TrajectoryPoint first = tr.points.front(), last = PointAt(tr, until);
  Frame f{first.CGx - 2.0, last.CGx + 2.5, last.CGy - 2.0, first.CGy + 1.5, 1100, 360};
  out << "<h2>Stick pictures every " << Num(report.stick_interval, 2) << " s (CoG path dotted)</h2>";
  out << "<svg width='" << f.width << "' height='" << f.height << "' xmlns='http://www.w3.org/2000/svg'>";
  {
    std::vector<Point2> profile;
    for (double x = std::max(hill.x_min(), f.x0); x <= std::min(hill.x_max(), f.x1); x += 0.25)
      profile.push_back({x, hill.HeightAt(x)});
    if (profile.size() > 1) Polyline(out, f, profile, "stroke:#7a5;stroke-width:2");
    Line(out, f, {f.x0, 0}, {0, 0}, "stroke:#7a5;stroke-width:2");  // the take-off table's edge level
    std::vector<Point2> path;
    for (const auto& p : tr.points)
      if (p.t <= until + 1e-9) path.push_back({p.CGx, p.CGy});
    Polyline(out, f, path, "stroke:#888;stroke-dasharray:3,3");
    const int pictures = static_cast<int>(std::floor(until / report.stick_interval + 1e-9));
    for (int n = 0; n <= pictures; ++n) {
      const double t = n * report.stick_interval;
      const TrajectoryPoint p = PointAt(tr, t);
      if (report.posture) {
        const StickFigure s = MakeStickFigure(report.posture->At(t), p.beta, {p.CGx, p.CGy});
        Line(out, f, s.ski_tail, s.ski_tip, "stroke:#235;stroke-width:2");
        Line(out, f, s.ankle, s.hip, "stroke:#c33;stroke-width:2");
        Line(out, f, s.hip, s.shoulder, "stroke:#333;stroke-width:2.5");
        Line(out, f, s.shoulder, s.head, "stroke:#333;stroke-width:3");
        Line(out, f, s.shoulder, s.hand, "stroke:#36c;stroke-width:1.5");
      }
      out << "<circle cx='" << Num(f.X(p.CGx), 2) << "' cy='" << Num(f.Y(p.CGy), 2) << "' r='3' fill='#000'/>";
      Text(out, f.X(p.CGx) - 10, f.height - 8, Num(t, 1) + " s");
    }
  }
  out << "</svg>";

  // 2. The whole flight to the landing.
  Frame g{std::min(-5.0, hill.x_min()), std::max(tr.landing.x + 10.0, 20.0), std::min(tr.landing.y, hill.HeightAt(std::min(hill.x_max(), tr.landing.x + 10.0))) - 5.0, 5.0, 1100, 520};
  out << "<h2>Flight path and landing-hill profile</h2><svg width='" << g.width << "' height='" << g.height
      << "' xmlns='http://www.w3.org/2000/svg'>";
  {
    std::vector<Point2> profile;
    for (double x = hill.x_min(); x <= std::min(hill.x_max(), g.x1); x += 0.5) profile.push_back({x, hill.HeightAt(x)});
    Polyline(out, g, profile, "stroke:#7a5;stroke-width:2");
    std::vector<Point2> path;
    for (const auto& p : tr.points) path.push_back({p.CGx, p.CGy});
    Polyline(out, g, path, "stroke:#c33;stroke-width:1.5");
    out << "<circle cx='" << Num(g.X(tr.landing.x), 2) << "' cy='" << Num(g.Y(tr.landing.y), 2)
        << "' r='4' fill='none' stroke='#000'/>";
    Text(out, g.X(tr.landing.x) + 8, g.Y(tr.landing.y) - 6,
         "landing: " + Num(tr.landing.distance, 2) + " m along the profile (" + Num(tr.landing.distance_rounded, 1) + " m)");
    for (int x = 0; x <= g.x1; x += 20) Text(out, g.X(x) - 6, g.height - 8, std::to_string(x) + " m");
  }
  out << "</svg>";
  if (!report.notes.empty()) {
    out << "<ul class='note'>";
    for (const auto& note : report.notes) out << "<li>" << EscapeHtml(note) << "</li>";
    out << "</ul>";
  }
  out << "</body></html>\n";
  return out.str();
}

std::string FitResidualsHtml(const std::string& title, const WindTunnelTable& table, const AeroFitResult& fit) {
  std::ostringstream out;
  out << "<!DOCTYPE html><html><head><meta charset='utf-8'><title>" << EscapeHtml(title) << "</title>" << kStyle
      << "</head><body><h1>" << EscapeHtml(title) << "</h1>";
  std::vector<std::vector<std::string>> rows{{"output", "n", "terms", "R^2", "standard error", "RMSE", "max |residual|", "slope"}};
  for (const auto& s : fit.stats)
    rows.push_back({s.output, std::to_string(s.n), std::to_string(s.p), Num(s.R2, 5), Num(s.standard_error, 5),
                    Num(s.rmse, 5), Num(s.max_abs_residual, 5), Num(s.slope, 4)});
  Table(out, rows);
  for (size_t o = 0; o < fit.stats.size(); ++o) {
    std::vector<double> measured, fitted;
    for (size_t r = 0; r < table.rows.size(); ++r) {
      const auto& row = table.rows[r];
      measured.push_back(o == 0 ? row.S_L : o == 1 ? row.S_D : row.Q_M);
      fitted.push_back(o == 0 ? fit.fitted[r].S_L : o == 1 ? fit.fitted[r].S_D : fit.fitted[r].Q_M);
    }
    const double lo = std::min(*std::min_element(measured.begin(), measured.end()), *std::min_element(fitted.begin(), fitted.end()));
    const double hi = std::max(*std::max_element(measured.begin(), measured.end()), *std::max_element(fitted.begin(), fitted.end()));
    double worst = 1e-12;
    for (size_t r = 0; r < measured.size(); ++r) worst = std::max(worst, std::abs(measured[r] - fitted[r]));
    const std::string unit = o == 2 ? "m^3" : "m^2";
    out << "<h2>" << EscapeHtml(fit.stats[o].output) << "</h2>";
    // Residual against fitted value; measured against fitted value (with the 1:1 line).
    for (int plot = 0; plot < 2; ++plot) {
      const double W = 520, H = 360, M = 50;
      const double ylo = plot == 0 ? -worst : lo, yhi = plot == 0 ? worst : hi;
      auto X = [&](double v) { return M + (v - lo) / (hi - lo + 1e-300) * (W - 2 * M); };
      auto Y = [&](double v) { return H - M - (v - ylo) / (yhi - ylo + 1e-300) * (H - 2 * M); };
      out << "<svg width='" << W << "' height='" << H << "' xmlns='http://www.w3.org/2000/svg'>";
      if (plot == 0)
        out << "<line x1='" << M << "' y1='" << Num(Y(0), 1) << "' x2='" << W - M << "' y2='" << Num(Y(0), 1) << "' stroke='#888'/>";
      else
        out << "<line x1='" << Num(X(lo), 1) << "' y1='" << Num(Y(lo), 1) << "' x2='" << Num(X(hi), 1) << "' y2='"
            << Num(Y(hi), 1) << "' stroke='#888'/>";
      for (size_t r = 0; r < measured.size(); ++r) {
        const double y = plot == 0 ? measured[r] - fitted[r] : measured[r];
        const bool interpolated = table.rows[r].origin != "measured";
        out << "<circle cx='" << Num(X(fitted[r]), 1) << "' cy='" << Num(Y(y), 1) << "' r='1.6' fill='"
            << (interpolated ? "#e90" : "#25a") << "' fill-opacity='0.6'/>";
      }
      Text(out, M, H - 12, "fitted " + fit.stats[o].output + " (" + unit + "), " + Num(lo, 3) + " .. " + Num(hi, 3));
      Text(out, 4, 14, (plot == 0 ? "residual (" + unit + "), +/- " + Num(worst, 4) : "measured (" + unit + ")"));
      out << "</svg>";
    }
  }
  out << "<p class='note'>Blue: measured postures; orange: interpolated postures.</p></body></html>\n";
  return out.str();
}

}  // namespace skjump::flight
