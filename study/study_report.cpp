#include "study/study_report.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numeric>
#include <set>

#include "core/csv.h"
#include "core/error.h"
#include "study/quantities.h"
#include "study/statistics.h"

namespace skjump::study {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

std::vector<double> ValuesOf(const std::vector<const StudyTrial*>& trials, size_t m) {
  std::vector<double> out;
  for (const auto* t : trials)
    if (std::isfinite(t->values[m])) out.push_back(t->values[m]);
  return out;
}

std::vector<std::string> Split(const std::vector<std::string>& entries) {
  std::vector<std::string> out;
  for (const auto& entry : entries) {
    size_t start = 0;
    while (true) {
      const size_t comma = entry.find(',', start);
      std::string item = entry.substr(start, comma == std::string::npos ? std::string::npos : comma - start);
      item.erase(0, item.find_first_not_of(" \t"));
      item.erase(item.find_last_not_of(" \t") + 1);
      if (!item.empty()) out.push_back(item);
      if (comma == std::string::npos) break;
      start = comma + 1;
    }
  }
  return out;
}

std::pair<size_t, size_t> ParseRegression(const std::string& spec) {
  const size_t colon = spec.find(':');
  if (colon == std::string::npos || colon == 0 || colon + 1 == spec.size())
    throw UsageError("--regress '" + spec + "': expected X:Y, e.g. epsilon_0m:delta_tau");
  return {MetricIndex(spec.substr(0, colon)), MetricIndex(spec.substr(colon + 1))};
}

// "yes" when the difference of two means lies within the 95 % interval of the measurement's own
// error (1.96 x the error of the difference, docs/uncertainty.md), "no" when outside, "" unknown.
std::string WithinMeasurementError(double difference, double se_a, double se_b) {
  const double se = std::sqrt(se_a * se_a + se_b * se_b);
  if (!std::isfinite(se) || !std::isfinite(difference)) return "";
  return std::abs(difference) <= 1.96 * se ? "yes" : "no";
}

// The header and cells of a two-group comparison, by the study's rule.
const std::vector<std::string> kCompareHeader = {
    "n_a",  "mean_a",   "sd_a",     "n_b",     "mean_b", "sd_b",     "t",    "df",   "p_t",
    "F",    "p_F",      "welch_t",  "welch_df", "p_welch", "U",     "p_U",  "U_method", "test", "p", "mark",
    "meas_se_a", "meas_se_b", "within_measurement_error"};

// The measurement's standard error of a group's mean: sqrt(sum se^2) / n over the trials (or
// athlete means) with a value; NaN when one of them has no propagated error.
double MeasurementSe(const std::vector<const StudyTrial*>& trials, size_t m) {
  double variance = 0;
  size_t n = 0;
  for (const auto* t : trials)
    if (std::isfinite(t->values[m])) variance += m < t->se.size() ? t->se[m] * t->se[m] : kNaN, ++n;
  return n ? std::sqrt(variance) / static_cast<double>(n) : kNaN;
}

std::vector<Cell> Compare(const std::vector<double>& a, const std::vector<double>& b, const StudyOptions& options,
                          double measurement_se_a = kNaN, double measurement_se_b = kNaN) {
  const auto student = StudentT(a, b, true);
  const auto welch = StudentT(a, b, false);
  const auto f = VarianceFTest(a, b);
  const auto u = MannWhitneyU(a, b);
  std::string test = "t";
  double p = student.p;
  if (std::isfinite(f.p) && f.p < options.f_alpha) {
    test = options.welch ? "Welch" : "U";
    p = options.welch ? welch.p : u.p;
  }
  if (std::isnan(p)) test = "";
  return {static_cast<double>(a.size()), Mean(a), StandardDeviation(a), static_cast<double>(b.size()), Mean(b),
          StandardDeviation(b), student.t, student.df, student.p, f.F, f.p, welch.t, welch.df, welch.p, u.U, u.p,
          std::string(std::isnan(u.p) ? "" : (u.exact ? "exact" : "normal")), test, p, SignificanceMark(p),
          measurement_se_a, measurement_se_b, WithinMeasurementError(Mean(a) - Mean(b), measurement_se_a, measurement_se_b)};
}

std::vector<std::string> Concat(std::vector<std::string> a, const std::vector<std::string>& b) {
  a.insert(a.end(), b.begin(), b.end());
  return a;
}

std::vector<int> RoundsOf(const StudyData& data) {
  std::set<int> rounds;
  for (const auto& t : data.trials)
    if (t.round > 0) rounds.insert(t.round);
  return {rounds.begin(), rounds.end()};
}

// The trials of a round (0 = all rounds) with a finite target, sorted by the target, largest first.
std::vector<const StudyTrial*> RankedByTarget(const StudyData& data, int round, size_t target) {
  std::vector<const StudyTrial*> out;
  for (const auto& t : data.trials)
    if ((round == 0 || t.round == round) && std::isfinite(t.values[target])) out.push_back(&t);
  std::stable_sort(out.begin(), out.end(),
                   [&](const StudyTrial* a, const StudyTrial* b) { return a->values[target] > b->values[target]; });
  return out;
}

std::string RoundName(int round) { return round == 0 ? "all" : std::to_string(round); }

// Figs. 18-19 (angles), 22-24 (velocities, flight path, CoG drop).
const std::vector<std::string> kSplitFigureQuantities = {"epsilon", "theta", "alpha", "gamma", "tau", "tau_dot",
                                                          "kappa", "kappa_dot", "Vx", "Vy", "dVy", "beta", "DCGy"};

}  // namespace

