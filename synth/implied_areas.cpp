#include "synth/implied_areas.h"

#include <cmath>

#include "core/error.h"
#include "flight/time_function_aero_io.h"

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
  ImpliedAreas areas;
  areas.model = model;
  areas.phases = flight::ReadImpliedAreaPhases(path, model);
  for (const AreaPhase& phase : areas.phases)
    if (phase.S_L < 0 || phase.S_D <= 0)
      throw InputError(path.string(), "model '" + model + "'", "phases must have positive areas");
  if (std::abs(areas.phases.front().t_from) > 1e-9)
    throw InputError(path.string(), "model '" + model + "'", "phases must start at t = 0 (the take-off)");
  return areas;
}

}  // namespace skjump
