#include "study/study_data.h"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <limits>
#include <map>
#include <unordered_map>

#include "core/error.h"
#include "study/quantities.h"

namespace skjump::study {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

std::string PostureUnit(std::string_view q) {
  if (q == "CGx" || q == "CGy" || q == "DCGy") return "m";
  if (q == "Vx" || q == "Vy" || q == "V" || q == "dVx" || q == "dVy") return "m/s";
  if (q == "kappa_dot" || q == "tau_dot") return "deg/s";
  return "deg";
}

std::string ForceUnit(std::string_view q) {
  if (q == "F2_F1") return "1";
  if (q == "Vmax") return "m/s";
  if (q == "DCG_min" || q == "DCG_0m" || q == "Ts_s") return "m";
  if (q == "T1" || q == "Ts_t") return "s";
  if (q == "I_6_0") return "Ns/kg";
  return "N/kg";
}

struct Catalogue {
  std::vector<MetricInfo> metrics;
  std::unordered_map<std::string, size_t> index;  // plain and qualified names
  // where each stored column lands
  std::vector<std::pair<std::string, size_t>> trial_columns;  // SQL expression -> metric
  size_t by_distance_base = 0;  // metric index of quantity 0 at distance 0
  size_t by_distance_quantities = 0;
  std::vector<std::string> by_distance_names;

  void Add(const std::string& name, const std::string& group, const std::string& unit, const std::string& qualified = "") {
    index.emplace(name, metrics.size());
    index.emplace(group + "." + (qualified.empty() ? name : qualified), metrics.size());
    metrics.push_back({name, group, unit});
  }
};

const Catalogue& TheCatalogue() {
  static const Catalogue catalogue = [] {
    Catalogue c;
    auto column = [&](const std::string& sql) { c.trial_columns.emplace_back(sql, c.metrics.size() - 1); };
    c.Add("distance", "trial", "m");
    column("t.distance");
    c.Add("speed", "trial", "m/s");
    column("t.speed");
    c.Add("round", "trial", "1");
    column("t.round");
    c.Add("total_mass", "trial", "kg");
    column("COALESCE(t.total_mass, a.total_mass)");
    c.Add("height", "trial", "m");
    column("a.height");
    c.Add("body_mass", "trial", "kg");
    column("a.body_mass");
    for (auto q : kPostureQuantities) {
      c.Add(std::string(q), "takeoff", PostureUnit(q));
      column("p." + std::string(q));
    }
    c.Add("knee_0m", "photocell", "deg");
    column("p.knee_0m");
    c.Add("hip_0m", "photocell", "deg");
    column("p.hip_0m");
    c.Add("delta_kappa", "derived", "deg");
    column("p.delta_kappa");
    c.Add("delta_tau", "derived", "deg");
    column("p.delta_tau");
    for (auto q : kForceMetrics) {
      c.Add(std::string(q), "force", ForceUnit(q));
      column("f." + std::string(q));
    }
    c.Add("sync_offset_ms", "quality", "ms");
    column("s.offset_ms");
    c.Add("sync_offset_frames", "quality", "frames");
    column("s.offset_frames");
    c.Add("calib_rms_px", "quality", "px");
    column("c.rms_px");
    c.Add("calib_rms_mm", "quality", "mm");
    column("c.rms_mm");
    c.Add("calib_max_mm", "quality", "mm");
    column("c.max_mm");
    // by-distance block, distance-major
    for (auto q : kPostureQuantities) c.by_distance_names.emplace_back(q);
    for (auto q : kByDistanceExtras) c.by_distance_names.emplace_back(q);
    c.by_distance_quantities = c.by_distance_names.size();
    c.by_distance_base = c.metrics.size();
    for (int d = 0; d <= kMaxDistance; ++d)
      for (const auto& q : c.by_distance_names) {
        const std::string plain = q + "_" + std::to_string(d) + "m";
        const bool shadowed = c.index.count(plain) > 0;  // knee_0m, hip_0m: the photocell values
        const size_t at = c.metrics.size();
        c.metrics.push_back({shadowed ? "by_distance." + plain : plain, "by_distance", PostureUnit(q)});
        if (!shadowed) c.index.emplace(plain, at);
        c.index.emplace("by_distance." + plain, at);
      }
    return c;
  }();
  return catalogue;
}

}  // namespace

