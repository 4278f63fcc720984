#pragma once
// The athlete and the equipment carried (docs/segment_model.md, docs/file_formats.md §2).
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "core/json_file.h"

namespace skjump {

// One item of equipment, attached to a segment of the model. Its mass sits at the segment's
// centre of mass unless it is a segment of its own (the skis), which then has a length
// (length_per_height x height) and a centre-of-mass distance from `proximal_end`.
struct EquipmentItem {
  std::string name;
  std::string segment;  // skis, foot, shank, thigh, trunk, head_neck, arms
  double mass = 0;      // kg, both sides together
  std::optional<double> length_per_height;
  std::optional<double> com_from_proximal;  // m
  std::string proximal_end;                 // e.g. ski_tail
};

// Human ranges an athlete file must keep to: a value outside is a unit slip (cm, lb) or a typo.
inline constexpr double kMinAthleteHeight = 1.2, kMaxAthleteHeight = 2.3;       // m
inline constexpr double kMinAthleteBodyMass = 30, kMaxAthleteBodyMass = 150;   // kg

struct Athlete {
  std::string name;
  double height = 0;      // m
  double body_mass = 0;   // kg, without equipment
  double total_mass = 0;  // kg, with all equipment as weighed (body_mass + equipment when not given)
  std::vector<EquipmentItem> equipment;
  // The file says "equipment": [] (or names an equipment file with no items): a deliberate
  // trial without skis, boots or suit. Segment masses are then the body's alone; quality
  // checks should say so.
  bool equipment_declared_empty = false;

  double EquipmentMass() const;
};

// The equipment file format: {"items": [...]} (or a bare list). `file` names it in errors.
std::vector<EquipmentItem> ParseEquipment(const Json& json, const std::string& file);
std::vector<EquipmentItem> LoadEquipment(const std::filesystem::path& path);

// An athlete object; `equipment` may be a list or a file name relative to `base_dir` and is
// required (the equipment is about 10 kg on the segments, docs/segment_model.md §3): a file without it is refused
// naming the fix (`skjump athlete init`, or "equipment": [] for a deliberate no-equipment
// trial). Validates ranges (height 1.2-2.3 m, body mass 30-150 kg, total >= body).
Athlete ParseAthlete(const Json& json, const std::filesystem::path& base_dir, const std::string& file);
Athlete LoadAthlete(const std::filesystem::path& path);
Json AthleteToJson(const Athlete& athlete);

}  // namespace skjump
