#include "sync/analog_recording.h"

#include <cmath>
#include <filesystem>
#include <fstream>

#include <gtest/gtest.h>

#include "core/error.h"

namespace skjump {
namespace {

// A small recording: n samples at `rate`, Fa = 1000 + k, photocells idle at 5 V.
std::string Text(int n, double rate, const std::string& header = "t,Fa,pc12,pc10,pc6,pc0") {
  std::string text = header + "\n";
  for (int k = 0; k < n; ++k)
    text += FormatNumber(k / rate) + "," + FormatNumber(1000.0 + k) + ",5,5,5," + (k == n / 2 ? "0" : "5") + "\n";
  return text;
}

AnalogRecording Parse(const std::string& text, const AnalogImport& import = {}) {
  return ParseAnalogRecording(CsvTable::Parse(text, "force.csv"), import);
}

std::string MessageOf(const std::function<void()>& f) {
  try {
    f();
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

TEST(AnalogRecording, ReadsTheDefaultColumns) {
  const AnalogRecording r = Parse(Text(100, 2000));
  EXPECT_EQ(r.size(), 100u);
  EXPECT_NEAR(r.sample_rate, 2000, 1e-6);
  EXPECT_DOUBLE_EQ(r.Fa[10], 1010);
  ASSERT_EQ(r.photocell_names.size(), 4u);
  EXPECT_EQ(r.photocell_names[0], "pc12");
  EXPECT_DOUBLE_EQ(r.photocell_s[0], 12);
  EXPECT_DOUBLE_EQ(r.photocell_s[3], 0);
  EXPECT_EQ(r.PhotocellIndex("pc0"), 3);
  EXPECT_EQ(r.PhotocellIndex("pc13"), -1);
  EXPECT_TRUE(r.rate.gaps.empty());
  EXPECT_TRUE(r.warnings.empty());
}

TEST(AnalogRecording, MapsColumnsUnitsAndFactors) {
  AnalogImport import;
  import.columns = {{"t", "time_ms"}, {"Fa", "force_V"}, {"pc0", "edge"}, {"pc6", "six"}};
  import.units = {{"t", "ms"}, {"Fa", "V"}, {"pc0", "mV"}};
  import.factors = {{"Fa", 250.0}};
  const std::string text = "time_ms,force_V,six,edge\n0,2,5,5000\n0.5,4,5,0\n1,6,5,5000\n";
  const AnalogRecording r = Parse(text, import);
  EXPECT_NEAR(r.sample_rate, 2000, 1e-6);
  EXPECT_DOUBLE_EQ(r.Fa[1], 1000);  // 4 V x 250 N/V
  ASSERT_EQ(r.photocell_names.size(), 2u);
  EXPECT_DOUBLE_EQ(r.photocells[static_cast<size_t>(r.PhotocellIndex("pc0"))][1], 0.0);
  EXPECT_DOUBLE_EQ(r.photocells[static_cast<size_t>(r.PhotocellIndex("pc0"))][0], 5.0);  // mV -> V
}

TEST(AnalogRecording, RefusesAForceInVoltsWithoutAFactor) {
  AnalogImport import;
  import.units = {{"Fa", "V"}};
  const std::string message = MessageOf([&] { Parse(Text(50, 2000), import); });
  EXPECT_NE(message.find("force.factors.Fa"), std::string::npos) << message;
  EXPECT_NE(message.find("no calibration factor"), std::string::npos) << message;
}

TEST(AnalogRecording, RefusesUnknownUnitsAndChannels) {
  AnalogImport import;
  import.units = {{"Fa", "lbf"}};
  EXPECT_NE(MessageOf([&] { Parse(Text(50, 2000), import); }).find("unknown force unit"), std::string::npos);
  AnalogImport typo;
  typo.factors = {{"Fz", 2.0}};
  EXPECT_NE(MessageOf([&] { Parse(Text(50, 2000), typo); }).find("'Fz' is not a channel"), std::string::npos);
  AnalogImport missing;
  missing.columns = {{"Fa", "Force"}};
  EXPECT_NE(MessageOf([&] { Parse(Text(50, 2000), missing); }).find("names column 'Force'"), std::string::npos);
}

TEST(AnalogRecording, ChecksTheDeclaredRate) {
  AnalogImport import;
  import.declared_rate = 2000;
  EXPECT_NO_THROW(Parse(Text(50, 2000), import));
  const std::string message = MessageOf([&] { Parse(Text(50, 1000), import); });
  EXPECT_NE(message.find("force.sample_rate"), std::string::npos) << message;
  EXPECT_NE(message.find("1000 Hz"), std::string::npos) << message;
}

TEST(AnalogRecording, BuildsTimeFromTheDeclaredRateWhenThereIsNoTColumn) {
  AnalogImport import;
  import.declared_rate = 1000;
  const AnalogRecording r = Parse("Fa,pc0\n1,5\n2,0\n3,5\n", import);
  EXPECT_DOUBLE_EQ(r.t[2], 0.002);
  EXPECT_THROW(Parse("Fa,pc0\n1,5\n2,0\n3,5\n"), InputError);  // no t and no rate
}

TEST(AnalogRecording, ReportsAndRefusesGapsUnlessFilled) {
  std::string text = "t,Fa,pc0\n";
  for (int k = 0; k < 40; ++k)
    if (k < 20 || k > 24) text += FormatNumber(k * 0.001) + "," + FormatNumber(100.0 * k) + ",5\n";
  const std::string message = MessageOf([&] { Parse(text); });
  EXPECT_NE(message.find("gap"), std::string::npos) << message;
  EXPECT_NE(message.find("5 samples missing"), std::string::npos) << message;
  AnalogImport fill;
  fill.fill_gaps = true;
  const AnalogRecording r = Parse(text, fill);
  ASSERT_EQ(r.size(), 40u);
  EXPECT_NEAR(r.Fa[22], 2200, 1e-9);  // linear across the gap (samples 20-24 removed)
  ASSERT_EQ(r.rate.gaps.size(), 1u);
  EXPECT_EQ(r.rate.gaps[0].missing, 5);
  EXPECT_FALSE(r.warnings.empty());
}

TEST(AnalogRecording, ReportsJitter) {
  std::string text = "t,Fa,pc0\n";
  for (int k = 0; k < 100; ++k) text += FormatNumber(k * 0.0005 + (k % 2 ? 0.0001 : 0)) + ",1,5\n";
  const AnalogRecording r = Parse(text);
  EXPECT_NEAR(r.rate.max_jitter, 0.0001, 2e-6);  // steps of 0.6 and 0.4 ms
  ASSERT_EQ(r.warnings.size(), 1u);
  EXPECT_NE(r.warnings[0].find("jitter"), std::string::npos);
}

TEST(AnalogRecording, RefusesTimeGoingBackwardsAndEmptyCells) {
  EXPECT_NE(MessageOf([&] { Parse("t,Fa,pc0\n0,1,5\n0.001,1,5\n0.001,1,5\n"); }).find("does not increase"), std::string::npos);
  EXPECT_NE(MessageOf([&] { Parse("t,Fa,pc0\n0,1,5\n0.001,,5\n0.002,1,5\n"); }).find("missing samples"), std::string::npos);
  EXPECT_NE(MessageOf([&] { Parse("t,Fa,pc0\n0,1,5\n0.001,1,5\n0.002,1,\n"); }).find("truncated"), std::string::npos);
}

TEST(AnalogRecording, NamesATruncatedLastLine) {
  const auto path = std::filesystem::temp_directory_path() / ("skjump_truncated_" + std::to_string(::getpid()) + ".csv");
  {
    std::ofstream out(path);
    out << Text(30, 2000) << "0.015,1030.2,5";  // cut off mid-line, no newline
  }
  const std::string message = MessageOf([&] { ReadAnalogRecording(path.string(), {}); });
  std::filesystem::remove(path);
  EXPECT_NE(message.find("truncated"), std::string::npos) << message;
  EXPECT_NE(message.find("line 32"), std::string::npos) << message;
}

// The same recording as a German spreadsheet exports it: ';', decimal commas, BOM, CRLF.
std::string EuropeanText(const std::string& text) {
  std::string out = "\xEF\xBB\xBF";
  for (char c : text) out += c == ',' ? std::string(";") : c == '.' ? std::string(",") : c == '\n' ? std::string("\r\n") : std::string(1, c);
  return out;
}

TEST(AnalogRecording, ReadsAndStatesTheFileDialect) {
  const AnalogRecording plain = Parse(Text(40, 2000));
  const AnalogRecording european = Parse(EuropeanText(Text(40, 2000)));
  EXPECT_EQ(plain.dialect.Describe(), "comma-separated");
  EXPECT_EQ(european.dialect.Describe(), "semicolon-separated, decimal comma, UTF-8 BOM, CRLF");
  EXPECT_EQ(european.t, plain.t);
  EXPECT_EQ(european.Fa, plain.Fa);
  EXPECT_EQ(european.photocells, plain.photocells);
  // A truncated last line is found with the file's own delimiter.
  const auto path = std::filesystem::temp_directory_path() / ("skjump_truncated_eu_" + std::to_string(::getpid()) + ".csv");
  {
    std::ofstream out(path, std::ios::binary);
    out << EuropeanText(Text(30, 2000) + "0.015,1030.2,5");
  }
  const std::string message = MessageOf([&] { ReadAnalogRecording(path.string(), {}); });
  std::filesystem::remove(path);
  EXPECT_NE(message.find("line 32 (the last): has 3 of the header's 6 cells"), std::string::npos) << message;
}

TEST(AnalogRecording, RateCheckFindsTheRate) {
  std::vector<double> t;
  for (int k = 0; k < 1000; ++k) t.push_back(0.25 + k / 1000.0);
  const RateCheck check = CheckRate(t);
  EXPECT_NEAR(check.sample_rate, 1000, 1e-6);
  EXPECT_LT(check.max_jitter, 1e-12);
  EXPECT_TRUE(check.gaps.empty());
}

TEST(AnalogRecording, PhotocellNames) {
  EXPECT_EQ(PhotocellName(0), "pc0");
  EXPECT_EQ(PhotocellName(12), "pc12");
  EXPECT_EQ(PhotocellName(6.2), "pc6.2");
}

}  // namespace
}  // namespace skjump
