// The study's chapter-4 values as read from data/thesis_reference.json, and the comparison table.
#include "study/thesis_comparison.h"

#include <gtest/gtest.h>

#include "core/data_path.h"
#include "core/error.h"

namespace skjump::study {
namespace {

ThesisChapter4 Load() {
  const auto file = DataDirectory() / "thesis_reference.json";
  return ParseThesisChapter4(ReadJsonFile(file), file.string());
}

const ThesisValue* Find(const ThesisChapter4& t, const std::string& q, int d, const std::string& group) {
  for (const auto& v : t.values)
    if (v.quantity == q && v.distance == d && v.group == group) return &v;
  return nullptr;
}

TEST(ThesisComparison, ReadsFigs18To24AndFig20) {
  const ThesisChapter4 t = Load();
  EXPECT_EQ(t.n_per_group, 6);
  const ThesisValue* eps = Find(t, "epsilon", 0, "Hip_Large");
  ASSERT_NE(eps, nullptr);
  EXPECT_DOUBLE_EQ(eps->mean, 126.0);
  EXPECT_DOUBLE_EQ(*eps->sd, 4.8);
  ASSERT_NE(Find(t, "epsilon", 5, "all12"), nullptr);
  EXPECT_DOUBLE_EQ(Find(t, "epsilon", 5, "all12")->mean, 147.8);
  ASSERT_NE(Find(t, "kappa_dot", 4, "Hip_Small"), nullptr);
  ASSERT_NE(Find(t, "DCGy", 5, "Hip_Large"), nullptr);
  ASSERT_NE(Find(t, "Vx", 4, "Hip_Small"), nullptr);
  EXPECT_FALSE(Find(t, "tau_dot", 0, "all12")->sd.has_value());  // "about -200 for both"
  ASSERT_EQ(t.fig20.size(), 2u);
  EXPECT_DOUBLE_EQ(t.fig20[0].r, 0.85);
  EXPECT_DOUBLE_EQ(t.fig20[1].r, -0.91);
}

TEST(ThesisComparison, TableMarksAndAgreement) {
  StudyReport report;
  report.summary = {{"split_by", "epsilon_0m"}};
  Table split;
  split.name = "split_comparison";
  split.header = {"quantity", "distance", "n_a", "mean_a", "sd_a", "n_b", "mean_b", "sd_b", "mark"};
  split.rows.push_back({std::string("epsilon"), 0.0, 6.0, 127.0, 4.0, 6.0, 105.0, 5.0, std::string("***")});
  report.tables.push_back(split);
  Figure f;
  f.key = "split:epsilon";
  report.figures.push_back(f);
  AddThesisComparison(report, Load());
  const Table& t = report.tables.back();
  ASSERT_EQ(t.name, "thesis_comparison");
  int checked = 0;
  for (const auto& row : t.rows) {
    if (std::get<std::string>(row[0]) != "epsilon" || std::get<double>(row[1]) != 0) continue;
    const std::string group = std::get<std::string>(row[2]);
    // 126.0 +- 4.8 vs 113.7 +- 6.0, n = 6 + 6: t = 3.92, p = 0.003
    if (group != "all12") {
      EXPECT_EQ(std::get<std::string>(row[5]), "**");
    }
    if (group == "Hip_Large") {
      EXPECT_EQ(std::get<std::string>(row[12]), "yes");  // 127 within 4.8 of 126
      ++checked;
    }
    if (group == "Hip_Small") {
      EXPECT_EQ(std::get<std::string>(row[12]), "no");  // 105 not within 6 of 113.7
      ++checked;
    }
  }
  EXPECT_EQ(checked, 2);
  // The thesis points are drawn beside the group curves.
  ASSERT_GE(report.figures[0].series.size(), 2u);
  EXPECT_EQ(report.figures[0].series[0].name, "thesis Hip_Large");
}

TEST(ThesisComparison, AWrongFileIsNamed) {
  EXPECT_THROW(ParseThesisChapter4(Json::object(), "x.json"), InputError);
}

}  // namespace
}  // namespace skjump::study
