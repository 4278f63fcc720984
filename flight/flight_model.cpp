#include "flight/flight_model.h"

#include <cmath>

#include "core/csv.h"
#include "core/data_path.h"
#include "core/error.h"
#include "core/json_file.h"

namespace skjump::flight {

std::vector<std::string> StudyFlightModelIds() { return {"hip_large", "hip_small", "mh", "mh_case_study"}; }

namespace {

CubicSpline ParseKnots(const Json& json, const std::string& file, const std::string& field) {
  if (!json.is_object() || !json.contains("t") || !json.contains("value") || !json.at("t").is_array() ||
      !json.at("value").is_array() || json.at("t").size() != json.at("value").size() || json.at("t").empty())
    throw InputError(file, field, "must be {\"t\": [s...], \"value\": [deg...]} with as many times as values");
  std::vector<double> t, v;
  for (size_t i = 0; i < json.at("t").size(); ++i) {
    if (!json.at("t")[i].is_number() || !json.at("value")[i].is_number())
      throw InputError(file, field + "[" + std::to_string(i) + "]", "must be numbers");
    t.push_back(json.at("t")[i].get<double>());
    v.push_back(json.at("value")[i].get<double>());
    if (t.size() > 1 && !(t.back() > t[t.size() - 2]))
      throw InputError(file, field + ".t", "times must increase");
  }
  return CubicSpline(t, v);
}

}  // namespace

FlightModelSpec LoadFlightModel(const std::string& name_or_path) {
  std::filesystem::path path;
  try {
    path = ResolveDataFile(name_or_path, "flight_models");
  } catch (const InputError&) {
    std::string ids;
    for (const auto& id : StudyFlightModelIds()) ids += (ids.empty() ? "" : ", ") + id;
    throw InputError(name_or_path, "", "is not a flight model file nor one of the study's models",
                     "use one of " + ids + " or a file in the data/flight_models format");
  }
  const std::string file = path.string();
  const Json json = ReadJsonFile(path);
  FlightModelSpec spec;
  spec.id = json.value("id", path.stem().string());
  spec.name = RequireString(json, "name", file);
  spec.thesis_reference_name = json.value("thesis_reference_name", "");
  spec.implied_areas_model = json.value("implied_areas_model", "");
  spec.source = json.value("source", "");
  if (!json.contains("initial_state")) throw InputError(file, "field 'initial_state'", "is missing");
  const Json& init = json.at("initial_state");
  spec.initial = {RequireNumber(init, "CGx", file + " initial_state"), RequireNumber(init, "CGy", file + " initial_state"),
                  RequireNumber(init, "Vx", file + " initial_state"), RequireNumber(init, "Vy", file + " initial_state")};
  if (!json.contains("posture") || !json.at("posture").is_object())
    throw InputError(file, "field 'posture'", "is missing", "give knots for alpha, theta, sigma, lambda, phi");
  for (int v = 0; v < kPostureVariables; ++v) {
    const std::string& name = PostureVariableNames()[v];
    if (!json.at("posture").contains(name)) throw InputError(file, "posture." + name, "is missing");
    spec.posture.variables[v] = ParseKnots(json.at("posture").at(name), file, "posture." + name);
  }
  if (json.contains("reconstruction") && json.at("reconstruction").is_array())
    for (const auto& line : json.at("reconstruction"))
      if (line.is_string()) spec.reconstruction.push_back(line.get<std::string>());
  return spec;
}

MeasuredPosture ReadMeasuredPosture(const std::filesystem::path& path, const MeasuredPostureDefaults& defaults,
                                    double vx_for_distance) {
  const CsvTable csv = CsvTable::Read(path.string());
  const std::string file = path.string();
  MeasuredPosture out;
  const bool has_t = csv.HasColumn("t");
  if (!has_t && !csv.HasColumn("distance"))
    throw InputError(file, "header", "has neither a 't' nor a 'distance' column",
                     "give kinematics.csv (t) or by_distance.csv (distance) from skjump kinematics");
  for (const char* required : {"alpha", "theta"})
    if (!csv.HasColumn(required))
      throw InputError(file, "header", std::string("has no column '") + required + "'",
                       "the posture needs alpha, theta and sigma (or epsilon) per row (skjump kinematics writes them)");
  const bool has_sigma = csv.HasColumn("sigma");
  if (!has_sigma && !csv.HasColumn("epsilon"))
    throw InputError(file, "header", "has neither 'sigma' nor 'epsilon'", "sigma = 180 - epsilon; give one of them");
  out.sigma_source = has_sigma ? "sigma column" : "180 - epsilon";
  const bool has_vx = csv.HasColumn("Vx");
  out.time_source = has_t ? "t column" : (has_vx ? "distance / Vx column" : "distance / " + FormatNumber(vx_for_distance) + " m/s");
  const bool has_lambda = csv.HasColumn("lambda"), has_phi = csv.HasColumn("phi");
  std::array<std::vector<double>, kPostureVariables> t, v;
  std::optional<size_t> first_row;
  for (size_t r = 0; r < csv.rows(); ++r) {
    double time;
    if (has_t) {
      time = csv.Number(r, csv.Column("t"));
    } else {
      const double d = csv.Number(r, csv.Column("distance"));
      const double vx = has_vx ? csv.Number(r, csv.Column("Vx")) : vx_for_distance;
      time = d / (std::isfinite(vx) && vx > 0 ? vx : vx_for_distance);
    }
    if (!std::isfinite(time) || time < -1e-9) continue;
    const double alpha = csv.Number(r, csv.Column("alpha")), theta = csv.Number(r, csv.Column("theta"));
    const double sigma = has_sigma ? csv.Number(r, csv.Column("sigma")) : 180.0 - csv.Number(r, csv.Column("epsilon"));
    if (!std::isfinite(alpha) || !std::isfinite(theta) || !std::isfinite(sigma)) continue;
    if (!t[0].empty() && !(time > t[0].back()))
      throw InputError(file, "line " + std::to_string(csv.LineOf(r)), "times must increase from row to row");
    if (!first_row) first_row = r;
    const double values[3] = {alpha, theta, sigma};
    for (int k = 0; k < 3; ++k) {
      t[k].push_back(time);
      v[k].push_back(values[k]);
    }
    if (has_lambda && std::isfinite(csv.Number(r, csv.Column("lambda")))) {
      t[3].push_back(time);
      v[3].push_back(csv.Number(r, csv.Column("lambda")));
    }
    if (has_phi && std::isfinite(csv.Number(r, csv.Column("phi")))) {
      t[4].push_back(time);
      v[4].push_back(csv.Number(r, csv.Column("phi")));
    }
  }
  if (t[0].empty())
    throw InputError(file, "", "has no row at t >= 0 with alpha, theta and sigma", "the simulation starts at the take-off (t = 0)");
  out.knots = static_cast<int>(t[0].size());
  for (int k = 0; k < 3; ++k) out.posture.variables[k] = CubicSpline(t[k], v[k]);
  if (!t[3].empty()) {
    out.posture.variables[3] = CubicSpline(t[3], v[3]);
    out.lambda_source = "lambda column";
  } else if (defaults.lambda) {
    out.posture.variables[3] = CubicSpline({0.0}, {*defaults.lambda});
    out.lambda_source = "constant " + FormatNumber(*defaults.lambda) + " deg (--lambda)";
  } else {
    out.posture.variables[3] = LoadFlightModel("mh").posture.variables[3];
    out.lambda_source = "the study's lambda series (Schmoelzer et al. 2002, data/flight_models/mh.json)";
  }
  if (!t[4].empty()) {
    out.posture.variables[4] = CubicSpline(t[4], v[4]);
    out.phi_source = "phi column";
  } else {
    out.posture.variables[4] = CubicSpline({0.0}, {defaults.phi});
    out.phi_source = "constant " + FormatNumber(defaults.phi) + " deg";
  }
  // Take-off state from the first flight row when the file has it.
  if (csv.HasColumn("CGx") && csv.HasColumn("CGy") && csv.HasColumn("Vx") && csv.HasColumn("Vy")) {
    const size_t r = *first_row;
    const FlightState s{csv.Number(r, csv.Column("CGx")), csv.Number(r, csv.Column("CGy")), csv.Number(r, csv.Column("Vx")),
                        csv.Number(r, csv.Column("Vy"))};
    if (std::isfinite(s.x) && std::isfinite(s.y) && std::isfinite(s.Vx) && std::isfinite(s.Vy)) out.initial = s;
  }
  return out;
}

}  // namespace skjump::flight
