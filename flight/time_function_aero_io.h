// time_function_aero_io.h — reading time-function aerodynamic models.
//   - data/aero/thesis_implied_areas.json: {"models": {"Hip_Large": [{"t_from","t_to","S_L","S_D"}, ...], ...}}
//   - a CSV with columns t,S_L,S_D (s, m^2): knots, linear between them, held outside.
#pragma once

#include <filesystem>
#include <string>
#include <vector>

#include "flight/time_function_aero.h"

namespace skjump::flight {

/// The study-implied areas file in the data folder.
std::filesystem::path ThesisImpliedAreasPath();

/// The phases of one flight model ("Hip_Large", "Hip_Small", "MH", "MH_case_study") from the
/// implied-areas file. Throws InputError listing the models in the file.
std::vector<AreaPhase> ReadImpliedAreaPhases(const std::filesystem::path& path, const std::string& model);

/// A t,S_L,S_D CSV.
TimeFunctionAero ReadTimeFunctionCsv(const std::filesystem::path& path);

}  // namespace skjump::flight
