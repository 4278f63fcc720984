#pragma once
// The study's own values beside ours (thesis chapter 4, Figs. 18-24 and Fig. 20, as collected in
// data/thesis_reference.json under experiment3_chapter4): the per-metre group means +-SD of
// Hip_Large and Hip_Small drawn into the split-group figures, the two-group t-test of the
// printed means and SDs (n = 6 + 6, pooled variance) as the study's mark, Fig. 20's r and p beside
// our regressions, and one table saying for every printed value whether ours agrees within the
// study's SD.
#include <optional>
#include <string>
#include <vector>

#include "core/json_file.h"
#include "study/study_report.h"

namespace skjump::study {

// One printed value: a group's mean +-SD at a distance (group "all12" for the 12 jumpers together).
struct ThesisValue {
  std::string quantity;  // quantity name: epsilon, theta, alpha, gamma, tau, tau_dot, kappa, kappa_dot, Vx, Vy, dVy, beta, DCGy
  int distance = 0;      // m after the edge
  std::string group;     // Hip_Large, Hip_Small or all12
  double mean = 0;
  std::optional<double> sd;
  std::string source;    // figure or section
};

struct ThesisFig20 {
  std::string y;  // delta_tau or delta_kappa
  double r = 0;
  std::string p;  // as printed, e.g. "p=0.0001, n=12"
  double slope_per_10deg = 0;
  std::string source;
};

struct ThesisChapter4 {
  std::vector<ThesisValue> values;
  std::vector<ThesisFig20> fig20;
  int n_per_group = 6;
};

// Reads experiment3_chapter4 of the reference document; InputError naming the file and field.
ThesisChapter4 ParseThesisChapter4(const Json& reference, const std::string& file);

// Adds the thesis series to the split-group figures and the Fig. 20 figures' notes, and the
// table `thesis_comparison`; `large`/`small` are the report's group names (Hip_Large/Hip_Small).
void AddThesisComparison(StudyReport& report, const ThesisChapter4& thesis);

}  // namespace skjump::study
