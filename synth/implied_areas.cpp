#include "synth/implied_areas.h"

#include <cmath>

#include "core/error.h"
#include "core/json_file.h"

namespace skjump {

std::pair<double, double> ImpliedAreas::At(double t) const {
  for (const auto& phase : phases)
    if (t < phase.t_to) return {phase.S_L, phase.S_D};
  return {phases.back().S_L, phases.back().S_D};
}

std::vector<double> ImpliedAreas::Boundaries(double until) const {
  std::vector<double> out;
  for (const auto& phase : phases)
    if (phase.t_to > 0 && phase.t_to < until) out.push_back(phase.t_to);
  return out;
}

ImpliedAreas ImpliedAreas::Load(const std::filesystem::path& path, const std::string& model) {
  const Json json = ReadJsonFile(path);
  const std::string file = path.string();
  if (!json.contains("models") || !json.at("models").contains(model))
    throw InputError(file, "field 'models'", "has no model '" + model + "'", "use Hip_Large, Hip_Small or MH");
  ImpliedAreas areas;
  areas.model = model;
  double previous_end = 0;
  for (const Json& entry : json.at("models").at(model)) {
    AreaPhase phase;
    phase.t_from = RequireNumber(entry, "t_from", file);
    phase.t_to = RequireNumber(entry, "t_to", file);
    phase.S_L = RequireNumber(entry, "S_L", file);
    phase.S_D = RequireNumber(entry, "S_D", file);
    if (std::abs(phase.t_from - previous_end) > 1e-9 || phase.t_to <= phase.t_from || phase.S_L < 0 || phase.S_D <= 0)
      throw InputError(file, "model '" + model + "'", "phases must be contiguous from t = 0 with positive areas");
    previous_end = phase.t_to;
    areas.phases.push_back(phase);
  }
  if (areas.phases.empty()) throw InputError(file, "model '" + model + "'", "has no phases");
  return areas;
}

}  // namespace skjump
