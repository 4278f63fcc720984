// skjump simulate: the study's early-flight simulation (thesis 5.2.3, eq. 10-15) from the
// take-off to the landing on the hill profile, for one of the study's four flight models or a
// measured posture, with the time-function or a posture aerodynamic model.
#include <cmath>
#include <cstdio>
#include <iostream>
#include <optional>

#include "apps/commands.h"
#include "core/csv.h"
#include "core/data_path.h"
#include "core/error.h"
#include "core/json_file.h"
#include "core/output_files.h"
#include "flight/aero_model_io.h"
#include "flight/flight_model.h"
#include "flight/flight_simulator.h"
#include "flight/hill_profile_io.h"
#include "flight/integrity_check.h"
#include "flight/report_html.h"
#include "flight/time_function_aero_io.h"

namespace skjump::apps {
namespace {

using namespace skjump::flight;

std::string Fixed(double v, int digits) {
  char buffer[48];
  std::snprintf(buffer, sizeof buffer, "%.*f", digits, v);
  return buffer;
}

Json NumberOrNull(double v) { return std::isfinite(v) ? Json(v) : Json(nullptr); }

std::string TrajectoryCsv(const Trajectory& tr, const std::optional<PostureSeries>& posture) {
  std::vector<std::string> header{"t", "CGx", "CGy", "DCGx", "DCGy", "Vx", "Vy", "V", "beta", "S_L", "S_D", "Q_M", "L", "D"};
  if (posture) header.insert(header.end(), {"alpha", "theta", "sigma", "lambda", "phi"});
  CsvWriter writer(header);
  for (const auto& p : tr.points) {
    std::vector<double> row{p.t, p.CGx, p.CGy, p.DCGx, p.DCGy, p.Vx, p.Vy, p.V, p.beta, p.S_L, p.S_D, p.Q_M, p.L, p.D};
    if (posture) {
      const Posture q = p.has_posture ? p.posture : posture->At(p.t);
      row.insert(row.end(), {q.alpha, q.theta, q.sigma, q.lambda, q.phi});
    }
    writer.AddRow(row);
  }
  return writer.ToString();
}

}  // namespace

void AddSimulateCommand(CLI::App& app) {
  auto* cmd = app.add_subcommand(
      "simulate",
      "Simulate the early flight to the landing (thesis 5.2.3, eq. 10-15: planar CoG, gravity, lift, drag, RK4).\n"
      "Flight: --model hip_large|hip_small|mh|mh_case_study (Table 7, Fig. 33) or --posture FILE (by_distance.csv or "
      "kinematics.csv). Aerodynamics: --aero thesis-implied (default with --model; areas as functions of time derived "
      "from the study's results), thesis-implied-steps (the same read as constant steps), a posture model NAME or DIR "
      "(data/aero_models, skjump aero-fit), or a t,S_L,S_D CSV.");
  struct Options {
    std::string model, posture, aero, hill = "okurayama_k120", out, report;
    std::vector<std::string> what_if;
    double step = 0.01, mass = kStudyMass, rho = kStudyRho, g = kStudyGravity;
    std::optional<double> lambda, phi, cgx, cgy, vx, vy;
    bool json = false, force = false, force_model = false;
  };
  auto o = std::make_shared<Options>();
  auto* model = cmd->add_option("--model", o->model, "One of the study's flight models: hip_large, hip_small, mh, mh_case_study (or a file)");
  auto* posture = cmd->add_option("--posture", o->posture, "Measured posture: by_distance.csv or kinematics.csv (t or distance, alpha, theta, sigma or epsilon[, lambda, phi])");
  model->excludes(posture);
  cmd->add_option("--aero", o->aero, "thesis-implied | thesis-implied-steps | posture model NAME or DIR | t,S_L,S_D CSV");
  cmd->add_option("--hill", o->hill, "Landing-hill profile (data/hills)")->capture_default_str();
  cmd->add_option("--out", o->out, "Per-step output CSV (t, CGx, CGy, DCGx, DCGy, Vx, Vy, V, beta, S_L, S_D, Q_M, L, D[, posture])")->required();
  cmd->add_option("--report", o->report, "HTML page with stick pictures every 0.1 s (Fig. 47) and the flight path");
  cmd->add_option("--what-if", o->what_if, "VARIABLE=OFFSET added to the posture over the whole flight, e.g. sigma=-5 (repeatable; posture models)");
  cmd->add_option("--step", o->step, "RK4 step (s)")->capture_default_str()->check(CLI::Range(1e-5, 0.05));
  cmd->add_option("--lambda", o->lambda, "Constant lambda (deg) for --posture files without it (default: the study's series)");
  cmd->add_option("--phi", o->phi, "Constant phi (deg) for --posture files without it (default 170, as the study)");
  cmd->add_option("--cgx", o->cgx, "Take-off CGx (m), overrides the model / file");
  cmd->add_option("--cgy", o->cgy, "Take-off CGy (m)");
  cmd->add_option("--vx", o->vx, "Take-off Vx (m/s)");
  cmd->add_option("--vy", o->vy, "Take-off Vy (m/s)");
  cmd->add_option("--mass", o->mass, "Total mass with equipment (kg)")->capture_default_str()->check(CLI::PositiveNumber);
  cmd->add_option("--rho", o->rho, "Air density (kg/m^3)")->capture_default_str()->check(CLI::PositiveNumber);
  cmd->add_flag("--json", o->json, "Print the summary as JSON");
  cmd->add_flag("--force", o->force, "Overwrite existing output files");
  cmd->add_flag("--force-model", o->force_model, "Simulate with a posture model that failed its integrity check");
  cmd->callback([o] {
    if (o->model.empty() && o->posture.empty()) throw UsageError("give --model hip_large|hip_small|mh|mh_case_study or --posture FILE");
    CheckOutputs({o->out, o->report}, o->force);

    // Flight: initial state and posture series.
    std::optional<FlightModelSpec> spec;
    std::optional<MeasuredPosture> measured;
    PostureSeries series;
    FlightState initial{0.40, 0.74, 25.02, -2.32};
    std::string initial_source = "Table 7 (M.H.)";
    if (!o->model.empty()) {
      spec = LoadFlightModel(o->model);
      series = spec->posture;
      initial = spec->initial;
      initial_source = "Table 7 (" + spec->name + ")";
    } else {
      MeasuredPostureDefaults defaults;
      defaults.lambda = o->lambda;
      if (o->phi) defaults.phi = *o->phi;
      measured = ReadMeasuredPosture(o->posture, defaults, o->vx.value_or(25.02));
      series = measured->posture;
      if (measured->initial) {
        initial = *measured->initial;
        initial_source = o->posture + " (first row at t >= 0)";
      } else {
        std::fprintf(stderr, "note: %s has no CGx, CGy, Vx, Vy; the take-off state is Table 7's M.H. values unless given (--cgx --cgy --vx --vy)\n",
                     o->posture.c_str());
      }
    }
    if (o->cgx) initial.x = *o->cgx;
    if (o->cgy) initial.y = *o->cgy;
    if (o->vx) initial.Vx = *o->vx;
    if (o->vy) initial.Vy = *o->vy;
    if (o->cgx || o->cgy || o->vx || o->vy) initial_source += ", overridden by options";
    for (const auto& text : o->what_if) {
      const auto [variable, offset] = ParseWhatIf(text);
      series.offsets[variable] += offset;
    }

    // Aerodynamics.
    std::string aero_name = o->aero.empty() ? (spec ? "thesis-implied" : "") : o->aero;
    if (aero_name.empty())
      throw UsageError("--posture needs a posture aerodynamic model: --aero NAME or DIR (e.g. a folder made by skjump aero-fit); "
                       "the thesis-implied areas are functions of time for the study's four flight models only");
    AeroAtTime aero;
    std::string aero_description;
    bool posture_aero = false;
    std::optional<IntegrityReport> integrity;
    if (aero_name == "thesis-implied" || aero_name == "thesis-implied-steps") {
      if (!spec || spec->implied_areas_model.empty())
        throw UsageError("--aero " + aero_name + " exists only for the study's four flight models (--model ...); "
                         "a measured posture needs a posture model (--aero NAME)");
      const auto reading = aero_name == "thesis-implied" ? PhaseReading::kPhaseMeans : PhaseReading::kSteps;
      aero = TimeFunctionAeroAt(TimeFunctionAero::FromPhases(ReadImpliedAreaPhases(ThesisImpliedAreasPath(), spec->implied_areas_model), reading));
      aero_description = aero_name + " (data/aero/thesis_implied_areas.json, " + spec->implied_areas_model +
                         (reading == PhaseReading::kPhaseMeans ? ", phase values as means of a continuous piecewise-linear S(t))" : ", constant per phase)");
    } else if (aero_name.size() > 4 && aero_name.substr(aero_name.size() - 4) == ".csv") {
      aero = TimeFunctionAeroAt(ReadTimeFunctionCsv(aero_name));
      aero_description = aero_name + " (S_L(t), S_D(t) table)";
    } else {
      const LoadedAeroModel loaded = LoadAeroModel(ResolveAeroModelFolder(aero_name));
      integrity = CheckIntegrity(loaded.model);
      if (!integrity->passed) {
        if (!o->force_model)
          throw InputError(loaded.folder.string(), "integrity check", integrity->Summary(),
                           "the model is refused for simulation (run skjump aero --model " + loaded.model.name +
                               " --check for the figures); --force-model uses it anyway");
        std::fprintf(stderr, "WARNING: aerodynamic model '%s' FAILED its integrity check; simulating as forced\n",
                     loaded.model.name.c_str());
      }
      aero = PostureAeroAt(loaded.model, series);
      posture_aero = true;
      aero_description = "posture model " + loaded.model.name + " (" + loaded.folder.string() + ")";
    }
    if (!o->what_if.empty() && !posture_aero)
      throw UsageError("--what-if changes the posture, which only a posture aerodynamic model (--aero NAME) turns into areas");

    const HillProfile hill = LoadHillProfile(o->hill);
    SimulationOptions options;
    options.step = o->step;
    options.mass = o->mass;
    options.rho = o->rho;
    options.g = kStudyGravity;
    const Trajectory tr = SimulateFlight(initial, aero, hill, options);
    // Convergence check: the same flight with a ten times smaller step.
    SimulationOptions fine = options;
    fine.step = o->step / 10.0;
    const Trajectory reference = SimulateFlight(initial, aero, hill, fine);
    const double landing_difference = std::hypot(tr.landing.x - reference.landing.x, tr.landing.y - reference.landing.y);
    const double distance_difference = tr.landing.distance - reference.landing.distance;
    if (landing_difference > 0.001)
      std::fprintf(stderr, "WARNING: the landing moves by %.4f m with a ten times smaller step; use a smaller --step\n",
                   landing_difference);

    // The study's values for comparison.
    Json thesis = nullptr;
    if (spec && !spec->thesis_reference_name.empty() && !posture_aero) {
      const Json ref = ReadJsonFile(DataDirectory() / "thesis_reference.json").at("experiment4_chapter5");
      const std::string& n = spec->thesis_reference_name;
      thesis = Json::object();
      for (const auto& [t, key] : std::vector<std::pair<std::string, std::string>>{{"0.2", "t0.2_s"}, {"0.6", "t0.6_s"}, {"1.0", "t1.0_s"}}) {
        const Json& r = ref.at("simulation_results").at(key);
        thesis[t] = {{"DCGx", r.at("DCGx").at(n).at("value")}, {"DCGy", r.at("DCGy").at(n).at("value")},
                     {"Vx", r.at("Vx").at(n).at("value")}, {"Vy", r.at("Vy").at(n).at("value")}};
      }
      thesis["distance"] = ref.at("final_distance_m").at(n).at("value");
      thesis["distance_rounded"] = ref.at("final_distance_rule_rounded_m").at("value").at(n);
    } else if (spec && !spec->thesis_reference_name.empty()) {
      const Json ref = ReadJsonFile(DataDirectory() / "thesis_reference.json").at("experiment4_chapter5");
      thesis = {{"distance", ref.at("final_distance_m").at(spec->thesis_reference_name).at("value")}};
    }

    Json at = Json::object();
    for (double t : {0.2, 0.6, 1.0}) {
      if (t >= tr.landing.t) continue;
      const TrajectoryPoint& p = tr.At(t);
      at[Fixed(t, 1)] = {{"t", t}, {"CGx", p.CGx}, {"CGy", p.CGy}, {"DCGx", p.DCGx}, {"DCGy", p.DCGy}, {"Vx", p.Vx},
                         {"Vy", p.Vy}, {"V", p.V}, {"beta", p.beta}, {"S_L", p.S_L}, {"S_D", p.S_D}, {"Q_M", NumberOrNull(p.Q_M)}};
    }
    Json offsets = Json::object();
    for (int v = 0; v < kPostureVariables; ++v)
      if (series.offsets[v] != 0) offsets[PostureVariableNames()[v]] = series.offsets[v];
    Json summary = {
        {"flight", spec ? spec->name : o->posture},
        {"aero", aero_description},
        {"hill", hill.name()},
        {"step", o->step},
        {"mass", o->mass},
        {"rho", o->rho},
        {"g", kStudyGravity},
        {"initial", {{"CGx", initial.x}, {"CGy", initial.y}, {"Vx", initial.Vx}, {"Vy", initial.Vy},
                     {"beta", std::atan2(initial.Vy, initial.Vx) * 180.0 / M_PI}, {"source", initial_source}}},
        {"what_if", offsets},
        {"at", at},
        {"landing", {{"t", tr.landing.t}, {"x", tr.landing.x}, {"y", tr.landing.y}, {"Vx", tr.landing.Vx},
                     {"Vy", tr.landing.Vy}, {"distance", tr.landing.distance}, {"distance_rounded", tr.landing.distance_rounded}}},
        {"convergence", {{"reference_step", fine.step}, {"landing_difference_m", landing_difference},
                         {"distance_difference_m", distance_difference}}},
        {"thesis", thesis},
        {"out", o->out}};
    if (integrity) summary["integrity"] = {{"passed", integrity->passed}, {"summary", integrity->Summary()}};
    if (measured)
      summary["posture_file"] = {{"knots", measured->knots}, {"time", measured->time_source}, {"sigma", measured->sigma_source},
                                 {"lambda", measured->lambda_source}, {"phi", measured->phi_source}};

    const std::optional<PostureSeries> drawn = series;
    std::string report_html;  // built before anything is written (it needs the plotting libraries)
    if (!o->report.empty()) {
      SimulationReport report;
      report.title = "Flight simulation: " + (spec ? spec->name : o->posture);
      report.trajectory = &tr;
      report.hill = &hill;
      report.posture = drawn;
      report.summary = {{"aerodynamics", aero_description},
                        {"hill", hill.name()},
                        {"take-off state", "CGx " + Fixed(initial.x, 3) + " m, CGy " + Fixed(initial.y, 3) + " m, Vx " +
                                               Fixed(initial.Vx, 2) + " m/s, Vy " + Fixed(initial.Vy, 2) + " m/s (" + initial_source + ")"},
                        {"landing", "t " + Fixed(tr.landing.t, 3) + " s at x " + Fixed(tr.landing.x, 2) + " m, y " +
                                        Fixed(tr.landing.y, 2) + " m"},
                        {"distance", Fixed(tr.landing.distance, 2) + " m along the profile, " +
                                         Fixed(tr.landing.distance_rounded, 1) + " m by the rules"},
                        {"RK4 step", Fixed(o->step, 4) + " s (landing moves " + Fixed(landing_difference * 1000, 3) +
                                         " mm with a ten times smaller step)"}};
      if (!offsets.empty()) report.summary.push_back({"what-if", offsets.dump()});
      report.comparison.push_back({"t (s)", "DCGx (m)", "DCGy (m)", "Vx (m/s)", "Vy (m/s)", "study DCGx", "study DCGy", "study Vx", "study Vy"});
      for (auto it = at.begin(); it != at.end(); ++it) {
        std::vector<std::string> row{it.key(), Fixed(it.value()["DCGx"], 3), Fixed(it.value()["DCGy"], 3),
                                     Fixed(it.value()["Vx"], 3), Fixed(it.value()["Vy"], 3)};
        if (thesis.is_object() && thesis.contains(it.key()))
          for (const char* k : {"DCGx", "DCGy", "Vx", "Vy"}) row.push_back(Fixed(thesis[it.key()][k].get<double>(), 2));
        report.comparison.push_back(row);
      }
      if (thesis.is_object() && thesis.contains("distance"))
        report.notes.push_back("The study's distance for this model: " + Fixed(thesis["distance"].get<double>(), 1) +
                               " m (its posture regression model after 1.0 s; the stand-in time-function model holds "
                               "the areas reached at 1.0 s).");
      if (spec)
        for (const auto& line : spec->reconstruction) report.notes.push_back("Posture reconstruction: " + line);
      report_html = SimulationReportHtml(report);
    }
    OutputFiles outputs(o->force);
    outputs.Add(o->out, TrajectoryCsv(tr, drawn));
    if (!o->report.empty()) outputs.Add(o->report, report_html);
    outputs.Commit();

    if (o->json) {
      std::cout << DumpJson(summary);
      return;
    }
    std::printf("flight %s, aerodynamics %s, hill %s\n", (spec ? spec->name : o->posture).c_str(), aero_description.c_str(),
                hill.name().c_str());
    std::printf("%6s %9s %9s %9s %9s %9s %9s\n", "t (s)", "DCGx (m)", "DCGy (m)", "Vx (m/s)", "Vy (m/s)", "S_L", "S_D");
    for (auto it = at.begin(); it != at.end(); ++it) {
      const Json& p = it.value();
      std::printf("%6s %9.3f %9.3f %9.3f %9.3f %9.4f %9.4f", it.key().c_str(), p["DCGx"].get<double>(), p["DCGy"].get<double>(),
                  p["Vx"].get<double>(), p["Vy"].get<double>(), p["S_L"].get<double>(), p["S_D"].get<double>());
      if (thesis.is_object() && thesis.contains(it.key()))
        std::printf("   study: %.2f %.2f %.2f %.2f", thesis[it.key()]["DCGx"].get<double>(), thesis[it.key()]["DCGy"].get<double>(),
                    thesis[it.key()]["Vx"].get<double>(), thesis[it.key()]["Vy"].get<double>());
      std::printf("\n");
    }
    std::printf("landing at t %.3f s, x %.2f m, y %.2f m: distance %.2f m along the profile, %.1f m by the rules",
                tr.landing.t, tr.landing.x, tr.landing.y, tr.landing.distance, tr.landing.distance_rounded);
    if (thesis.is_object() && thesis.contains("distance")) std::printf(" (study: %.1f m)", thesis["distance"].get<double>());
    std::printf("\nconvergence: the landing moves %.4f mm with step %.4g s\n", landing_difference * 1000, fine.step);
    std::printf("written: %s%s%s\n", o->out.c_str(), o->report.empty() ? "" : ", ", o->report.c_str());
  });
}

}  // namespace skjump::apps
