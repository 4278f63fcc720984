#include "core/csv.h"

#include <cmath>

#include <gtest/gtest.h>

#include "core/error.h"

namespace skjump {
namespace {

TEST(Csv, ReadsNumbersAndMissingValues) {
  const CsvTable table = CsvTable::Parse("# comment\na,b\n1,2.5\n,nan\n", "t.csv");
  EXPECT_EQ(table.rows(), 2u);
  EXPECT_DOUBLE_EQ(table.Number(0, table.Column("b")), 2.5);
  EXPECT_TRUE(std::isnan(table.Number(1, 0)));
  EXPECT_TRUE(std::isnan(table.Number(1, 1)));
}

TEST(Csv, ErrorsNameFileLineAndColumn) {
  const CsvTable table = CsvTable::Parse("a,b\n1,x\n", "t.csv");
  try {
    table.Number(0, 1);
    FAIL();
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("t.csv:line 2, column 'b'"), std::string::npos) << e.what();
  }
  EXPECT_THROW(CsvTable::Parse("a,b\n1\n", "t.csv"), InputError);
  EXPECT_THROW(table.Column("c"), InputError);
}

TEST(Csv, WriterRoundTripsDoubles) {
  CsvWriter writer({"x", "y"});
  writer.AddRow({0.1 + 0.2, std::nan("")});
  const CsvTable table = CsvTable::Parse(writer.ToString(), "mem");
  EXPECT_EQ(table.Number(0, 0), 0.1 + 0.2);
  EXPECT_TRUE(std::isnan(table.Number(0, 1)));
}

}  // namespace
}  // namespace skjump
