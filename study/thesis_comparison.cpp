#include "study/thesis_comparison.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <map>
#include <regex>

#include <boost/math/distributions/students_t.hpp>

#include "core/csv.h"
#include "core/error.h"
#include "study/statistics.h"

namespace skjump::study {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

// experiment3_chapter4.per_metre_0_5m keys -> quantity names (docs/kinematic_quantities.md).
const std::map<std::string, std::string> kReferenceKeys = {
    {"hip_angle_eps_deg", "epsilon"}, {"leg_ski_angle_theta_deg", "theta"}, {"attack_angle_alpha_deg", "alpha"},
    {"ski_angle_gamma_deg", "gamma"}, {"leg_angle_tau_deg", "tau"}, {"leg_angular_velocity_tau_dot_deg_s", "tau_dot"},
    {"trunk_angle_kappa_deg", "kappa"}, {"trunk_angular_velocity_kappa_dot_deg_s", "kappa_dot"}, {"Vx_m_s", "Vx"},
    {"Vy_m_s", "Vy"}, {"delta_Vy_m_s", "dVy"}, {"beta_deg", "beta"}, {"DCGy_m", "DCGy"}};

ThesisValue Value(const Json& v, const std::string& quantity, int distance, const std::string& group) {
  ThesisValue out{quantity, distance, group, v.at("value").get<double>(), std::nullopt, v.value("source", "")};
  if (v.contains("sd") && v["sd"].is_number()) out.sd = v["sd"].get<double>();
  return out;
}

// The study's two-group t-test from its printed means and SDs (pooled variance, n per group).
double PrintedTTestP(double m1, double s1, double m2, double s2, int n) {
  const double pooled = std::sqrt((s1 * s1 + s2 * s2) / 2);
  if (!(pooled > 0)) return kNaN;
  const double t = (m1 - m2) / (pooled * std::sqrt(2.0 / n));
  const boost::math::students_t dist(2.0 * n - 2);
  return 2 * boost::math::cdf(boost::math::complement(dist, std::abs(t)));
}

const Table* FindTable(const StudyReport& report, const std::string& name) {
  for (const auto& t : report.tables)
    if (t.name == name) return &t;
  return nullptr;
}

double Number(const std::vector<Cell>& row, const Table& t, const std::string& column) {
  const auto it = std::find(t.header.begin(), t.header.end(), column);
  if (it == t.header.end()) return kNaN;
  const auto* v = std::get_if<double>(&row[static_cast<size_t>(it - t.header.begin())]);
  return v ? *v : kNaN;
}

std::string Text(const std::vector<Cell>& row, const Table& t, const std::string& column) {
  const auto it = std::find(t.header.begin(), t.header.end(), column);
  if (it == t.header.end()) return "";
  const auto* v = std::get_if<std::string>(&row[static_cast<size_t>(it - t.header.begin())]);
  return v ? *v : "";
}

// Our value of a printed one: {n, mean, sd, mark} from split_comparison (all12: the groups pooled).
struct Ours {
  double n = kNaN, mean = kNaN, sd = kNaN;
  std::string mark;
};
Ours OurValue(const Table& split, const ThesisValue& v) {
  for (const auto& row : split.rows) {
    if (Text(row, split, "quantity") != v.quantity || Number(row, split, "distance") != v.distance) continue;
    const double na = Number(row, split, "n_a"), ma = Number(row, split, "mean_a"), sa = Number(row, split, "sd_a");
    const double nb = Number(row, split, "n_b"), mb = Number(row, split, "mean_b"), sb = Number(row, split, "sd_b");
    if (v.group == "Hip_Large") return {na, ma, sa, Text(row, split, "mark")};
    if (v.group == "Hip_Small") return {nb, mb, sb, Text(row, split, "mark")};
    const double n = na + nb, m = (na * ma + nb * mb) / n;
    const double ss = (na - 1) * sa * sa + (nb - 1) * sb * sb + na * (ma - m) * (ma - m) + nb * (mb - m) * (mb - m);
    return {n, m, std::sqrt(ss / (n - 1)), ""};
  }
  return {};
}

std::string Agrees(double ours, double thesis, std::optional<double> tolerance) {
  if (!std::isfinite(ours) || !tolerance) return "";
  return std::abs(ours - thesis) <= *tolerance ? "yes" : "no";
}

// The split-group figures (Figs. 18-24) get the study's means +-SD as points beside our curves,
// and the marks of its t-test in the note.
void AddThesisSeries(StudyReport& report, const ThesisChapter4& thesis) {
  for (Figure& figure : report.figures) {
    if (figure.key.rfind("split:", 0) != 0) continue;
    const std::string q = figure.key.substr(6);
    std::string marks;
    for (const char* group : {"Hip_Large", "Hip_Small", "all12"}) {
      Series s;
      s.name = std::string("thesis ") + (std::string(group) == "all12" ? "all 12" : group);
      for (const ThesisValue& v : thesis.values) {
        if (v.quantity != q || v.group != group) continue;
        s.x.push_back(v.distance), s.y.push_back(v.mean), s.error.push_back(v.sd.value_or(0));
        if (std::string(group) != "Hip_Large" || !v.sd) continue;
        for (const ThesisValue& o : thesis.values)
          if (o.quantity == q && o.distance == v.distance && o.group == "Hip_Small" && o.sd)
            marks += (marks.empty() ? "" : ", ") + std::to_string(v.distance) + " m " +
                     SignificanceMark(PrintedTTestP(v.mean, *v.sd, o.mean, *o.sd, thesis.n_per_group));
      }
      if (!s.x.empty()) figure.series.push_back(std::move(s));
    }
    figure.note += "; points: the study's values +-SD (data/thesis_reference.json)";
    if (!marks.empty()) figure.note += "; the study's Hip_Large vs Hip_Small t-test (from its means and SDs): " + marks;
  }
}

}  // namespace