void ValidateStudyOptions(const StudyOptions& options) {
  MetricIndex(options.target);
  MetricIndices(options.metrics);
  MetricIndices(options.table5_metrics);
  MetricIndices(options.anova_metrics);
  MetricIndices(options.scatter_metrics);
  MetricIndex(options.split_by);
  for (const auto& r : Split(options.regressions)) ParseRegression(r);
  if (options.group_size < 2) throw UsageError("--group-size must be at least 2");
  if (options.top_size < 2) throw UsageError("--top-size must be at least 2");
  if (!(options.f_alpha > 0 && options.f_alpha < 1)) throw UsageError("--f-alpha must be between 0 and 1");
  if (!options.split_names.empty() && Split(options.split_names).size() != 2)
    throw UsageError("--split-names needs two names, e.g. Hip_Large,Hip_Small");
}

Table TrialTable(const StudyData& data) {
  Table table;
  table.name = "trials";
  table.title = "Trials";
  table.note = "every trial of the database with every metric (NaN/empty where not known)";
  table.header = {"trial", "athlete", "date", "hill"};
  for (const auto& m : Metrics()) table.header.push_back(m.name);
  for (const auto& t : data.trials) {
    std::vector<Cell> row = {t.key, t.athlete, t.date, t.hill};
    for (double v : t.values) row.emplace_back(v);
    table.rows.push_back(std::move(row));
  }
  return table;
}