const std::vector<MetricInfo>& Metrics() { return TheCatalogue().metrics; }

size_t MetricIndex(const std::string& name) {
  const auto& c = TheCatalogue();
  const auto it = c.index.find(name);
  if (it != c.index.end()) return it->second;
  // suggestions: names sharing a prefix or differing in case
  std::string lower = name;
  std::transform(lower.begin(), lower.end(), lower.begin(), ::tolower);
  std::vector<std::string> close;
  for (const auto& m : c.metrics) {
    std::string l = m.name;
    std::transform(l.begin(), l.end(), l.begin(), ::tolower);
    if (l == lower || (lower.size() >= 3 && l.rfind(lower.substr(0, 3), 0) == 0)) close.push_back(m.name);
    if (close.size() >= 8) break;
  }
  std::string hint;
  for (const auto& n : close) hint += (hint.empty() ? "" : ", ") + n;
  throw UsageError("no study metric named '" + name + "'" + (hint.empty() ? "" : " (did you mean: " + hint + "?)") +
                   "; metrics: trial values (distance, speed, total_mass, ...), take-off quantities (tau, epsilon, ...), "
                   "<quantity>_<d>m for d = 0..5 (epsilon_0m), knee_0m, hip_0m, delta_kappa, delta_tau, force metrics "
                   "(Fmax1, F2_F1, I_6_0, ...); 'skjump study --list-metrics' prints them all");
}

std::vector<size_t> MetricIndices(const std::vector<std::string>& names) {
  std::vector<size_t> out;
  for (const auto& entry : names) {
    size_t start = 0;
    while (start <= entry.size()) {
      const size_t comma = entry.find(',', start);
      std::string name = entry.substr(start, comma == std::string::npos ? std::string::npos : comma - start);
      name.erase(0, name.find_first_not_of(" \t"));
      name.erase(name.find_last_not_of(" \t") + 1);
      if (name == "all") {
        for (size_t i = 0; i < Metrics().size(); ++i) out.push_back(i);
      } else if (!name.empty()) {
        out.push_back(MetricIndex(name));
      }
      if (comma == std::string::npos) break;
      start = comma + 1;
    }
  }
  std::vector<size_t> unique;
  for (size_t i : out)
    if (std::find(unique.begin(), unique.end(), i) == unique.end()) unique.push_back(i);
  return unique;
}

std::vector<std::string> StudyData::Athletes() const {
  std::vector<std::string> names;
  for (const auto& t : trials)
    if (std::find(names.begin(), names.end(), t.athlete) == names.end()) names.push_back(t.athlete);
  return names;
}

std::vector<double> StudyData::Column(size_t m) const {
  std::vector<double> out;
  out.reserve(trials.size());
  for (const auto& t : trials) out.push_back(t.values[m]);
  return out;
}