ThesisChapter4 ParseThesisChapter4(const Json& reference, const std::string& file) {
  ThesisChapter4 out;
  try {
    const Json& ch4 = reference.at("experiment3_chapter4");
    out.n_per_group = ch4.at("groups").at("n_per_group").at("value").get<int>();
    const std::regex key(R"(^(\d)m(_all12|_both)?$)");
    for (const auto& [name, quantity] : kReferenceKeys) {
      for (const auto& [sub, v] : ch4.at("per_metre_0_5m").at(name).items()) {
        std::smatch m;
        if (!std::regex_match(sub, m, key) || !v.is_object()) continue;
        const int d = std::stoi(m[1]);
        if (v.contains("value")) {
          out.values.push_back(Value(v, quantity, d, "all12"));
        } else {
          for (const char* group : {"Hip_Large", "Hip_Small"})
            if (v.contains(group)) out.values.push_back(Value(v[group], quantity, d, group));
          if (v.contains("all12")) out.values.push_back(Value(v["all12"], quantity, d, "all12"));
        }
      }
    }
    const Json& c = ch4.at("correlations");
    out.fig20.push_back({"delta_tau", c.at("eps0m_vs_delta_tau").at("value").get<double>(),
                         c["eps0m_vs_delta_tau"].value("unit", ""), c.at("delta_tau_per_10deg_eps0m").at("value").get<double>(),
                         c["eps0m_vs_delta_tau"].value("source", "")});
    out.fig20.push_back({"delta_kappa", c.at("eps0m_vs_delta_kappa").at("value").get<double>(),
                         c["eps0m_vs_delta_kappa"].value("unit", ""),
                         c.at("delta_kappa_per_10deg_eps0m").at("value").get<double>(), c["eps0m_vs_delta_kappa"].value("source", "")});
    for (ThesisFig20& f : out.fig20)  // "r (p=0.0001, n=12)" -> "p=0.0001, n=12"
      if (f.p.rfind("r (", 0) == 0 && f.p.back() == ')') f.p = f.p.substr(3, f.p.size() - 4);
  } catch (const Json::exception& e) {
    throw InputError(file, "experiment3_chapter4", std::string("is not the reference layout: ") + e.what(),
                     "use the project's data/thesis_reference.json");
  }
  return out;
}

