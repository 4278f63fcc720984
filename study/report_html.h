#pragma once
// The study report as one self-contained HTML page: no scripts, no external files; figures are
// inline SVG; every text from the database is escaped.
#include <string>

#include "core/html_escape.h"
#include "study/study_report.h"

namespace skjump::study {

// One SVG figure (axes with ticks, scatter points or lines, +-error bars, a legend).
std::string FigureSvg(const Figure& figure);

// The page: title, the summary, every figure, then every table except the long per-trial and
// per-sample ones (those are in the CSV files, which the page names).
std::string StudyHtml(const StudyReport& report, const std::string& title, const std::string& subtitle);

}  // namespace skjump::study
