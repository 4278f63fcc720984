#pragma once
// `skjump study`: the comparison tables of the thesis's chapters 2-4 computed from the study
// database, as tables (CSV / XLSX / HTML) and figures (Vega-Lite charts in the HTML, study/report_html.h).
//   correlations      metric vs the target (distance): Pearson r, p and Spearman rho, p per round
//                     and over all rounds (Figs. 4-6)
//   groups_longest_shortest  longest-N vs shortest-N per round (Table 2)
//   groups_top_next   top-K vs next-K per round (Table 3)
//   athlete_means     per-athlete mean and SD of repeated trials (Table 5)
//   anova, plsd       one-way ANOVA and Fisher's PLSD between chosen athletes (chapter 3)
//   split_groups      the median split of athletes by a take-off quantity (Hip_Large/Hip_Small)
//   split_comparison  every by-distance quantity at 0..5 m compared between the groups (Figs. 18-19)
//   regressions       least-squares lines such as delta_tau vs epsilon_0m (Fig. 20)
//   force_curves      force curves of repeated trials on the normalised take-off time (Fig. 9)
// Two-group rule of the study: an unpaired t-test, or the Mann-Whitney U test when the F-test
// finds the variances unequal (p < f_alpha); Welch's test instead of U on request. Every test's
// p is in the table; `test` names the one the mark is from.
#include <string>
#include <variant>
#include <vector>

#include "core/json_file.h"
#include "study/study_data.h"

namespace skjump::study {

using Cell = std::variant<std::string, double>;

struct Table {
  std::string name;   // file stem and sheet name
  std::string title;  // for the HTML page
  std::string note;   // how it was computed
  std::vector<std::string> header;
  std::vector<std::vector<Cell>> rows;
};

struct Series {
  std::string name;
  std::vector<double> x, y, error;  // error: +-SD bars (may be empty)
  bool line = false;                // joined points (else a scatter)
};

struct Figure {
  std::string key;  // what it shows, e.g. "split:epsilon", "regression:epsilon_0m:delta_tau"
  std::string title, x_label, y_label, note;
  std::vector<Series> series;
};

struct StudyOptions {
  std::string target = "distance";
  std::vector<std::string> metrics = {"all"};  // correlated with the target and compared between groups
  size_t group_size = 10;                      // longest-N vs shortest-N
  size_t top_size = 5;                         // top-K vs next-K
  bool welch = false;                          // unequal variances: Welch's t instead of Mann-Whitney U
  double f_alpha = 0.05;                       // F-test level for "variances differ"
  std::vector<std::string> table5_metrics = {"Fmax1", "Fmax2", "F2_F1"};
  std::vector<std::string> anova_metrics = {"F2_F1"};
  std::vector<std::string> anova_athletes;  // empty: every athlete with >= 2 trials
  std::string split_by = "epsilon_0m";
  std::vector<std::string> split_names;  // empty: Hip_Large/Hip_Small for epsilon_0m, else <metric>_Large/_Small
  std::vector<std::string> regressions = {"epsilon_0m:delta_tau", "epsilon_0m:delta_kappa"};  // x:y
  std::vector<std::string> curve_athletes;  // empty: every athlete with force curves
  std::vector<std::string> scatter_metrics = {"F_mean_6_0", "Fz_peak", "I_6_0"};  // Figs. 4-6 style plots
};

// Checks every metric and athlete name in the options; UsageError on a bad one. Needs no data.
void ValidateStudyOptions(const StudyOptions& options);

struct StudyReport {
  std::vector<Table> tables;
  std::vector<Figure> figures;
  Json summary;  // counts and the headline results, for --json
};

StudyReport BuildStudyReport(const StudyData& data, const StudyOptions& options);

// Every trial with every metric (the wide table), also exportable on its own.
Table TrialTable(const StudyData& data);

// CSV text of a table (numbers with full precision, NaN empty).
std::string TableCsv(const Table& table);

}  // namespace skjump::study
