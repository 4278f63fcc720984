// skjump athlete init: writes an athlete file with the study's equipment list (thesis Table 6)
// for the user to edit to their athlete's own skis, boots, suit and helmet.
#include <cstdio>

#include "apps/commands.h"
#include "core/athlete.h"
#include "core/csv.h"
#include "core/data_path.h"
#include "core/error.h"
#include "core/json_file.h"
#include "core/output_files.h"

namespace skjump::apps {
namespace {

struct AthleteInitOptions {
  std::string file, name;
  double height = 0, body_mass = 0;
  bool force = false;
};

void CheckRange(double value, double low, double high, const std::string& option, const std::string& unit) {
  if (value >= low && value <= high) return;
  throw UsageError(option + " " + FormatNumber(value) + " " + unit + " is outside the human range " + FormatNumber(low) + "-" +
                   FormatNumber(high) + " " + unit + (unit == "m" ? " (give metres, e.g. 1.75)" : " (body without equipment, e.g. 61.6)"));
}

void RunAthleteInit(const AthleteInitOptions& o) {
  CheckRange(o.height, kMinAthleteHeight, kMaxAthleteHeight, "--height", "m");
  CheckRange(o.body_mass, kMinAthleteBodyMass, kMaxAthleteBodyMass, "--body-mass", "kg");
  if (o.name.empty()) throw UsageError("--name must not be empty");
  const std::filesystem::path table6 = DataDirectory() / "equipment" / "thesis_table6.json";
  const Json equipment = ReadJsonFile(table6);
  // The items as in the data file (with their notes), inline so that the user edits them here.
  Json athlete = {{"name", o.name},
                  {"height", o.height},
                  {"body_mass", o.body_mass},
                  {"equipment_note", "the study's equipment (thesis Table 6): edit the masses (kg, both sides together) to this "
                                     "athlete's own, or write \"equipment\": [] for a trial without equipment"},
                  {"equipment", equipment.at("items")}};
  const Athlete parsed = ParseAthlete(athlete, table6.parent_path(), o.file);  // the file reads back
  CheckWritable(o.file, o.force);
  WriteFileAtomically(o.file, DumpJson(athlete), o.force);
  std::printf("wrote %s: %s, %.2f m, %.1f kg body + %.1f kg equipment (%zu items, thesis Table 6) = %.1f kg\n", o.file.c_str(),
              parsed.name.c_str(), parsed.height, parsed.body_mass, parsed.EquipmentMass(), parsed.equipment.size(), parsed.total_mass);
}

}  // namespace

void AddAthleteCommand(CLI::App& app) {
  auto* athlete = app.add_subcommand("athlete", "Athlete files: write one with the study's equipment list to edit");
  athlete->require_subcommand(1);
  auto* cmd = athlete->add_subcommand(
      "init", "Write an athlete file (name, height, body mass) with the study's equipment (thesis Table 6) to edit");
  auto o = std::make_shared<AthleteInitOptions>();
  cmd->add_option("file", o->file, "The athlete file to write (e.g. athlete.json)")->required();
  cmd->add_option("--name", o->name, "The athlete's name (or code)")->required();
  cmd->add_option("--height", o->height, "Height in m (1.2-2.3)")->required();
  cmd->add_option("--body-mass", o->body_mass, "Body mass in kg without equipment (30-150)")->required();
  cmd->add_flag("--force", o->force, "Replace an existing file");
  cmd->callback([o] { RunAthleteInit(*o); });
}

}  // namespace skjump::apps
