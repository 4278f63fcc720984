#include "core/export_table.h"

#include <cmath>
#include <filesystem>
#include <fstream>

#include <gtest/gtest.h>
#include <unistd.h>

#include "core/csv.h"
#include "core/error.h"
#include "core/quantity_columns.h"

namespace skjump {
namespace {

ExportTable Sample() {
  ExportTable table;
  table.name = "posture";
  table.columns = {{"trial", "", -1}, QuantityColumn("tau"), QuantityColumn("Vx"), QuantityColumn("CGx"), QuantityColumn("frame")};
  table.rows = {{std::string("jump; \"A\", 1"), 74.3449, 23.4567, 0.38149, 123.8153},
                {std::string("B"), -0.04, std::nan(""), 1.0, 7.0}};
  return table;
}

TEST(QuantityColumns, UnitsAndRoundingBySpecName) {
  EXPECT_EQ(QuantityColumn("epsilon").unit, "deg");
  EXPECT_EQ(QuantityColumn("epsilon").decimals, 1);
  EXPECT_EQ(QuantityColumn("Vy").decimals, 2);
  EXPECT_EQ(QuantityColumn("Fmax2").unit, "N/kg");
  EXPECT_EQ(QuantityColumn("ankle_x").unit, "m");
  EXPECT_EQ(QuantityColumn("ankle_x").decimals, 3);
  // Interval bounds take their quantity's unit and rounding.
  EXPECT_EQ(QuantityColumn("tau_lo").unit, "deg");
  EXPECT_EQ(QuantityColumn("tau_hi").name, "tau_hi");
  EXPECT_EQ(QuantityColumn("unknown").decimals, -1);
}

TEST(ExportTable, PlainCsvRoundsAndHasAUnitsRow) {
  EXPECT_EQ(ExportCsvText(Sample(), CsvStyle::kPlain),
            "trial,tau,Vx,CGx,frame\n"
            "# units,deg,m/s,m,\n"
            "\"jump; \"\"A\"\", 1\",74.3,23.46,0.381,123.82\n"
            "B,0.0,,1.000,7.00\n");  // no "-0.0"
  // skjump's reader skips the units row as a comment.
  const CsvTable back = CsvTable::Parse(ExportCsvText(Sample(), CsvStyle::kPlain), "t.csv");
  EXPECT_EQ(back.rows(), 2u);
  EXPECT_DOUBLE_EQ(back.Number(0, back.Column("tau")), 74.3);
}

TEST(ExportTable, ExcelDeHasSemicolonsDecimalCommasCrlfAndBom) {
  const std::string text = ExportCsvText(Sample(), CsvStyle::kExcelDe);
  EXPECT_EQ(text,
            "\xEF\xBB\xBFtrial;tau;Vx;CGx;frame\r\n"
            "# units;deg;m/s;m;\r\n"
            "\"jump; \"\"A\"\", 1\";74,3;23,46;0,381;123,82\r\n"
            "B;0,0;;1,000;7,00\r\n");
  const CsvTable back = CsvTable::Parse(text, "de.csv");
  EXPECT_TRUE(back.dialect().decimal_comma);
  EXPECT_EQ(back.dialect().delimiter, ';');
  EXPECT_DOUBLE_EQ(back.Number(0, back.Column("Vx")), 23.46);
}

TEST(ExportTable, ConvertsAnyPlainCsv) {
  EXPECT_EQ(ConvertCsvText("a,b\n1.5,2\n# note, here\n", CsvStyle::kPlain), "a,b\n1.5,2\n# note, here\n");
  EXPECT_EQ(ConvertCsvText("a,b,c\n1.5,2,-3e-05\n\"x,y\",1e5,\n", CsvStyle::kExcelDe),
            "\xEF\xBB\xBF" "a;b;c\r\n1,5;2;-3e-05\r\n\"x,y\";1e5;\r\n");
  EXPECT_THROW(ParseCsvStyle("excel"), UsageError);
  EXPECT_EQ(ParseCsvStyle("excel-de"), CsvStyle::kExcelDe);
}

TEST(ExportTable, XlsxWorkbookIsAZip) {
  const auto path = std::filesystem::temp_directory_path() / ("export_" + std::to_string(::getpid()) + ".xlsx");
  WriteXlsxWorkbook({Sample(), Sample()}, path);
  std::ifstream in(path, std::ios::binary);
  char magic[2] = {0, 0};
  in.read(magic, 2);
  EXPECT_EQ(std::string(magic, 2), "PK");
  std::filesystem::remove(path);
  EXPECT_EQ(SheetName("posture", {"posture"}), "posture_2");
}

}  // namespace
}  // namespace skjump
