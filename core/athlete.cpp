#include "core/athlete.h"

#include "core/csv.h"
#include "core/error.h"

namespace skjump {

double Athlete::EquipmentMass() const {
  double mass = 0;
  for (const auto& item : equipment) mass += item.mass;
  return mass;
}

std::vector<EquipmentItem> ParseEquipment(const Json& json, const std::string& file) {
  if (!json.is_array() && !json.is_object())
    throw InputError(file, "field 'equipment'", "must be a list of items (or the name of an equipment file), not " + json.dump(),
                     "see data/equipment/thesis_table6.json");
  const Json& items = json.is_array() ? json : json.value("items", Json());
  if (!items.is_array()) throw InputError(file, "field 'items'", "is missing or not a list", "see data/equipment/thesis_table6.json");
  std::vector<EquipmentItem> equipment;
  for (size_t i = 0; i < items.size(); ++i) {
    const Json& entry = items[i];
    const std::string where = file + " (item " + std::to_string(i + 1) + ")";
    EquipmentItem item;
    item.name = OptionalString(entry, "name", "item " + std::to_string(i + 1), where);
    item.segment = RequireString(entry, "segment", where);
    item.mass = RequireNumber(entry, "mass", where);
    if (item.mass < 0 || item.mass > 30) throw InputError(where, "field 'mass'", "must be between 0 and 30 kg");
    if (entry.contains("length_per_height")) item.length_per_height = RequireNumber(entry, "length_per_height", where);
    if (entry.contains("com_from_proximal")) item.com_from_proximal = RequireNumber(entry, "com_from_proximal", where);
    item.proximal_end = OptionalString(entry, "proximal_end", "", where);
    equipment.push_back(item);
  }
  return equipment;
}

std::vector<EquipmentItem> LoadEquipment(const std::filesystem::path& path) {
  return ParseEquipment(ReadJsonFile(path), path.string());
}

Athlete ParseAthlete(const Json& json, const std::filesystem::path& base_dir, const std::string& file) {
  if (!json.is_object()) throw InputError(file, "athlete", "must be an object with name, height, body_mass");
  Athlete athlete;
  athlete.name = OptionalString(json, "name", "unnamed", file);
  athlete.height = RequireNumber(json, "height", file);
  athlete.body_mass = RequireNumber(json, "body_mass", file);
  if (athlete.height < kMinAthleteHeight || athlete.height > kMaxAthleteHeight)
    throw InputError(file, "field 'height'",
                     "is " + FormatNumber(athlete.height) + ": must be in metres between " + FormatNumber(kMinAthleteHeight) +
                         " and " + FormatNumber(kMaxAthleteHeight) + " (human range)",
                     "give the height in metres, e.g. 1.75");
  if (athlete.body_mass < kMinAthleteBodyMass || athlete.body_mass > kMaxAthleteBodyMass)
    throw InputError(file, "field 'body_mass'",
                     "is " + FormatNumber(athlete.body_mass) + ": must be in kg between " + FormatNumber(kMinAthleteBodyMass) +
                         " and " + FormatNumber(kMaxAthleteBodyMass) + " (human range, without equipment)",
                     "give the body mass in kg without equipment, e.g. 61.6");
  if (!json.contains("equipment") || json.at("equipment").is_null())
    throw InputError(file, "field 'equipment'",
                     "is missing: skis, boots, suit and helmet (about 10 kg) change the segment masses and the forces per kg",
                     "add the equipment list, e.g. run `skjump athlete init FILE --name NAME --height M --body-mass KG` "
                     "for the study's list (thesis Table 6) and edit it, or write \"equipment\": [] for a deliberate "
                     "no-equipment trial");
  const Json& equipment = json.at("equipment");
  if (equipment.is_string()) {
    const std::filesystem::path path = base_dir / RequireString(json, "equipment", file);
    athlete.equipment = LoadEquipment(path);
  } else {
    athlete.equipment = ParseEquipment(equipment, file);
  }
  athlete.equipment_declared_empty = athlete.equipment.empty();
  athlete.total_mass = OptionalNumber(json, "total_mass", athlete.body_mass + athlete.EquipmentMass(), file);
  if (athlete.total_mass < athlete.body_mass)
    throw InputError(file, "field 'total_mass'", "is less than body_mass", "total_mass is the mass with all equipment");
  return athlete;
}

Athlete LoadAthlete(const std::filesystem::path& path) {
  return ParseAthlete(ReadJsonFile(path), path.parent_path(), path.string());
}

Json AthleteToJson(const Athlete& athlete) {
  Json items = Json::array();
  for (const auto& item : athlete.equipment) {
    Json entry = {{"name", item.name}, {"segment", item.segment}, {"mass", item.mass}};
    if (item.length_per_height) entry["length_per_height"] = *item.length_per_height;
    if (item.com_from_proximal) entry["com_from_proximal"] = *item.com_from_proximal;
    if (!item.proximal_end.empty()) entry["proximal_end"] = item.proximal_end;
    items.push_back(entry);
  }
  return {{"name", athlete.name}, {"height", athlete.height}, {"body_mass", athlete.body_mass},
          {"total_mass", athlete.total_mass}, {"equipment", items}};
}

}  // namespace skjump