StudyData LoadStudyData(const Database& db) {
  const auto& c = TheCatalogue();
  std::string sql = "SELECT t.trial_id, t.trial_key, a.name, COALESCE(t.round, 0), COALESCE(se.date, ''), COALESCE(se.hill, '')";
  for (const auto& [expression, metric] : c.trial_columns) sql += ", " + expression;
  sql +=
      " FROM trials t JOIN athletes a ON a.athlete_id = t.athlete_id"
      " LEFT JOIN sessions se ON se.session_id = t.session_id"
      " LEFT JOIN takeoff_posture p ON p.trial_id = t.trial_id"
      " LEFT JOIN force_metrics f ON f.trial_id = t.trial_id"
      " LEFT JOIN sync_quality s ON s.trial_id = t.trial_id"
      " LEFT JOIN calibration_quality c ON c.trial_id = t.trial_id"
      " ORDER BY a.name, COALESCE(t.round, 0), t.trial_key";
  StudyData data;
  std::unordered_map<int64_t, size_t> row_of;
  auto statement = db.Prepare(sql);
  const size_t n_metrics = c.metrics.size();
  while (statement.Step()) {
    StudyTrial trial;
    trial.trial_id = statement.Int(0);
    trial.key = statement.Text(1);
    trial.athlete = statement.Text(2);
    trial.round = static_cast<int>(statement.Int(3));
    trial.date = statement.Text(4);
    trial.hill = statement.Text(5);
    trial.values.assign(n_metrics, kNaN);
    for (size_t i = 0; i < c.trial_columns.size(); ++i)
      trial.values[c.trial_columns[i].second] = statement.Double(static_cast<int>(i + 6));
    if (trial.round == 0) trial.values[MetricIndex("round")] = kNaN;
    row_of[trial.trial_id] = data.trials.size();
    data.trials.push_back(std::move(trial));
  }

  std::string bd = "SELECT trial_id, distance";
  for (const auto& q : c.by_distance_names) bd += ", " + q;
  bd += " FROM by_distance";
  auto rows = db.Prepare(bd);
  while (rows.Step()) {
    const auto it = row_of.find(rows.Int(0));
    if (it == row_of.end()) continue;
    const double distance = rows.Double(1);
    const double d = std::round(distance);
    if (std::fabs(distance - d) > 1e-6 || d < 0 || d > kMaxDistance) continue;  // only the 0..5 m rows
    auto& values = data.trials[it->second].values;
    const size_t base = c.by_distance_base + static_cast<size_t>(d) * c.by_distance_quantities;
    for (size_t q = 0; q < c.by_distance_quantities; ++q) values[base + q] = rows.Double(static_cast<int>(q + 2));
  }

  // The measurement's standard errors, by the metric each propagated quantity is.
  for (auto& trial : data.trials) trial.se.assign(trial.values.size(), kNaN);
  auto intervals = db.Prepare("SELECT trial_id, quantity, se FROM intervals");
  while (intervals.Step()) {
    const auto it = row_of.find(intervals.Int(0));
    if (it == row_of.end()) continue;
    const std::string quantity = intervals.Text(1);
    const size_t dot = quantity.find('.'), second = quantity.find('.', dot + 1);
    std::string metric;
    if (quantity.rfind("takeoff_posture.", 0) == 0) metric = quantity.substr(dot + 1);
    else if (quantity.rfind("force.", 0) == 0) metric = quantity;
    else if (quantity.rfind("by_distance.", 0) == 0 && second != std::string::npos)
      metric = "by_distance." + quantity.substr(second + 1) + "_" + quantity.substr(dot + 1, second - dot - 1) + "m";
    const auto m = c.index.find(metric);
    if (m != c.index.end()) data.trials[it->second].se[m->second] = intervals.Double(2);
  }

  auto curves = db.Prepare("SELECT trial_id, normalised_time_pct, relative_force FROM force_curves ORDER BY trial_id, idx");
  while (curves.Step()) {
    const auto it = row_of.find(curves.Int(0));
    if (it == row_of.end()) continue;
    data.trials[it->second].curve_t.push_back(curves.Double(1));
    data.trials[it->second].curve_f.push_back(curves.Double(2));
  }
  return data;
}

std::vector<StudyTrial> AthleteMeans(const StudyData& data) {
  std::map<std::string, std::pair<std::vector<double>, std::vector<size_t>>> sums;
  std::vector<StudyTrial> out;
  const size_t n = Metrics().size();
  for (const auto& name : data.Athletes()) {
    StudyTrial mean;
    mean.key = mean.athlete = name;
    std::vector<double> sum(n, 0.0), variance(n, 0.0);
    std::vector<size_t> count(n, 0);
    for (const auto& t : data.trials) {
      if (t.athlete != name) continue;
      for (size_t m = 0; m < n; ++m)
        if (std::isfinite(t.values[m])) {
          sum[m] += t.values[m], ++count[m];
          // A trial without a propagated error leaves the mean's error unknown (NaN).
          variance[m] += m < t.se.size() ? t.se[m] * t.se[m] : kNaN;
        }
    }
    mean.values.resize(n);
    mean.se.resize(n);
    for (size_t m = 0; m < n; ++m) {
      mean.values[m] = count[m] ? sum[m] / static_cast<double>(count[m]) : kNaN;
      mean.se[m] = count[m] ? std::sqrt(variance[m]) / static_cast<double>(count[m]) : kNaN;
    }
    out.push_back(std::move(mean));
  }
  return out;
}

}  // namespace skjump::study
