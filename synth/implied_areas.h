#pragma once
// Lift and drag areas of the synthetic flight as functions of the time since take-off: the
// phase-constant areas of data/aero/thesis_implied_areas.json (S_L, S_D that make the study's
// flight equations reproduce its simulated velocities, one set per flight model).
#include <filesystem>
#include <string>
#include <utility>
#include <vector>

#include "flight/time_function_aero.h"

namespace skjump {

// The synthetic flight reads the phases literally (constant areas per phase); the file is read
// by the flight module's reader.
using AreaPhase = flight::AreaPhase;

struct ImpliedAreas {
  std::string model;
  std::vector<AreaPhase> phases;  // in time order, contiguous from t = 0

  // {S_L, S_D} at time t (the first phase before it, the last after it). A time exactly on a
  // phase boundary belongs to the later phase.
  std::pair<double, double> At(double t) const;
  // Phase boundaries inside (0, until), for integrators that must not step across them.
  std::vector<double> Boundaries(double until) const;

  // Reads `model` (e.g. "Hip_Large") with flight::ReadImpliedAreaPhases; the phases must start
  // at t = 0 with positive areas. InputError naming the file otherwise.
  static ImpliedAreas Load(const std::filesystem::path& path, const std::string& model);
};

}  // namespace skjump
