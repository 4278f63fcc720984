#include "kinematics/segment_model.h"

#include <gtest/gtest.h>

#include "core/data_path.h"
#include "core/error.h"
#include "core/json_file.h"

namespace skjump {
namespace {

Athlete Table6Athlete() {
  Athlete athlete;
  athlete.height = 1.75;
  athlete.body_mass = 61.6;
  athlete.equipment = LoadEquipment(DataDirectory() / "equipment" / "thesis_table6.json");
  athlete.total_mass = athlete.body_mass + athlete.EquipmentMass();
  return athlete;
}

TEST(SegmentModel, ReproducesThesisTable6) {
  const Json expected = ReadJsonFile(DataDirectory() / "equipment" / "thesis_table6.json").at("expected_table6");
  const auto rows = SegmentTable(AnthropometricTable::Winter1990(), Table6Athlete());
  double total = 0;
  for (const auto& row : rows)
    if (row.segment != "HAT") total += row.mass;
  EXPECT_NEAR(total, 72.1, 0.1);
  for (const Json& want : expected) {
    const std::string name = want["segment"].get<std::string>();
    const auto it = std::find_if(rows.begin(), rows.end(), [&](const SegmentRow& r) { return r.segment == name; });
    ASSERT_NE(it, rows.end()) << want["segment"];
    EXPECT_NEAR(it->mass, want["mass"].get<double>(), 0.1) << it->segment;
    EXPECT_NEAR(it->length, want["length"].get<double>(), 0.01) << it->segment;
    EXPECT_NEAR(it->com_from_proximal, want["com_from_proximal"].get<double>(), 0.01) << it->segment;
  }
}

TEST(SegmentModel, HatIsTrunkHeadAndArms) {
  const auto rows = SegmentTable(AnthropometricTable::Winter1990(), Table6Athlete());
  double parts = 0, hat = 0;
  for (const auto& row : rows) {
    if (row.segment == "trunk" || row.segment == "head_neck" || row.segment == "arms") parts += row.mass;
    if (row.segment == "HAT") hat = row.mass;
  }
  EXPECT_NEAR(hat, parts, 1e-12);
  // Winter's HAT fraction 0.678 of body mass plus the 1.6 kg of suit, helmet and gloves.
  EXPECT_NEAR(hat, 0.678 * 61.6 + 1.6, 0.01);
}

TEST(SegmentModel, CentreOfGravityIsMassWeighted) {
  const VideoSegmentModel model = BuildVideoSegmentModel(AnthropometricTable::Winter1990(), Table6Athlete());
  EXPECT_NEAR(model.total_mass, 72.1, 0.1);
  // All landmarks at one point: the CoG is that point.
  std::array<Eigen::Vector2d, 7> same;
  same.fill(Eigen::Vector2d(1.5, -2.0));
  EXPECT_NEAR((CentreOfGravity(model, same) - Eigen::Vector2d(1.5, -2.0)).norm(), 0, 1e-12);
  // Moving only the ski tip by 1 m moves the CoG by the skis' share times the CoM fraction.
  std::array<Eigen::Vector2d, 7> moved = same;
  moved[5] += Eigen::Vector2d(1.0, 0);
  const double expected = 6.1 * (1.08 / (1.46 * 1.75)) / model.total_mass;
  EXPECT_NEAR(CentreOfGravity(model, moved).x() - 1.5, expected, 1e-12);
}

TEST(SegmentModel, RejectsEquipmentOnUnknownSegment) {
  Athlete athlete = Table6Athlete();
  athlete.equipment.push_back({"backpack", "back", 1.0, {}, {}, ""});
  EXPECT_THROW(SegmentTable(AnthropometricTable::Winter1990(), athlete), InputError);
}

}  // namespace
}  // namespace skjump