void AddThesisComparison(StudyReport& report, const ThesisChapter4& thesis) {
  const Table* split = FindTable(report, "split_comparison");
  const Table* regressions = FindTable(report, "regressions");
  const bool hip_split = report.summary.value("split_by", "") == "epsilon_0m";
  Table table;
  table.name = "thesis_comparison";
  table.title = "The study's values (thesis chapter 4, Figs. 18-24 and 20) beside ours";
  table.note = "thesis values from data/thesis_reference.json (experiment3_chapter4); thesis_mark: Student's t-test of "
               "the printed means and SDs, n = " + std::to_string(thesis.n_per_group) + " + " +
               std::to_string(thesis.n_per_group) + "; ours: the median split's athlete means (all12: both groups); "
               "agrees: ours within the study's SD (r: within 0.1; slope per 10 deg: within 30 %)";
  table.header = {"quantity", "distance", "group", "thesis_mean", "thesis_sd", "thesis_mark", "source",
                  "our_n", "our_mean", "our_sd", "our_mark", "difference", "agrees"};
  for (const ThesisValue& v : thesis.values) {
    std::string mark;
    if (v.group != "all12") {
      const auto other = std::find_if(thesis.values.begin(), thesis.values.end(), [&](const ThesisValue& o) {
        return o.quantity == v.quantity && o.distance == v.distance && o.group != v.group && o.group != "all12";
      });
      if (other != thesis.values.end() && v.sd && other->sd)
        mark = SignificanceMark(PrintedTTestP(v.mean, *v.sd, other->mean, *other->sd, thesis.n_per_group));
    }
    const Ours ours = split && hip_split ? OurValue(*split, v) : Ours{};
    table.rows.push_back({v.quantity, static_cast<double>(v.distance), v.group, v.mean, v.sd.value_or(kNaN), mark, v.source,
                          ours.n, ours.mean, ours.sd, ours.mark, ours.mean - v.mean, Agrees(ours.mean, v.mean, v.sd)});
  }
  for (const ThesisFig20& f : thesis.fig20) {
    double r = kNaN, p = kNaN, slope = kNaN, n = kNaN;
    if (regressions)
      for (const auto& row : regressions->rows)
        if (Text(row, *regressions, "x") == "epsilon_0m" && Text(row, *regressions, "y") == f.y &&
            Text(row, *regressions, "unit") == "athletes")
          r = Number(row, *regressions, "r"), p = Number(row, *regressions, "p"), slope = Number(row, *regressions, "slope"),
          n = Number(row, *regressions, "n");
    table.rows.push_back({"r(epsilon_0m, " + f.y + ")", kNaN, std::string("all12"), f.r, kNaN, f.p, f.source, n, r, kNaN,
                          SignificanceMark(p), r - f.r, Agrees(r, f.r, 0.1)});
    table.rows.push_back({f.y + " per 10 deg of epsilon_0m", kNaN, std::string("all12"), f.slope_per_10deg, kNaN,
                          std::string(""), f.source, n, 10 * slope, kNaN, std::string(""), 10 * slope - f.slope_per_10deg,
                          Agrees(10 * slope, f.slope_per_10deg, 0.3 * std::abs(f.slope_per_10deg))});
    // Fig. 20's panel: the study's r beside ours.
    for (Figure& figure : report.figures)
      if (figure.key == "regression:epsilon_0m:" + f.y) {
        figure.title = std::string(f.y == "delta_tau" ? "Fig. 20a: " : "Fig. 20b: ") + figure.title;
        figure.note += "; thesis r = " + FormatNumber(f.r) + " (" + f.p + "), about " + FormatNumber(f.slope_per_10deg) +
                       " deg per 10 deg of epsilon_0m (" + f.source + "; data/thesis_reference.json)";
      }
  }
  if (hip_split) AddThesisSeries(report, thesis);
  report.tables.push_back(std::move(table));
}

}  // namespace skjump::study
