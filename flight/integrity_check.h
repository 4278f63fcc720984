// integrity_check.h — is a posture aerodynamic model physically plausible before it is trusted?
//
// Run whenever a model is loaded. The model is evaluated over a grid of its domain and over
// typical early- and stable-flight postures (the study's knots of 5.4.3.a, the take-off postures
// of chapter 4, Fig. 37's posture, Fig. 49's postures, a stable V-style posture). It fails when
//   - drag is negative anywhere (grid or typical postures),
//   - |S_L| or |S_D| exceeds 2 m^2, or |Q_M| exceeds 2 m^3, anywhere,
//   - at a typical posture S_L or S_D lies outside the plausible range (README of data/aero:
//     jumper-ski areas lie between about 0 and 1 m^2; we allow S_D 0.05..1.2, S_L -0.5..1.2),
//   - drag falls with the angle of attack at a typical posture: along alpha 0..45 deg in 5 deg
//     steps S_D must not drop by more than 0.02 m^2 per step (the study's figures show S_D rising
//     with alpha, e.g. Fig. 37),
//   - a value is not finite.
// The report lists, per criterion, the number of failing postures and the worst ones.
#pragma once

#include <string>
#include <vector>

#include "flight/aero_model.h"

namespace skjump::flight {

struct IntegrityLimits {
  double max_abs_area = 2.0;          ///< m^2, S_L and S_D anywhere
  double max_abs_moment = 2.0;        ///< m^3, Q_M anywhere
  double min_drag = 0.0;              ///< m^2, S_D anywhere
  double typical_drag_min = 0.05;     ///< m^2
  double typical_drag_max = 1.2;      ///< m^2
  double typical_lift_min = -0.5;     ///< m^2
  double typical_lift_max = 1.2;      ///< m^2
  double alpha_sweep_from = 0.0;      ///< deg
  double alpha_sweep_to = 45.0;       ///< deg
  double alpha_sweep_step = 5.0;      ///< deg
  double max_drag_drop = 0.02;        ///< m^2 per alpha step
  int worst_listed = 5;               ///< postures listed per criterion and scope
};

/// A typical posture with a name saying where it comes from.
struct NamedPosture {
  std::string name;
  Posture posture;
};

/// Typical early- and stable-flight postures used by the check (each within the study's domain).
std::vector<NamedPosture> TypicalFlightPostures();

/// The posture of Fig. 37 (theta 75, sigma 70, lambda 0, phi 170) swept over alpha -5..45.
std::vector<Posture> Figure37Sweep();

struct IntegrityFinding {
  std::string where;   ///< "grid", a typical posture's name, or "Fig. 37 sweep"
  Posture posture;
  AeroCoefficients values;
  double severity = 0; ///< how far beyond the limit (m^2 or m^3), for ranking
  std::string detail;  ///< e.g. "S_D = -0.1523 m^2 < 0"
};

struct IntegrityCriterion {
  std::string id;           ///< "negative_drag", "area_bound", "moment_bound", "typical_range", "drag_falls_with_alpha", "not_finite"
  std::string description;
  int checked = 0;          ///< postures (or alpha steps) checked
  int failed_grid = 0;
  int failed_typical = 0;
  std::vector<IntegrityFinding> worst_grid;     ///< most severe first
  std::vector<IntegrityFinding> worst_typical;  ///< most severe first
  bool passed() const { return failed_grid == 0 && failed_typical == 0; }
};

struct IntegrityReport {
  bool passed = false;
  int grid_points = 0;
  int typical_points = 0;
  std::vector<IntegrityCriterion> criteria;
  /// Values along Fig. 37's posture (alpha -5..45), shown with the verdict.
  std::vector<std::pair<Posture, AeroCoefficients>> figure37;
  /// Values at the typical postures (alpha as listed).
  std::vector<std::pair<NamedPosture, AeroCoefficients>> typical;
  /// One line: "PASSED" or "FAILED: negative drag at 123 postures (worst S_D = ... at ...); ..."
  std::string Summary() const;
};

/// Evaluates the model over the grid (alpha every 5 deg, theta and sigma every 10 deg, lambda
/// every 5 deg, phi at both ends and the middle of its domain, clipped to the model's domain) and
/// the typical postures inside the model's domain.
IntegrityReport CheckIntegrity(const PostureAeroModel& model, const IntegrityLimits& limits = {});

}  // namespace skjump::flight
