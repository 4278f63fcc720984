#include "kinematics/segment_model.h"

#include <algorithm>
#include <cmath>
#include <map>

#include "core/data_path.h"
#include "core/error.h"
#include "core/json_file.h"
#include "core/landmarks.h"

namespace skjump {
namespace {

SegmentParameters ParseSegment(const Json& json, const std::string& file) {
  SegmentParameters segment;
  segment.name = RequireString(json, "name", file);
  segment.mass_fraction = RequireNumber(json, "mass_fraction", file);
  segment.com_from_proximal = RequireNumber(json, "com_from_proximal", file);
  segment.length_per_height = OptionalNumber(json, "length_per_height", 0, file);
  segment.bilateral = json.value("bilateral", false);
  segment.proximal = json.value("proximal", "");
  segment.distal = json.value("distal", "");
  return segment;
}

int LandmarkIndex(const std::string& name) {
  const auto it = std::find(kLandmarkNames.begin(), kLandmarkNames.end(), name);
  return static_cast<int>(it - kLandmarkNames.begin());
}

const EquipmentItem* FindSkis(const Athlete& athlete) {
  for (const auto& item : athlete.equipment)
    if (item.segment == "skis") return &item;
  return nullptr;
}

// Equipment mass per body segment; HAT parts stay separate here.
std::map<std::string, double> EquipmentBySegment(const AnthropometricTable& table, const Athlete& athlete) {
  std::map<std::string, double> by_segment;
  for (const auto& item : athlete.equipment) {
    if (item.segment == "skis") continue;
    bool known = item.segment == "HAT";
    for (const auto& segment : table.segments) known = known || segment.name == item.segment;
    if (!known)
      throw InputError("equipment", "item '" + item.name + "'", "is on unknown segment '" + item.segment + "'",
                       "use skis, foot, shank, thigh, trunk, head_neck, arms or HAT");
    by_segment[item.segment] += item.mass;
  }
  return by_segment;
}

}  // namespace

AnthropometricTable AnthropometricTable::Load(const std::filesystem::path& path) {
  const Json json = ReadJsonFile(path);
  const std::string file = path.string();
  AnthropometricTable table;
  for (const Json& entry : json.at("segments")) table.segments.push_back(ParseSegment(entry, file));
  table.hat = ParseSegment(json.at("hat"), file);
  table.hat_parts = json.at("hat").at("parts").get<std::vector<std::string>>();
  return table;
}

AnthropometricTable AnthropometricTable::Winter1990() {
  return Load(DataDirectory() / "anthropometry" / "winter1990.json");
}

const SegmentParameters& AnthropometricTable::Find(const std::string& name) const {
  for (const auto& segment : segments)
    if (segment.name == name) return segment;
  if (hat.name == name) return hat;
  throw InputError("anthropometric table", "segment '" + name + "'", "is not in the table");
}

std::vector<SegmentRow> SegmentTable(const AnthropometricTable& table, const Athlete& athlete) {
  const auto equipment = EquipmentBySegment(table, athlete);
  std::vector<SegmentRow> rows;
  if (const EquipmentItem* skis = FindSkis(athlete)) {
    SegmentRow row{"skis", skis->length_per_height.value_or(1.46) * athlete.height, skis->mass, skis->mass, 0};
    row.com_from_proximal = skis->com_from_proximal.value_or(row.length / 2);
    rows.push_back(row);
  }
  SegmentRow hat{"HAT", 0, 0, 0, 0};
  for (const auto& segment : table.segments) {
    const double sides = segment.bilateral ? 2.0 : 1.0;
    const auto extra = equipment.find(segment.name);
    SegmentRow row;
    row.segment = segment.name;
    row.length = segment.length_per_height * athlete.height;
    row.equipment_mass = extra == equipment.end() ? 0.0 : extra->second;
    row.mass = sides * segment.mass_fraction * athlete.body_mass + row.equipment_mass;
    row.com_from_proximal = segment.com_from_proximal * row.length;
    rows.push_back(row);
    if (std::find(table.hat_parts.begin(), table.hat_parts.end(), segment.name) != table.hat_parts.end()) {
      hat.mass += row.mass;
      hat.equipment_mass += row.equipment_mass;
    }
  }
  if (const auto extra = equipment.find("HAT"); extra != equipment.end()) {
    hat.mass += extra->second;
    hat.equipment_mass += extra->second;
  }
  const SegmentParameters& trunk = table.Find("trunk");
  hat.length = trunk.length_per_height * athlete.height;
  hat.com_from_proximal = table.hat.com_from_proximal * hat.length;
  rows.push_back(hat);
  return rows;
}

VideoSegmentModel BuildVideoSegmentModel(const AnthropometricTable& table, const Athlete& athlete) {
  const auto rows = SegmentTable(table, athlete);
  auto mass_of = [&](const std::string& name) {
    for (const auto& row : rows)
      if (row.segment == name) return row.mass;
    return 0.0;
  };
  VideoSegmentModel model;
  // The HAT's mass includes its equipment, which sits at the HAT's centre of mass (Winter 0.626).
  model.segments.push_back({"HAT", LandmarkIndex("hip"), LandmarkIndex("shoulder"), mass_of("HAT"), table.hat.com_from_proximal});
  for (const char* name : {"thigh", "shank", "foot"}) {
    const SegmentParameters& segment = table.Find(name);
    model.segments.push_back({name, LandmarkIndex(segment.proximal), LandmarkIndex(segment.distal), mass_of(name),
                              segment.com_from_proximal});
  }
  if (const EquipmentItem* skis = FindSkis(athlete)) {
    const double length = skis->length_per_height.value_or(1.46) * athlete.height;
    const double fraction = skis->com_from_proximal.value_or(length / 2) / length;
    const bool from_tail = skis->proximal_end.empty() || skis->proximal_end == "ski_tail";
    model.segments.push_back({"skis", LandmarkIndex(from_tail ? "ski_tail" : "ski_tip"),
                              LandmarkIndex(from_tail ? "ski_tip" : "ski_tail"), skis->mass, fraction});
  }
  for (const auto& segment : model.segments) model.total_mass += segment.mass;
  return model;
}

Eigen::Vector2d CentreOfGravity(const VideoSegmentModel& model, const std::array<Eigen::Vector2d, 7>& landmarks) {
  Eigen::Vector2d weighted(0, 0);
  for (const auto& segment : model.segments) {
    const Eigen::Vector2d& a = landmarks[segment.proximal];
    const Eigen::Vector2d& b = landmarks[segment.distal];
    weighted += segment.mass * (a + segment.com_fraction * (b - a));
  }
  return weighted / model.total_mass;
}

}  // namespace skjump