StudyReport BuildStudyReport(const StudyData& data, const StudyOptions& options) {
  ValidateStudyOptions(options);
  StudyReport report;
  const auto& metrics = Metrics();
  const size_t target = MetricIndex(options.target);
  const auto selected = MetricIndices(options.metrics);
  const auto rounds = RoundsOf(data);
  std::vector<int> round_list(rounds);
  round_list.push_back(0);  // all rounds together
  const auto athletes = data.Athletes();
  const auto means = AthleteMeans(data);

  report.tables.push_back(TrialTable(data));

  // --- correlations with the target, per round ---------------------------------------------
  {
    Table table;
    table.name = "correlations";
    table.title = "Correlations with " + metrics[target].name;
    table.note = "per round and over all rounds; Pearson r and Spearman rho with two-sided p (Student's t, n - 2 df); "
                 "pairs with both values only; metrics with fewer than 3 pairs left out";
    table.header = {"metric", "group", "unit", "round", "n", "pearson_r", "pearson_p", "pearson_mark",
                    "spearman_rho", "spearman_p", "spearman_mark"};
    for (size_t m : selected) {
      if (m == target) continue;
      for (int round : round_list) {
        std::vector<double> x, y;
        for (const auto& t : data.trials)
          if ((round == 0 || t.round == round) && std::isfinite(t.values[m]) && std::isfinite(t.values[target]))
            x.push_back(t.values[m]), y.push_back(t.values[target]);
        if (x.size() < 3) continue;
        const auto r = Pearson(x, y);
        const auto rho = Spearman(x, y);
        if (std::isnan(r.r) && std::isnan(rho.r)) continue;
        table.rows.push_back({metrics[m].name, metrics[m].group, metrics[m].unit, RoundName(round),
                              static_cast<double>(x.size()), r.r, r.p, SignificanceMark(r.p), rho.r, rho.p,
                              SignificanceMark(rho.p)});
      }
    }
    report.tables.push_back(std::move(table));
  }

  // --- longest-N vs shortest-N, top-K vs next-K ----------------------------------------------
  auto group_table = [&](bool top_next) {
    Table table;
    table.name = top_next ? "groups_top_next" : "groups_longest_shortest";
    const size_t size = top_next ? options.top_size : options.group_size;
    table.title = top_next ? "Top-" + std::to_string(size) + " vs next-" + std::to_string(size) + " by " + metrics[target].name
                           : "Longest-" + std::to_string(size) + " vs shortest-" + std::to_string(size) + " by " +
                                 metrics[target].name;
    table.note = std::string("per round (and all rounds); groups of min(") + std::to_string(size) +
                 ", n/2) trials when a round has fewer; a = " + (top_next ? "top" : "longest") + ", b = " +
                 (top_next ? "next" : "shortest") + "; test: t-test, or " + (options.welch ? "Welch's t" : "Mann-Whitney U") +
                 " when the F-test gives p < " + FormatNumber(options.f_alpha) +
                 "; U: exact distribution when the smaller group has <= 8 values and no ties, else normal approximation "
                 "with tie and continuity correction; marks * p<0.05, ** p<0.01, *** p<0.001, **** p<0.0001";
    table.header = Concat({"round", "group_a", "group_b", "metric", "unit"}, kCompareHeader);
    for (int round : round_list) {
      const auto ranked = RankedByTarget(data, round, target);
      const size_t n = ranked.size();
      const size_t k = top_next ? std::min(size, n / 2) : std::min(size, n / 2);
      if (k < 2) continue;
      std::vector<const StudyTrial*> a(ranked.begin(), ranked.begin() + static_cast<long>(k));
      std::vector<const StudyTrial*> b =
          top_next ? std::vector<const StudyTrial*>(ranked.begin() + static_cast<long>(k), ranked.begin() + static_cast<long>(2 * k))
                   : std::vector<const StudyTrial*>(ranked.end() - static_cast<long>(k), ranked.end());
      const std::string name_a = (top_next ? "top" : "longest") + std::to_string(k);
      const std::string name_b = (top_next ? "next" : "shortest") + std::to_string(k);
      for (size_t m : selected) {
        const auto va = ValuesOf(a, m), vb = ValuesOf(b, m);
        if (va.size() < 2 || vb.size() < 2) continue;
        auto row = std::vector<Cell>{RoundName(round), name_a, name_b, metrics[m].name, metrics[m].unit};
        const auto cells = Compare(va, vb, options, MeasurementSe(a, m), MeasurementSe(b, m));
        row.insert(row.end(), cells.begin(), cells.end());
        table.rows.push_back(std::move(row));
      }
    }
    return table;
  };
  report.tables.push_back(group_table(false));
  report.tables.push_back(group_table(true));

  // --- Table 5: per-athlete means of repeated trials ------------------------------------------
  {
    const auto t5 = MetricIndices(options.table5_metrics);
    Table table;
    table.name = "athlete_means";
    table.title = "Per-athlete means of repeated trials (Table 5)";
    table.note = "mean and SD (n - 1) over each athlete's trials, and the mean's measurement standard error (meas_se: "
                 "sqrt(sum se^2) / n of the trials' propagated errors, docs/uncertainty.md); Total = all trials";
    table.header = {"athlete", "n"};
    for (size_t m : t5)
      table.header.push_back(metrics[m].name + "_mean"), table.header.push_back(metrics[m].name + "_sd"),
          table.header.push_back(metrics[m].name + "_meas_se");
    std::vector<const StudyTrial*> all;
    for (const auto& t : data.trials) all.push_back(&t);
    auto add_row = [&](const std::string& name, const std::vector<const StudyTrial*>& trials) {
      std::vector<Cell> row = {name, static_cast<double>(trials.size())};
      for (size_t m : t5) {
        const auto v = ValuesOf(trials, m);
        row.emplace_back(Mean(v));
        row.emplace_back(StandardDeviation(v));
        row.emplace_back(MeasurementSe(trials, m));  // the mean's measurement error (propagated)
      }
      table.rows.push_back(std::move(row));
    };
    for (const auto& name : athletes) {
      std::vector<const StudyTrial*> trials;
      for (const auto& t : data.trials)
        if (t.athlete == name) trials.push_back(&t);
      add_row(name, trials);
    }
    if (!data.trials.empty()) add_row("Total", all);
    report.tables.push_back(std::move(table));
  }

  // --- one-way ANOVA and Fisher's PLSD between athletes ---------------------------------------
  {
    Table anova_table, plsd_table;
    anova_table.name = "anova";
    anova_table.title = "One-way ANOVA between athletes";
    anova_table.note = "athletes with at least 2 values of the metric" +
                       std::string(options.anova_athletes.empty() ? " (all of them)" : " (chosen with --anova-athletes)");
    anova_table.header = {"metric", "athletes", "k", "N", "F", "df_between", "df_within", "p", "mark"};
    plsd_table.name = "plsd";
    plsd_table.title = "Fisher's PLSD between athletes";
    plsd_table.note = "t = (mean_a - mean_b) / sqrt(MSE (1/n_a + 1/n_b)) with N - k df; PLSD = critical difference at 5 %";
    plsd_table.header = {"metric", "athlete_a", "athlete_b", "n_a", "n_b", "mean_a", "mean_b", "mean_difference",
                         "plsd", "t", "p", "mark"};
    auto chosen = Split(options.anova_athletes);
    for (const auto& name : chosen)
      if (std::find(athletes.begin(), athletes.end(), name) == athletes.end())
        throw UsageError("--anova-athletes: no athlete named '" + name + "' in the database");
    if (chosen.empty()) chosen = athletes;
    for (size_t m : MetricIndices(options.anova_metrics)) {
      std::vector<std::vector<double>> groups;
      std::vector<std::string> names;
      for (const auto& name : chosen) {
        std::vector<const StudyTrial*> trials;
        for (const auto& t : data.trials)
          if (t.athlete == name) trials.push_back(&t);
        auto v = ValuesOf(trials, m);
        if (v.size() < 2) continue;
        groups.push_back(std::move(v));
        names.push_back(name);
      }
      if (groups.size() < 2) continue;
      const auto anova = OneWayAnova(groups);
      std::string joined;
      size_t total = 0;
      for (size_t i = 0; i < names.size(); ++i) joined += (i ? ";" : "") + names[i], total += groups[i].size();
      anova_table.rows.push_back({metrics[m].name, joined, static_cast<double>(groups.size()), static_cast<double>(total),
                                  anova.F, anova.df_between, anova.df_within, anova.p, SignificanceMark(anova.p)});
      for (const auto& pair : anova.pairs)
        plsd_table.rows.push_back({metrics[m].name, names[pair.i], names[pair.j], static_cast<double>(groups[pair.i].size()),
                                   static_cast<double>(groups[pair.j].size()), Mean(groups[pair.i]), Mean(groups[pair.j]),
                                   pair.mean_difference, pair.plsd, pair.t, pair.p, SignificanceMark(pair.p)});
    }
    report.tables.push_back(std::move(anova_table));
    report.tables.push_back(std::move(plsd_table));
  }

  // --- median split of athletes and the by-distance comparison --------------------------------
  const size_t split = MetricIndex(options.split_by);
  std::string large = metrics[split].name + "_Large", small = metrics[split].name + "_Small";
  if (metrics[split].name == "epsilon_0m") large = "Hip_Large", small = "Hip_Small";
  if (!options.split_names.empty()) {
    const auto names = Split(options.split_names);
    large = names[0];
    small = names[1];
  }
  std::vector<const StudyTrial*> group_large, group_small;
  {
    Table table;
    table.name = "split_groups";
    table.title = "Median split of athletes by " + metrics[split].name;
    std::vector<const StudyTrial*> ranked;
    for (const auto& m : means)
      if (std::isfinite(m.values[split])) ranked.push_back(&m);
    std::stable_sort(ranked.begin(), ranked.end(),
                     [&](const StudyTrial* a, const StudyTrial* b) { return a->values[split] > b->values[split]; });
    const size_t half = ranked.size() / 2;
    table.note = "athletes ranked by their mean " + metrics[split].name + " over their trials; the upper half is " + large +
                 ", the lower half " + small + (ranked.size() % 2 ? "; the median athlete (odd count) is in neither" : "");
    table.header = {"athlete", "rank", metrics[split].name, "group"};
    for (size_t i = 0; i < ranked.size(); ++i) {
      std::string group = i < half ? large : (i >= ranked.size() - half ? small : "");
      if (i < half) group_large.push_back(ranked[i]);
      if (i >= ranked.size() - half) group_small.push_back(ranked[i]);
      table.rows.push_back({ranked[i]->athlete, static_cast<double>(i + 1), ranked[i]->values[split], group});
    }
    report.tables.push_back(std::move(table));
  }
  {
    Table table;
    table.name = "split_comparison";
    table.title = large + " vs " + small + ": by-distance quantities at 0..5 m";
    table.note = "athlete means compared; a = " + large + ", b = " + small +
                 "; the same test rule as the group tables; rows without distance are take-off-level values";
    table.header = Concat({"quantity", "distance", "metric", "unit"}, kCompareHeader);
    std::vector<std::string> quantities;
    for (auto q : kPostureQuantities) quantities.emplace_back(q);
    for (auto q : kByDistanceExtras) quantities.emplace_back(q);
    if (group_large.size() >= 2 && group_small.size() >= 2) {
      for (const auto& q : quantities)
        for (int d = 0; d <= kMaxDistance; ++d) {
          const std::string plain = q + "_" + std::to_string(d) + "m";
          const size_t m = MetricIndex(plain == "knee_0m" || plain == "hip_0m" ? "by_distance." + plain : plain);
          const auto va = ValuesOf(group_large, m), vb = ValuesOf(group_small, m);
          if (va.size() < 2 || vb.size() < 2) continue;
          auto row = std::vector<Cell>{q, static_cast<double>(d), metrics[m].name, metrics[m].unit};
          const auto cells = Compare(va, vb, options, MeasurementSe(group_large, m), MeasurementSe(group_small, m));
          row.insert(row.end(), cells.begin(), cells.end());
          table.rows.push_back(std::move(row));
        }
      for (const char* extra : {"delta_kappa", "delta_tau", "knee_0m", "hip_0m", "height", "total_mass", "distance", "F2_F1"}) {
        const size_t m = MetricIndex(extra);
        const auto va = ValuesOf(group_large, m), vb = ValuesOf(group_small, m);
        if (va.size() < 2 || vb.size() < 2) continue;
        auto row = std::vector<Cell>{std::string(extra), kNaN, metrics[m].name, metrics[m].unit};
        const auto cells = Compare(va, vb, options, MeasurementSe(group_large, m), MeasurementSe(group_small, m));
        row.insert(row.end(), cells.begin(), cells.end());
        table.rows.push_back(std::move(row));
      }
      for (const auto& q : kSplitFigureQuantities) {
        Figure figure;
        figure.key = "split:" + q;
        figure.title = q + ": " + large + " vs " + small;
        figure.x_label = "distance from the edge (m)";
        figure.y_label = q + " (" + metrics[MetricIndex(q + "_1m")].unit + ")";
        figure.note = "group means of the athletes' means, bars +-SD";
        for (const auto* group : {&group_large, &group_small}) {
          Series s;
          s.name = group == &group_large ? large : small;
          s.line = true;
          for (int d = 0; d <= kMaxDistance; ++d) {
            const auto v = ValuesOf(*group, MetricIndex(q + "_" + std::to_string(d) + "m"));
            if (v.empty()) continue;
            s.x.push_back(d);
            s.y.push_back(Mean(v));
            s.error.push_back(v.size() > 1 ? StandardDeviation(v) : 0.0);
          }
          if (!s.x.empty()) figure.series.push_back(std::move(s));
        }
        if (!figure.series.empty()) report.figures.push_back(std::move(figure));
      }
    }
    report.tables.push_back(std::move(table));
  }

  // --- regressions ------------------------------------------------------------------------------
  {
    Table table;
    table.name = "regressions";
    table.title = "Regressions";
    table.note = "least squares y = intercept + slope x; unit 'athletes' uses each athlete's means (the study's n = 12), "
                 "'trials' every trial";
    table.header = {"x", "y", "unit", "n", "slope", "intercept", "r", "p", "mark", "slope_stderr", "intercept_stderr"};
    for (const auto& spec : Split(options.regressions)) {
      const auto [mx, my] = ParseRegression(spec);
      for (const bool by_athlete : {true, false}) {
        std::vector<double> x, y;
        std::vector<const StudyTrial*> rows;
        if (by_athlete) {
          for (const auto& m : means) rows.push_back(&m);
        } else {
          for (const auto& t : data.trials) rows.push_back(&t);
        }
        for (const auto* r : rows)
          if (std::isfinite(r->values[mx]) && std::isfinite(r->values[my])) x.push_back(r->values[mx]), y.push_back(r->values[my]);
        if (x.size() < 3) continue;
        const auto line = LinearRegression(x, y);
        table.rows.push_back({metrics[mx].name, metrics[my].name, std::string(by_athlete ? "athletes" : "trials"),
                              static_cast<double>(line.n), line.slope, line.intercept, line.r, line.p,
                              SignificanceMark(line.p), line.slope_stderr, line.intercept_stderr});
        if (by_athlete && std::isfinite(line.slope)) {
          Figure figure;
          figure.key = "regression:" + metrics[mx].name + ":" + metrics[my].name;
          figure.title = metrics[my].name + " vs " + metrics[mx].name + " (athlete means)";
          figure.x_label = metrics[mx].name + " (" + metrics[mx].unit + ")";
          figure.y_label = metrics[my].name + " (" + metrics[my].unit + ")";
          figure.note = "r = " + FormatNumber(std::round(line.r * 1000) / 1000) +
                        (line.p < 1e-4 ? std::string(", p < 0.0001") : ", p = " + FormatNumber(std::round(line.p * 1e4) / 1e4)) +
                        ", n = " + std::to_string(line.n);
          figure.series.push_back({"athletes", x, y, {}, false});
          const auto [lo, hi] = std::minmax_element(x.begin(), x.end());
          figure.series.push_back({"fit", {*lo, *hi}, {line.intercept + line.slope * *lo, line.intercept + line.slope * *hi}, {}, true});
          report.figures.push_back(std::move(figure));
        }
      }
    }
    report.tables.push_back(std::move(table));
  }

  // --- force curves of repeated trials -----------------------------------------------------------
  {
    Table table;
    table.name = "force_curves";
    table.title = "Force curves on the normalised take-off time";
    table.note = "0 % where the force rises through body weight, 100 % where it falls back (docs/force_metrics.md §7)";
    table.header = {"athlete", "trial", "round", "normalised_time_pct", "relative_force"};
    auto chosen = Split(options.curve_athletes);
    for (const auto& name : chosen)
      if (std::find(athletes.begin(), athletes.end(), name) == athletes.end())
        throw UsageError("--curves-athlete: no athlete named '" + name + "' in the database");
    if (chosen.empty()) chosen = athletes;
    for (const auto& name : chosen) {
      Figure figure;
      figure.title = "Force curves of " + name;
      figure.x_label = "normalised take-off time (%)";
      figure.y_label = "relative force";
      for (const auto& t : data.trials) {
        if (t.athlete != name || t.curve_t.empty()) continue;
        for (size_t i = 0; i < t.curve_t.size(); ++i)
          table.rows.push_back({t.athlete, t.key, t.round ? static_cast<double>(t.round) : kNaN, t.curve_t[i], t.curve_f[i]});
        figure.series.push_back({t.key, t.curve_t, t.curve_f, {}, true});
      }
      if (!figure.series.empty()) report.figures.push_back(std::move(figure));
    }
    report.tables.push_back(std::move(table));
  }

  // --- scatter plots of the target against chosen metrics (Figs. 4-6) -------------------------------
  for (size_t m : MetricIndices(options.scatter_metrics)) {
    Figure figure;
    figure.title = metrics[target].name + " vs " + metrics[m].name;
    figure.x_label = metrics[m].name + " (" + metrics[m].unit + ")";
    figure.y_label = metrics[target].name + " (" + metrics[target].unit + ")";
    for (int round : rounds.empty() ? std::vector<int>{0} : rounds) {
      Series s;
      s.name = round ? "round " + std::to_string(round) : "trials";
      for (const auto& t : data.trials)
        if ((round == 0 || t.round == round) && std::isfinite(t.values[m]) && std::isfinite(t.values[target]))
          s.x.push_back(t.values[m]), s.y.push_back(t.values[target]);
      if (!s.x.empty()) figure.series.push_back(std::move(s));
    }
    if (!figure.series.empty()) report.figures.insert(report.figures.begin(), std::move(figure));
  }

  // --- summary -----------------------------------------------------------------------------------
  Json summary = {{"trials", data.trials.size()}, {"athletes", athletes.size()}, {"rounds", rounds},
                  {"target", metrics[target].name}, {"split_by", metrics[split].name}};
  Json groups = Json::object();
  for (const auto* group : {&group_large, &group_small}) {
    Json g = {{"athletes", Json::array()}};
    for (const auto* t : *group) g["athletes"].push_back(t->athlete);
    const auto v = ValuesOf(*group, split);
    g["mean"] = v.empty() ? Json(nullptr) : Json(Mean(v));
    g["sd"] = v.size() < 2 ? Json(nullptr) : Json(StandardDeviation(v));
    groups[group == &group_large ? large : small] = g;
  }
  summary["split_groups"] = groups;
  Json tables = Json::object();
  for (const auto& t : report.tables) tables[t.name] = t.rows.size();
  summary["table_rows"] = tables;
  report.summary = summary;
  return report;
}

std::string TableCsv(const Table& table) {
  auto quote = [](const std::string& text) {
    if (text.find_first_of(",\"\n\r") == std::string::npos) return text;
    std::string out = "\"";
    for (char c : text) out += c == '"' ? std::string("\"\"") : std::string(1, c);
    return out + "\"";
  };
  std::string out;
  for (size_t i = 0; i < table.header.size(); ++i) out += (i ? "," : "") + quote(table.header[i]);
  out += "\n";
  for (const auto& row : table.rows) {
    for (size_t i = 0; i < row.size(); ++i) {
      if (i) out += ",";
      if (const auto* text = std::get_if<std::string>(&row[i])) {
        out += quote(*text);
      } else {
        const double v = std::get<double>(row[i]);
        out += std::isfinite(v) ? FormatNumber(v) : "";
      }
    }
    out += "\n";
  }
  return out;
}

}  // namespace skjump::study
