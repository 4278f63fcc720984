// flight_model.h — one of the study's flight models (5.2.3.c): a take-off state (Table 7) and a
// posture series (Fig. 33), read from data/flight_models/<id>.json; and measured postures read
// from the kinematics outputs (by_distance.csv or kinematics.csv).
#pragma once

#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "flight/flight_equations.h"
#include "flight/posture_series.h"

namespace skjump::flight {

struct FlightModelSpec {
  std::string id;                     ///< "hip_large"
  std::string name;                   ///< "Hip_Large"
  std::string thesis_reference_name;  ///< key in data/thesis_reference.json ("M.H.")
  std::string implied_areas_model;    ///< key in data/aero/thesis_implied_areas.json ("MH")
  std::string source;
  FlightState initial;
  PostureSeries posture;
  std::vector<std::string> reconstruction;
};

/// The ids of the shipped models, in the study's order.
std::vector<std::string> StudyFlightModelIds();

/// `name_or_path`: a file, or an id in data/flight_models ("hip_large", "hip_small", "mh", "mh_case_study").
FlightModelSpec LoadFlightModel(const std::string& name_or_path);

/// Defaults for a measured posture (what the study did where the video gives nothing).
struct MeasuredPostureDefaults {
  std::optional<double> lambda;  ///< constant; without it the study's lambda series (Schmoelzer 2002) from data/flight_models/mh.json
  double phi = 170.0;            ///< the study's constant arm angle
};

/// A measured posture and, when the file has them, the take-off state.
struct MeasuredPosture {
  PostureSeries posture;
  std::optional<FlightState> initial;  ///< from CGx, CGy, Vx, Vy at t = 0 when present
  std::string time_source;             ///< "t column" or "distance / Vx"
  std::string sigma_source;            ///< "sigma column" or "180 - epsilon"
  std::string lambda_source, phi_source;
  int knots = 0;
};

/// Reads by_distance.csv or kinematics.csv (skjump kinematics / analyze): columns t (or distance),
/// alpha, theta, sigma (or epsilon: sigma = 180 - epsilon), optional lambda, phi, CGx, CGy, Vx, Vy.
/// Rows with t < 0 (before the take-off) and rows with an empty alpha/theta/sigma are skipped.
/// Without t, times are distance / Vx (the Vx column, or `vx_for_distance`).
/// Throws InputError naming the file and the missing column.
MeasuredPosture ReadMeasuredPosture(const std::filesystem::path& path, const MeasuredPostureDefaults& defaults,
                                    double vx_for_distance = 25.02);

}  // namespace skjump::flight
