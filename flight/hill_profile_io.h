// hill_profile_io.h — reading landing-hill profiles (data/hills/<name>.json, "pieces" of type
// "cubic" (coefficients_x3_x2_x1_x0), "line" (slope, x_ref, y_ref) or "circle_arc" (R, xc, c)).
#pragma once

#include <filesystem>
#include <string>

#include "flight/hill_profile.h"

namespace skjump::flight {

/// `name_or_path`: a file, or the name of a file in data/hills (e.g. "okurayama_k120").
/// Throws InputError naming the file and the field; a take-off (in-run) file without a landing
/// profile is refused with a pointer to the hills that have one.
HillProfile LoadHillProfile(const std::string& name_or_path);

}  // namespace skjump::flight
