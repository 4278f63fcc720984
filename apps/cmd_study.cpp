// skjump study: the study's comparison tables (thesis chapters 2-4) from the study database,
// as CSV files, an HTML page and optionally an XLSX workbook in one output folder.
#include <cstdio>
#include <iostream>

#include "apps/commands.h"
#include "core/data_path.h"
#include "core/error.h"
#include "core/json_file.h"
#include "core/output_files.h"
#include "study/database.h"
#include "study/report_html.h"
#include "study/study_data.h"
#include "study/study_report.h"
#include "study/thesis_comparison.h"
#include "study/xlsx_export.h"

namespace fs = std::filesystem;

namespace skjump::apps {

void AddStudyCommand(CLI::App& app) {
  auto* cmd = app.add_subcommand("study", "Correlations, group tests, ANOVA, median split, regressions and force "
                                          "curves over the trials of a study database");
  struct Options {
    std::string db = "skjump.db", out;
    study::StudyOptions study;
    bool force = false, json = false, xlsx = false, list_metrics = false;
    std::string unequal = "mann-whitney";
    std::string thesis;  // empty: data/thesis_reference.json
  };
  auto options = std::make_shared<Options>();
  auto& s = options->study;
  cmd->add_option("--db", options->db, "Study database")->capture_default_str();
  cmd->add_option("--out", options->out, "Output folder (CSV tables, report.html, study.xlsx)");
  cmd->add_option("--target", s.target, "Metric the others are correlated with and groups are ranked by")->capture_default_str();
  cmd->add_option("--metrics", s.metrics, "Metrics to correlate and compare (comma-separated; 'all')")->capture_default_str();
  cmd->add_option("--group-size", s.group_size, "N of longest-N vs shortest-N (Table 2)")->capture_default_str();
  cmd->add_option("--top-size", s.top_size, "K of top-K vs next-K (Table 3)")->capture_default_str();
  cmd->add_option("--unequal-variance", options->unequal,
                  "Test when the F-test finds unequal variances: mann-whitney (the study) or welch")
      ->check(CLI::IsMember({"mann-whitney", "welch"}))
      ->capture_default_str();
  cmd->add_option("--f-alpha", s.f_alpha, "Level of the F-test for unequal variances")->capture_default_str();
  cmd->add_option("--table5-metrics", s.table5_metrics, "Metrics of the per-athlete means table")->capture_default_str();
  cmd->add_option("--anova-metric", s.anova_metrics, "Metric(s) compared between athletes by ANOVA + PLSD")->capture_default_str();
  cmd->add_option("--anova-athletes", s.anova_athletes, "Athletes compared (comma-separated; default all with >= 2 trials)");
  cmd->add_option("--split-by", s.split_by, "Take-off quantity of the median split of athletes")->capture_default_str();
  cmd->add_option("--split-names", s.split_names, "Names of the upper and lower groups (default Hip_Large,Hip_Small for epsilon_0m)");
  cmd->add_option("--regress", s.regressions, "Regression(s) X:Y (e.g. epsilon_0m:delta_tau)")->capture_default_str();
  cmd->add_option("--curves-athlete", s.curve_athletes, "Athlete(s) whose force curves are overlaid (default all)");
  cmd->add_option("--scatter", s.scatter_metrics, "Metrics plotted against the target")->capture_default_str();
  cmd->add_option("--thesis-reference", options->thesis,
                  "The study's values shown beside ours (default data/thesis_reference.json; 'none' to leave them out)");
  cmd->add_flag("--xlsx", options->xlsx, "Also write study.xlsx (one sheet per table)");
  cmd->add_flag("--force", options->force, "Replace an existing output folder");
  cmd->add_flag("--json", options->json, "Print the summary as JSON");
  cmd->add_flag("--list-metrics", options->list_metrics, "Print every metric name and exit");
  cmd->callback([options] {
    if (options->list_metrics) {
      for (const auto& m : study::Metrics()) std::printf("%-28s %-12s %s\n", m.name.c_str(), m.group.c_str(), m.unit.c_str());
      return;
    }
    if (options->out.empty()) throw UsageError("--out DIR is required");
    options->study.welch = options->unequal == "welch";
    study::ValidateStudyOptions(options->study);  // bad names fail before anything is opened
    study::Database db(options->db, study::Database::Mode::kReadOnly);
    std::cerr << "reading " << options->db << "\n";
    const auto data = study::LoadStudyData(db);
    if (data.trials.empty())
      throw InputError(options->db, "trials", "has no trials", "store results with skjump db add or skjump analyze --db");
    auto report = study::BuildStudyReport(data, options->study);
    if (options->thesis != "none") {
      const fs::path file = options->thesis.empty() ? DataDirectory() / "thesis_reference.json" : fs::path(options->thesis);
      study::AddThesisComparison(report, study::ParseThesisChapter4(ReadJsonFile(file), file.string()));
    }
    OutputDirectory out(options->out, options->force);
    for (const auto& table : report.tables) out.Write(table.name + ".csv", study::TableCsv(table));
    out.Write("report.html", study::StudyHtml(report, "skjump study report",
                                              "skjump " + SoftwareVersion() + ", database " + options->db + ", target " +
                                                  options->study.target));
    if (options->xlsx) study::WriteXlsx(report.tables, out.File("study.xlsx"));
    out.Write("summary.json", DumpJson(report.summary));
    out.Commit();
    if (options->json) {
      std::cout << DumpJson(report.summary);
      return;
    }
    std::cout << "study of " << data.trials.size() << " trials (" << report.summary["athletes"].get<size_t>()
              << " athletes) written to " << options->out << "\n";
    for (const auto& table : report.tables) std::printf("  %-26s %6zu rows\n", (table.name + ".csv").c_str(), table.rows.size());
  });
}

}  // namespace skjump::apps
