#include "core/csv.h"

#include <cmath>
#include <functional>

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


// The same small table in the dialects labs export.
constexpr const char* kPlain = "t,Fa,pc0\n0,600.5,4.9\n0.0005,-1.25e-3,0\n";

void ExpectSameTable(const CsvTable& table) {
  ASSERT_EQ(table.header(), (std::vector<std::string>{"t", "Fa", "pc0"}));
  ASSERT_EQ(table.rows(), 2u);
  EXPECT_EQ(table.Numbers("t"), (std::vector<double>{0, 0.0005}));
  EXPECT_EQ(table.Numbers("Fa"), (std::vector<double>{600.5, -1.25e-3}));
  EXPECT_EQ(table.Numbers("pc0"), (std::vector<double>{4.9, 0}));
}

TEST(CsvDialect, PlainIsComma) {
  const CsvTable table = CsvTable::Parse(kPlain, "plain.csv");
  ExpectSameTable(table);
  EXPECT_TRUE(table.dialect().IsPlain());
  EXPECT_EQ(table.dialect().Describe(), "comma-separated");
}

TEST(CsvDialect, ByteOrderMarkAndCrlf) {
  const CsvTable table = CsvTable::Parse("\xEF\xBB\xBFt,Fa,pc0\r\n0,600.5,4.9\r\n0.0005,-1.25e-3,0\r\n", "excel.csv");
  ExpectSameTable(table);  // the first column is "t", not BOM + "t"
  EXPECT_TRUE(table.dialect().bom);
  EXPECT_TRUE(table.dialect().crlf);
  EXPECT_EQ(table.dialect().Describe(), "comma-separated, UTF-8 BOM, CRLF");
}

TEST(CsvDialect, SemicolonWithDecimalComma) {
  const CsvTable table =
      CsvTable::Parse("\xEF\xBB\xBF# exported\r\nt;Fa;pc0\r\n0;600,5;4,9\r\n0,0005;-1,25E-03;0\r\n", "de.csv");
  ExpectSameTable(table);
  EXPECT_EQ(table.dialect().delimiter, ';');
  EXPECT_TRUE(table.dialect().decimal_comma);
  EXPECT_EQ(table.dialect().Describe(), "semicolon-separated, decimal comma, UTF-8 BOM, CRLF");
}

TEST(CsvDialect, SemicolonWithDecimalPoint) {
  const CsvTable table = CsvTable::Parse("t;Fa;pc0\n0;600.5;4.9\n0.0005;-1.25e-3;0\n", "sc.csv");
  ExpectSameTable(table);
  EXPECT_FALSE(table.dialect().decimal_comma);
  EXPECT_EQ(table.dialect().Describe(), "semicolon-separated");
}

TEST(CsvDialect, TabWithDecimalComma) {
  const CsvTable table = CsvTable::Parse("t\tFa\tpc0\n0\t600,5\t4,9\n0,0005\t-1,25e-3\t0\n", "tab.txt");
  ExpectSameTable(table);
  EXPECT_EQ(table.dialect().delimiter, '\t');
  EXPECT_EQ(table.dialect().Describe(), "tab-separated, decimal comma");
}

TEST(CsvDialect, QuotedCellsKeepTheirDelimiters) {
  const CsvTable table = CsvTable::Parse("label;\"x,y\";u\n\"a;b\";1,5;2\n", "q.csv");
  EXPECT_EQ(table.header()[1], "x,y");
  EXPECT_EQ(table.Cell(0, 0), "a;b");
  EXPECT_DOUBLE_EQ(table.Number(0, 1), 1.5);
}

TEST(CsvDialect, DetectWithoutTable) {
  const CsvDialect dialect = DetectCsvDialect("scorer;DLC;DLC\r\nbodyparts;hip;hip\r\ncoords;x;y\r\n0;1,5;2,5\r\n", "dlc.csv");
  EXPECT_EQ(dialect.delimiter, ';');
  EXPECT_TRUE(dialect.crlf);
  EXPECT_FALSE(dialect.bom);
  // The decimal comma is told from fractional numbers; integers alone say nothing.
  EXPECT_TRUE(dialect.decimal_comma);
  EXPECT_FALSE(DetectCsvDialect("a;b\n1;2\n", "int.csv").decimal_comma);
  EXPECT_EQ(SplitCsvText("\xEF\xBB\xBF" "a\r\nb\n\nc"), (std::vector<std::string>{"a", "b", "", "c"}));
}

std::string MessageOf(const std::function<void()>& f) {
  try {
    f();
  } catch (const InputError& e) {
    return e.what();
  }
  ADD_FAILURE() << "no InputError";
  return "";
}

TEST(CsvDialect, MixedDelimitersInTheHeaderAreRefused) {
  const std::string message = MessageOf([] { CsvTable::Parse("t,Fa;pc0\n0,1;2\n", "mixed.csv"); });
  EXPECT_NE(message.find("mixed.csv:line 1 (the header)"), std::string::npos) << message;
  EXPECT_NE(message.find("mixes delimiters"), std::string::npos) << message;
  EXPECT_THROW(DetectCsvDialect("a\tb;c\n", "m.csv"), InputError);
}

TEST(CsvDialect, MixedDecimalSeparatorsAreRefused) {
  const std::string message = MessageOf([] { CsvTable::Parse("t;Fa\n0,5;600.5\n", "mixed.csv"); });
  EXPECT_NE(message.find("mixes decimal commas (line 2: '0,5') and decimal points (line 2: '600.5')"), std::string::npos)
      << message;
  // A number with a decimal comma in a comma-separated file splits into two cells.
  EXPECT_THROW(CsvTable::Parse("t,Fa\n0,600,5\n", "split.csv"), InputError);
  // Read one by one, a cell with the other separator is named.
  EXPECT_THROW(ParseCsvNumber("1.5", "f.csv", "line 2", true), InputError);
  EXPECT_THROW(ParseCsvNumber("1,5", "f.csv", "line 2", false), InputError);
  EXPECT_DOUBLE_EQ(ParseCsvNumber("-1,5e2", "f.csv", "line 2", true), -150);
}

TEST(CsvDialect, ColumnListsShowInvisibleCharacters) {
  // A BOM inside a header (two exports pasted together), a CR and a no-break space.
  const CsvTable table = CsvTable::Parse("t,\xEF\xBB\xBF" "Fa,pc0\xC2\xA0,x\x01\n1,2,3,4\n", "odd.csv");
  const std::string message = MessageOf([&] { table.Column("Fa"); });
  EXPECT_NE(message.find("(columns: t,\\u{FEFF}Fa,pc0\\u{00A0},x\\x01)"), std::string::npos) << message;
  for (char c : message) EXPECT_TRUE(c >= 0x20 || c == '\n') << message;
  EXPECT_EQ(message.find("\xEF\xBB\xBF"), std::string::npos);
  EXPECT_EQ(VisibleText("a\tb\rc"), "a\\tb\\rc");
}

}  // namespace
}  // namespace skjump
