// The study report's tables from a small in-memory season with known values.
#include "study/study_report.h"

#include <cmath>
#include <filesystem>
#include <fstream>
#include <unistd.h>

#include <gtest/gtest.h>

#include "core/error.h"
#include "core/report_page_testing.h"
#include "study/report_html.h"
#include "study/statistics.h"
#include "study/xlsx_export.h"

namespace skjump::study {
namespace {

// 6 athletes x 2 rounds; epsilon_0m rises with the athlete's index, distance with F_mean_6_0.
StudyData Season() {
  StudyData data;
  const size_t n = Metrics().size();
  for (int a = 0; a < 6; ++a)
    for (int r = 1; r <= 2; ++r) {
      StudyTrial t;
      t.trial_id = a * 10 + r;
      t.athlete = std::string("A") + static_cast<char>('0' + a);
      t.key = t.athlete + "/" + std::to_string(r);
      t.round = r;
      t.values.assign(n, NAN);
      t.values[MetricIndex("round")] = r;
      t.values[MetricIndex("epsilon_0m")] = 110 + 4 * a + r;
      t.values[MetricIndex("delta_tau")] = -20 + 1.5 * a + 0.3 * (r - 1.5) * (a % 2 ? 1 : -1);
      t.values[MetricIndex("F_mean_6_0")] = 18 + 0.3 * a + 0.2 * r + 0.05 * ((a * 7 + r) % 3);
      t.values[MetricIndex("distance")] = 70 + 2 * a + 3 * r + ((a + r) % 3);
      t.values[MetricIndex("F2_F1")] = 1.05 + 0.08 * a + 0.01 * r;
      t.curve_t = {0, 50, 100};
      t.curve_f = {1, 1.2 + 0.1 * a, 1};
      data.trials.push_back(t);
    }
  return data;
}

const Table& Find(const StudyReport& report, const std::string& name) {
  for (const auto& t : report.tables)
    if (t.name == name) return t;
  throw std::runtime_error("no table " + name);
}

double Num(const Table& t, size_t row, const std::string& column) {
  const auto it = std::find(t.header.begin(), t.header.end(), column);
  EXPECT_NE(it, t.header.end()) << column;
  return std::get<double>(t.rows.at(row).at(static_cast<size_t>(it - t.header.begin())));
}

std::string Text(const Table& t, size_t row, const std::string& column) {
  const auto it = std::find(t.header.begin(), t.header.end(), column);
  EXPECT_NE(it, t.header.end()) << column;
  return std::get<std::string>(t.rows.at(row).at(static_cast<size_t>(it - t.header.begin())));
}

TEST(StudyReportTest, MedianSplitPutsTheUpperHalfInHipLarge) {
  StudyOptions options;
  const auto report = BuildStudyReport(Season(), options);
  const auto& groups = Find(report, "split_groups");
  ASSERT_EQ(groups.rows.size(), 6u);
  for (size_t i = 0; i < 6; ++i) {
    EXPECT_EQ(Text(groups, i, "athlete"), std::string("A") + static_cast<char>('5' - i));
    EXPECT_EQ(Text(groups, i, "group"), i < 3 ? "Hip_Large" : "Hip_Small");
    EXPECT_DOUBLE_EQ(Num(groups, i, "epsilon_0m"), 110 + 4 * (5 - static_cast<int>(i)) + 1.5);
  }
  // the comparison of epsilon at 0 m: athlete means {131.5, 127.5, 123.5} vs {119.5, 115.5, 111.5}
  const auto& comparison = Find(report, "split_comparison");
  bool found = false;
  for (size_t r = 0; r < comparison.rows.size(); ++r) {
    if (Text(comparison, r, "metric") != "epsilon_0m") continue;
    found = true;
    EXPECT_DOUBLE_EQ(Num(comparison, r, "mean_a"), 127.5);
    EXPECT_DOUBLE_EQ(Num(comparison, r, "mean_b"), 115.5);
    const auto t = StudentT({131.5, 127.5, 123.5}, {119.5, 115.5, 111.5}, true);
    EXPECT_DOUBLE_EQ(Num(comparison, r, "p_t"), t.p);
    EXPECT_EQ(Text(comparison, r, "test"), "t");  // equal variances
    EXPECT_DOUBLE_EQ(Num(comparison, r, "p"), t.p);
    EXPECT_EQ(Text(comparison, r, "mark"), SignificanceMark(t.p));
  }
  EXPECT_TRUE(found);
}

TEST(StudyReportTest, GroupsAreRankedByTheTargetPerRound) {
  StudyOptions options;
  options.metrics = {"F_mean_6_0"};
  const auto report = BuildStudyReport(Season(), options);
  const auto& table = Find(report, "groups_longest_shortest");
  // rounds 1, 2 and all: 6 trials per round -> groups of 3, 12 in all -> 6
  ASSERT_EQ(table.rows.size(), 3u);
  EXPECT_EQ(Text(table, 0, "group_a"), "longest3");
  EXPECT_EQ(Text(table, 2, "group_a"), "longest6");
  const auto data = Season();
  std::vector<std::pair<double, double>> round1;  // (distance, F)
  for (const auto& t : data.trials)
    if (t.round == 1) round1.emplace_back(t.values[MetricIndex("distance")], t.values[MetricIndex("F_mean_6_0")]);
  std::stable_sort(round1.begin(), round1.end(), [](auto a, auto b) { return a.first > b.first; });
  std::vector<double> a, b;
  for (size_t i = 0; i < 3; ++i) a.push_back(round1[i].second), b.push_back(round1[5 - i].second);
  EXPECT_NEAR(Num(table, 0, "mean_a"), Mean(a), 1e-12);
  EXPECT_NEAR(Num(table, 0, "mean_b"), Mean(b), 1e-12);
  EXPECT_NEAR(Num(table, 0, "p_t"), StudentT(a, b, true).p, 1e-12);
  const auto& top = Find(report, "groups_top_next");
  EXPECT_EQ(Text(top, 0, "group_a"), "top3");
}

TEST(StudyReportTest, GroupComparisonsSayWhenADifferenceIsWithinTheMeasurementError) {
  StudyOptions options;
  options.metrics = {"F_mean_6_0"};
  for (const double se : {0.001, 2.0}) {
    StudyData data = Season();
    for (auto& t : data.trials) {
      t.se.assign(t.values.size(), NAN);
      t.se[MetricIndex("F_mean_6_0")] = se;
    }
    const auto report = BuildStudyReport(data, options);
    const auto& table = Find(report, "groups_longest_shortest");
    ASSERT_FALSE(table.rows.empty());
    const double se_a = Num(table, 0, "meas_se_a"), se_b = Num(table, 0, "meas_se_b");
    EXPECT_NEAR(se_a, std::sqrt(3.0) * se / 3, 1e-12);  // sqrt(sum se^2) / n over the 3 trials
    const double difference = std::abs(Num(table, 0, "mean_a") - Num(table, 0, "mean_b"));
    EXPECT_EQ(Text(table, 0, "within_measurement_error"), difference <= 1.96 * std::hypot(se_a, se_b) ? "yes" : "no");
    EXPECT_EQ(Text(table, 0, "within_measurement_error"), se > 1 ? "yes" : "no");
    // Table 5 carries the athletes' means' measurement error.
    options.table5_metrics = {"F_mean_6_0"};
    const auto with_means = BuildStudyReport(data, options);
    const auto& means = Find(with_means, "athlete_means");
    EXPECT_NEAR(Num(means, 0, "F_mean_6_0_meas_se"), std::sqrt(2.0) * se / 2, 1e-12);
  }
  // Without propagated errors the column is empty, not a guess.
  const auto plain_report = BuildStudyReport(Season(), options);
  const auto& plain = Find(plain_report, "groups_longest_shortest");
  EXPECT_EQ(Text(plain, 0, "within_measurement_error"), "");
}

TEST(StudyReportTest, AnovaRegressionAndCurves) {
  StudyOptions options;
  options.anova_athletes = {"A0,A5,A2"};
  options.curve_athletes = {"A1"};
  const auto report = BuildStudyReport(Season(), options);
  const auto& anova = Find(report, "anova");
  ASSERT_EQ(anova.rows.size(), 1u);
  EXPECT_EQ(Text(anova, 0, "athletes"), "A0;A5;A2");
  EXPECT_EQ(Find(report, "plsd").rows.size(), 3u);
  const auto& regressions = Find(report, "regressions");
  ASSERT_GE(regressions.rows.size(), 2u);
  EXPECT_EQ(Text(regressions, 0, "unit"), "athletes");
  EXPECT_DOUBLE_EQ(Num(regressions, 0, "n"), 6);
  EXPECT_NEAR(Num(regressions, 0, "slope"), 1.5 / 4, 1e-12);  // delta_tau means rise 1.5 per 4 deg of epsilon
  EXPECT_EQ(Find(report, "force_curves").rows.size(), 6u);   // A1: 2 trials x 3 points
}

TEST(StudyReportTest, BadNamesAreUsageErrors) {
  StudyOptions options;
  options.metrics = {"tau,no_such_metric"};
  EXPECT_THROW(ValidateStudyOptions(options), UsageError);
  options = StudyOptions();
  options.regressions = {"epsilon_0m"};
  EXPECT_THROW(ValidateStudyOptions(options), UsageError);
  options = StudyOptions();
  options.anova_athletes = {"Nobody"};
  EXPECT_THROW(BuildStudyReport(Season(), options), UsageError);
}

TEST(StudyReportTest, HtmlIsSelfContainedAndEscaped) {
  auto data = Season();
  const std::string evil = "<script>alert('x')</script>";
  for (auto& t : data.trials)
    if (t.athlete == "A1") t.athlete = evil;
  StudyOptions options;
  const auto report = BuildStudyReport(data, options);
  const auto html = StudyHtml(report, "t & <t>", "s");
  EXPECT_EQ(html.find("<script>alert"), std::string::npos);
  EXPECT_NE(html.find("&lt;script&gt;alert(&#39;x&#39;)&lt;/script&gt;"), std::string::npos);
  EXPECT_NE(html.find("<h1>t &amp; &lt;t&gt;</h1>"), std::string::npos);
  EXPECT_EQ(html.find("<script src"), std::string::npos);
  EXPECT_EQ(html.find("<link"), std::string::npos);
  // The page's own part (between the inlined libraries and its data script) draws no SVG: the
  // charts are drawn by Vega-Lite in the browser.
  const size_t body = html.find("</head><body>");
  ASSERT_NE(body, std::string::npos);
  EXPECT_EQ(html.substr(body, html.rfind("<script>") - body).find("<svg"), std::string::npos);
  // A chart per figure plus the correlation, group and athlete-mean charts; the name is intact
  // in the chart data (script-safe JSON).
  const Json charts = ScriptValue(html, "skjumpCharts");
  EXPECT_EQ(charts.size(), report.figures.size() + 4);
  const Json chart_data = ScriptValue(html, "skjumpData");
  bool found = false;
  for (const Json& row : chart_data["athlete_means"]) found = found || row["athlete"] == evil;
  EXPECT_TRUE(found);
}

TEST(StudyReportTest, FigureRowsKeepEveryFinitePointAndItsErrorBar) {
  Figure figure;
  figure.title = "f";
  figure.series.push_back({"a", {0, 1, 2}, {10, NAN, 12}, {1, 1, 0}, true});
  figure.series.push_back({"b", {5}, {6}, {}, false});
  const Json rows = FigureRows(figure);
  ASSERT_EQ(rows.size(), 3u);
  EXPECT_EQ(rows[0]["series"], "a");
  EXPECT_EQ(rows[0]["lo"], 9.0);
  EXPECT_EQ(rows[0]["hi"], 11.0);
  EXPECT_EQ(rows[1]["x"], 2.0);
  EXPECT_FALSE(rows[1].contains("lo"));  // zero error: no bar
  EXPECT_EQ(rows[2]["series_index"], 1);
  EXPECT_EQ(rows[2]["line"], false);
  const Json spec = FigureSpec(figure, "d");
  EXPECT_EQ(spec["data"]["name"], "d");
  EXPECT_EQ(spec["layer"].size(), 3u);  // line, points, error bars
  EXPECT_EQ(spec["layer"][0]["encoding"]["color"]["scale"]["domain"], Json::array({"a", "b"}));
}

TEST(StudyReportTest, CsvAndXlsx) {
  Table table;
  table.name = "a:b/c";
  table.header = {"name", "x"};
  table.rows = {{std::string("K, F"), 1.5}, {std::string("say \"hi\""), NAN}};
  EXPECT_EQ(TableCsv(table), "name,x\n\"K, F\",1.5\n\"say \"\"hi\"\"\",\n");
  EXPECT_EQ(SheetName("a:b/c", {}), "a_b_c");
  EXPECT_EQ(SheetName("a_b_c", {"a_b_c"}), "a_b_c_2");
  EXPECT_EQ(SheetName(std::string(40, 'x'), {}).size(), 31u);
  const auto path = std::filesystem::temp_directory_path() / ("study_xlsx_" + std::to_string(::getpid()) + ".xlsx");
  WriteXlsx({table, table}, path);
  std::ifstream in(path, std::ios::binary);
  char magic[2] = {0, 0};
  in.read(magic, 2);
  EXPECT_EQ(std::string(magic, 2), "PK");  // a zip container
  std::filesystem::remove(path);
}

}  // namespace
}  // namespace skjump::study
