#pragma once
// The study report as one self-contained HTML page, built with core/report_page.h: Vega-Lite
// charts (libraries inlined, the page works offline), the house style of the analyze report,
// every text from the database escaped (HTML escaping in the page, script-safe JSON in the
// chart data).
//
// Charts: the correlations with the target per round (a heat map of Pearson r with the marks),
// the group comparisons (standardised mean difference per metric and round, with the marks),
// the per-athlete means +-SD (Table 5), then every figure of the report (split-group
// by-distance curves, Figs. 18-24; regressions such as delta_tau vs epsilon_0m, Fig. 20;
// overlaid normalised force curves, Fig. 9; scatter plots of the target, Figs. 4-6).
#include <string>

#include "core/html_escape.h"
#include "core/json_file.h"
#include "study/study_report.h"

namespace skjump::study {

// A figure's points as chart rows {"series", "series_index", "i", "line", "x", "y"[, "lo", "hi"]}
// (lo/hi: the +-error bar where the error is positive); non-finite points are left out.
Json FigureRows(const Figure& figure);

// The Vega-Lite spec of a figure drawing the rows of FigureRows from the named dataset.
Json FigureSpec(const Figure& figure, const std::string& dataset);

// The page: title, the summary, the charts, then every table except the long per-trial and
// per-sample ones (those are in the CSV files, which the page names). Throws InputError when
// the plotting libraries are not installed.
std::string StudyHtml(const StudyReport& report, const std::string& title, const std::string& subtitle);

}  // namespace skjump::study
