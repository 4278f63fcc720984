#pragma once
// The names of the stored quantities, as in docs/kinematic_quantities.md, docs/force_metrics.md and results.json.
// The schema, the store and the study's metric catalogue are all built from these lists,
// so a name is spelled in one place only; each name's plain words, unit, definition and shown
// precision are in core/quantities.h (quantities_test.cpp checks that every one is there).
#include <array>
#include <string_view>

namespace skjump::study {

// Section 7 quantities of a posture (take-off and every by-distance row).
inline constexpr std::array<std::string_view, 20> kPostureQuantities = {
    "CGx", "CGy", "Vx", "Vy", "V", "beta", "gamma", "alpha", "tau", "kappa",
    "theta", "epsilon", "sigma", "knee", "hip", "thigh", "shank", "foot", "kappa_dot", "tau_dot"};

// Extra columns of a by-distance row (changes since 0 m).
inline constexpr std::array<std::string_view, 3> kByDistanceExtras = {"dVx", "dVy", "DCGy"};

// Section 8 force-plate metrics (experiments 1 and 2).
inline constexpr std::array<std::string_view, 12> kForceMetrics = {
    "Fmax1", "Fmax2", "F2_F1", "Vmax", "DCG_min", "T1", "DCG_0m", "Ts_s", "Ts_t",
    "F_mean_6_0", "Fz_peak", "I_6_0"};

// The by-distance sampling points (m past the edge).
inline constexpr int kMaxDistance = 5;

}  // namespace skjump::study
