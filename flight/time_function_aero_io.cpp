#include "flight/time_function_aero_io.h"

#include <cmath>

#include "core/csv.h"
#include "core/data_path.h"
#include "core/error.h"
#include "core/json_file.h"

namespace skjump::flight {

std::filesystem::path ThesisImpliedAreasPath() { return DataDirectory() / "aero" / "thesis_implied_areas.json"; }

std::vector<AreaPhase> ReadImpliedAreaPhases(const std::filesystem::path& path, const std::string& model) {
  const Json json = ReadJsonFile(path);
  const std::string file = path.string();
  if (!json.contains("models") || !json.at("models").is_object())
    throw InputError(file, "field 'models'", "is missing", "expected {\"models\": {NAME: [phases]}}");
  const Json& models = json.at("models");
  if (!models.contains(model)) {
    std::string names;
    for (auto it = models.begin(); it != models.end(); ++it) names += (names.empty() ? "" : ", ") + it.key();
    throw InputError(file, "models", "has no model '" + model + "'", "use one of: " + names);
  }
  std::vector<AreaPhase> phases;
  const Json& list = models.at(model);
  if (!list.is_array() || list.empty()) throw InputError(file, "models." + model, "must be a non-empty list of phases");
  for (size_t i = 0; i < list.size(); ++i) {
    const std::string where = file + " models." + model + "[" + std::to_string(i) + "]";
    AreaPhase phase{RequireNumber(list[i], "t_from", where), RequireNumber(list[i], "t_to", where),
                    RequireNumber(list[i], "S_L", where), RequireNumber(list[i], "S_D", where)};
    if (!(phase.t_to > phase.t_from) || (!phases.empty() && std::abs(phase.t_from - phases.back().t_to) > 1e-9))
      throw InputError(file, "models." + model + "[" + std::to_string(i) + "]",
                       "phases must follow each other without gaps (t_from = previous t_to < t_to)");
    phases.push_back(phase);
  }
  return phases;
}

TimeFunctionAero ReadTimeFunctionCsv(const std::filesystem::path& path) {
  const CsvTable csv = CsvTable::Read(path.string());
  for (const char* name : {"t", "S_L", "S_D"})
    if (!csv.HasColumn(name))
      throw InputError(path.string(), "header", std::string("has no column '") + name + "'",
                       "a time-function aero table has columns t,S_L,S_D (s, m^2)");
  std::vector<double> t, lift, drag;
  for (size_t r = 0; r < csv.rows(); ++r) {
    const double a = csv.Number(r, csv.Column("t")), b = csv.Number(r, csv.Column("S_L")),
                 c = csv.Number(r, csv.Column("S_D"));
    if (!std::isfinite(a) || !std::isfinite(b) || !std::isfinite(c))
      throw InputError(path.string(), "line " + std::to_string(csv.LineOf(r)), "has an empty value");
    if (!t.empty() && !(a > t.back()))
      throw InputError(path.string(), "line " + std::to_string(csv.LineOf(r)), "t must increase from row to row");
    t.push_back(a);
    lift.push_back(b);
    drag.push_back(c);
  }
  if (t.empty()) throw InputError(path.string(), "", "has no rows");
  return TimeFunctionAero::Linear(t, lift, drag);
}

}  // namespace skjump::flight
