// skjump segments: the segment table (thesis Table 6) for an athlete's height, mass and equipment.
#include <cstdio>
#include <iostream>

#include "apps/commands.h"
#include "core/athlete.h"
#include "core/error.h"
#include "core/json_file.h"
#include "kinematics/segment_model.h"

namespace skjump::apps {

void AddSegmentsCommand(CLI::App& app) {
  auto* cmd = app.add_subcommand("segments", "Print the segment table (Winter 1990 + equipment, thesis Table 6)");
  struct Options {
    double height = 1.75, body_mass = 61.6;
    std::string equipment, athlete;
    bool json = false;
  };
  auto options = std::make_shared<Options>();
  cmd->add_option("--height", options->height, "Height in m")->capture_default_str();
  cmd->add_option("--body-mass", options->body_mass, "Body mass in kg, without equipment")->capture_default_str();
  cmd->add_option("--equipment", options->equipment, "Equipment file (e.g. data/equipment/thesis_table6.json)");
  cmd->add_option("--athlete", options->athlete, "Athlete file instead of --height/--body-mass/--equipment");
  cmd->add_flag("--json", options->json, "Print the table as JSON");
  cmd->callback([options] {
    Athlete athlete;
    if (!options->athlete.empty()) {
      athlete = LoadAthlete(options->athlete);
    } else {
      Json json = {{"name", "model"}, {"height", options->height}, {"body_mass", options->body_mass}};
      // Without --equipment the table is the body's alone (Winter 1990), on purpose.
      json["equipment"] = options->equipment.empty() ? Json::array() : ReadJsonFile(options->equipment);
      try {
        athlete = ParseAthlete(json, ".", "command line");
      } catch (const InputError& e) {  // the athlete's fields are this command's options
        const std::string option = e.where() == "field 'height'" ? "--height" : e.where() == "field 'body_mass'" ? "--body-mass" : "";
        if (option.empty()) throw;
        throw UsageError(option + " " + e.problem() + (e.fix().empty() ? "" : " (" + e.fix() + ")"));
      }
    }
    const auto rows = SegmentTable(AnthropometricTable::Winter1990(), athlete);
    double total = 0;
    for (const auto& row : rows)
      if (row.segment != "HAT") total += row.mass;
    if (options->json) {
      Json out = {{"height", athlete.height}, {"body_mass", athlete.body_mass}, {"total_mass", total}, {"segments", Json::array()}};
      for (const auto& row : rows)
        out["segments"].push_back({{"segment", row.segment}, {"length", row.length}, {"mass", row.mass},
                                   {"equipment_mass", row.equipment_mass}, {"com_from_proximal", row.com_from_proximal}});
      std::cout << DumpJson(out);
      return;
    }
    std::printf("%-10s %9s %9s %12s %14s\n", "segment", "length_m", "mass_kg", "equipment_kg", "com_prox_m");
    for (const auto& row : rows) {
      if (row.segment == "HAT") std::printf("%s\n", "(video model: HAT = trunk + head_neck + arms)");
      std::printf("%-10s %9.3f %9.2f %12.2f %14.3f\n", row.segment.c_str(), row.length, row.mass, row.equipment_mass,
                  row.com_from_proximal);
    }
    std::printf("total mass %.2f kg (body %.2f kg + equipment %.2f kg)\n", total, athlete.body_mass, total - athlete.body_mass);
  });
}

}  // namespace skjump::apps
