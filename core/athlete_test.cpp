#include "core/athlete.h"

#include <string>

#include <gtest/gtest.h>

#include "core/error.h"

namespace skjump {
namespace {

Json Table6Athlete() {
  return {{"name", "K.F."}, {"height", 1.75}, {"body_mass", 61.6}, {"equipment", "thesis_table6.json"}};
}

const std::string kEquipmentDir = std::string(SKJUMP_SOURCE_DIR) + "/data/equipment";

std::string ErrorOf(const Json& json) {
  try {
    ParseAthlete(json, kEquipmentDir, "athlete.json");
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

TEST(Athlete, Table6EquipmentIsTheStudys) {
  const Athlete athlete = ParseAthlete(Table6Athlete(), kEquipmentDir, "athlete.json");
  EXPECT_EQ(athlete.equipment.size(), 7u);
  EXPECT_NEAR(athlete.EquipmentMass(), 10.5, 1e-12);  // 72.1 kg in all for a 61.6 kg body
  EXPECT_NEAR(athlete.total_mass, 72.1, 1e-12);
  EXPECT_FALSE(athlete.equipment_declared_empty);
}

TEST(Athlete, MissingEquipmentIsRefusedWithTheFix) {
  Json json = Table6Athlete();
  json.erase("equipment");
  const std::string message = ErrorOf(json);
  EXPECT_NE(message.find("athlete.json:field 'equipment'"), std::string::npos) << message;
  EXPECT_NE(message.find("skjump athlete init"), std::string::npos) << message;
  EXPECT_NE(message.find("\"equipment\": []"), std::string::npos) << message;
  json["equipment"] = nullptr;
  EXPECT_NE(ErrorOf(json).find("field 'equipment'"), std::string::npos);
}

TEST(Athlete, EmptyEquipmentIsADeliberateChoice) {
  Json json = Table6Athlete();
  json["equipment"] = Json::array();
  const Athlete athlete = ParseAthlete(json, kEquipmentDir, "athlete.json");
  EXPECT_TRUE(athlete.equipment_declared_empty);
  EXPECT_EQ(athlete.total_mass, 61.6);
  // Written back (trial.json in results) it stays deliberate.
  EXPECT_TRUE(ParseAthlete(AthleteToJson(athlete), ".", "again.json").equipment_declared_empty);
}

TEST(Athlete, HumanRanges) {
  for (const auto& [field, value] : std::vector<std::pair<std::string, double>>{
           {"height", 1.19}, {"height", 2.31}, {"height", 175}, {"body_mass", 29.9}, {"body_mass", 150.1}}) {
    Json json = Table6Athlete();
    json[field] = value;
    const std::string message = ErrorOf(json);
    EXPECT_NE(message.find("field '" + field + "'"), std::string::npos) << field << " " << value << ": " << message;
    EXPECT_NE(message.find("human range"), std::string::npos) << message;
  }
  for (const auto& [field, value] : std::vector<std::pair<std::string, double>>{
           {"height", 1.2}, {"height", 2.3}, {"body_mass", 30}, {"body_mass", 150}}) {
    Json json = Table6Athlete();
    json[field] = value;
    EXPECT_EQ(ErrorOf(json), "") << field << " " << value;
  }
}

}  // namespace
}  // namespace skjump
