// skjump aero: evaluate a posture aerodynamic model (S_L, S_D, Q_M and their partial
// derivatives) and run its integrity check (--check: exit 0 only when the model passes).
#include <cmath>
#include <cstdio>
#include <iostream>
#include <optional>

#include "apps/commands.h"
#include "core/csv.h"
#include "core/error.h"
#include "core/json_file.h"
#include "core/output_files.h"
#include "flight/aero_model_io.h"
#include "flight/integrity_check.h"

namespace skjump::apps {
namespace {

using namespace skjump::flight;

Json PostureJson(const Posture& p) {
  return {{"alpha", p.alpha}, {"theta", p.theta}, {"sigma", p.sigma}, {"lambda", p.lambda}, {"phi", p.phi}};
}

Json NumberOrNull(double v) { return std::isfinite(v) ? Json(v) : Json(nullptr); }

Json FindingJson(const IntegrityFinding& f) {
  return {{"where", f.where}, {"posture", PostureJson(f.posture)}, {"S_L", NumberOrNull(f.values.S_L)},
          {"S_D", NumberOrNull(f.values.S_D)}, {"Q_M", NumberOrNull(f.values.Q_M)}, {"detail", f.detail}};
}

Json IntegrityJson(const IntegrityReport& r) {
  Json json = {{"passed", r.passed}, {"summary", r.Summary()}, {"grid_points", r.grid_points},
               {"typical_points", r.typical_points}, {"criteria", Json::array()}, {"figure37", Json::array()},
               {"typical", Json::array()}};
  for (const auto& c : r.criteria) {
    Json item = {{"id", c.id}, {"description", c.description}, {"passed", c.passed()}, {"checked", c.checked},
                 {"failed_grid", c.failed_grid}, {"failed_typical", c.failed_typical},
                 {"worst_grid", Json::array()}, {"worst_typical", Json::array()}};
    for (const auto& f : c.worst_grid) item["worst_grid"].push_back(FindingJson(f));
    for (const auto& f : c.worst_typical) item["worst_typical"].push_back(FindingJson(f));
    json["criteria"].push_back(item);
  }
  for (const auto& [p, v] : r.figure37)
    json["figure37"].push_back({{"alpha", p.alpha}, {"S_L", v.S_L}, {"S_D", v.S_D}, {"Q_M", NumberOrNull(v.Q_M)}});
  for (const auto& [named, v] : r.typical)
    json["typical"].push_back({{"name", named.name}, {"posture", PostureJson(named.posture)}, {"S_L", v.S_L},
                               {"S_D", v.S_D}, {"Q_M", NumberOrNull(v.Q_M)}});
  return json;
}

void PrintIntegrity(const std::string& model, const IntegrityReport& r) {
  std::printf("integrity check of model '%s': %s\n", model.c_str(), r.passed ? "PASSED" : "FAILED");
  std::printf("  %d grid postures, %d typical-posture evaluations\n", r.grid_points, r.typical_points);
  for (const auto& c : r.criteria) {
    std::printf("  [%s] %s: %s (%d checked; failing: %d grid, %d typical)\n", c.passed() ? " ok " : "FAIL", c.id.c_str(),
                c.description.c_str(), c.checked, c.failed_grid, c.failed_typical);
    auto list = [](const char* scope, const std::vector<IntegrityFinding>& findings) {
      for (const auto& f : findings)
        std::printf("      %-7s %s  (%s)  -> %s\n", scope, DescribePosture(f.posture).c_str(), f.where.c_str(), f.detail.c_str());
    };
    list("typical", c.worst_typical);
    list("grid", c.worst_grid);
  }
  if (!r.figure37.empty()) {
    std::printf("  Fig. 37 posture (theta 75, sigma 70, lambda 0, phi 170; the study shows S_D rising with alpha):\n");
    std::printf("      %7s %10s %10s %12s\n", "alpha", "S_L m^2", "S_D m^2", "Q_M m^3");
    for (const auto& [p, v] : r.figure37) std::printf("      %7.1f %10.4f %10.4f %12.4f\n", p.alpha, v.S_L, v.S_D, v.Q_M);
  }
}

}  // namespace

void AddAeroCommand(CLI::App& app) {
  auto* cmd = app.add_subcommand(
      "aero",
      "Evaluate a posture aerodynamic model (S_L, S_D, Q_M of alpha, theta, sigma, lambda, phi; thesis eq. 7-9) "
      "and check its integrity.\nModels: --model NAME (data/aero_models/NAME, e.g. thesis-printed) or --coefficients DIR "
      "(SL/SD/QM_coefficients.csv, optional model.json).");
  struct Options {
    std::string model, coefficients, postures, out;
    std::optional<double> alpha, theta, sigma, lambda, phi;
    bool check = false, gradient = false, json = false, force = false;
  };
  auto o = std::make_shared<Options>();
  auto* model = cmd->add_option("--model", o->model, "Model name in data/aero_models (e.g. thesis-printed)");
  auto* coefficients = cmd->add_option("--coefficients", o->coefficients, "Folder with SL/SD/QM_coefficients.csv");
  model->excludes(coefficients);
  cmd->add_option("--alpha", o->alpha, "Angle of attack (deg, -5..60)");
  cmd->add_option("--theta", o->theta, "Leg-ski angle (deg, 0..90)");
  cmd->add_option("--sigma", o->sigma, "Hip bending, 180 - epsilon (deg, 0..90)");
  cmd->add_option("--lambda", o->lambda, "Ski opening angle (deg, 0..20)");
  cmd->add_option("--phi", o->phi, "Arm angle (deg, 170..201)");
  cmd->add_flag("--check", o->check, "Run and print the integrity check; exit 0 only when the model passes");
  cmd->add_flag("--gradient", o->gradient, "Also print the partial derivatives (per degree)");
  cmd->add_option("--postures", o->postures, "CSV of postures (alpha,theta,sigma,lambda,phi) to evaluate; needs --out");
  cmd->add_option("--out", o->out, "Output CSV for --postures");
  cmd->add_flag("--json", o->json, "Print the results as JSON");
  cmd->add_flag("--force,--force-model", o->force,
                "Evaluate a model that failed its integrity check (and overwrite --out)");
  cmd->callback([o] {
    if (o->model.empty() && o->coefficients.empty()) throw UsageError("give --model NAME or --coefficients DIR");
    const LoadedAeroModel loaded = LoadAeroModel(ResolveAeroModelFolder(o->model.empty() ? o->coefficients : o->model));
    const PostureAeroModel& m = loaded.model;
    std::fprintf(stderr, "model '%s': %d/%d/%d terms read (S_L/S_D/Q_M), degrees %s, angles in %s\n", m.name.c_str(),
                 loaded.terms_in_files[0], loaded.terms_in_files[1], loaded.terms_in_files[2],
                 m.S_L.degrees().ToString().c_str(), AngleUnitName(m.angle_unit).c_str());
    const IntegrityReport integrity = CheckIntegrity(m);  // whenever a model is loaded
    const bool any_angle = o->alpha || o->theta || o->sigma || o->lambda || o->phi;
    Json out = {{"model", m.name},
                {"source", m.source},
                {"terms", {{"S_L", loaded.terms_in_files[0]}, {"S_D", loaded.terms_in_files[1]}, {"Q_M", loaded.terms_in_files[2]}}},
                {"degrees", m.S_L.degrees().max},
                {"integrity", IntegrityJson(integrity)}};
    if (o->check) {
      if (o->json)
        std::cout << DumpJson(out);
      else
        PrintIntegrity(m.name, integrity);
      if (!integrity.passed)
        throw InputError(loaded.folder.string(), "integrity check", integrity.Summary(),
                         "the model is not physically plausible; use a verified coefficient table");
      return;
    }
    if (!any_angle && o->postures.empty())
      throw UsageError("give a posture (--alpha --theta --sigma --lambda --phi), --postures FILE --out FILE, or --check");
    if (!integrity.passed && !o->force)
      throw InputError(loaded.folder.string(), "integrity check", integrity.Summary(),
                       "run 'skjump aero --model " + m.name + " --check' for the figures; --force evaluates it anyway");
    if (!integrity.passed) std::fprintf(stderr, "WARNING: model '%s' FAILED its integrity check; evaluating as forced\n", m.name.c_str());
    if (!o->postures.empty()) {
      if (o->out.empty()) throw UsageError("--postures needs --out FILE.csv");
      const CsvTable table = CsvTable::Read(o->postures);
      std::array<size_t, 5> columns{};
      for (int v = 0; v < 5; ++v) columns[v] = table.Column(PostureVariableNames()[v]);
      CsvWriter writer({"alpha", "theta", "sigma", "lambda", "phi", "S_L", "S_D", "Q_M"});
      for (size_t r = 0; r < table.rows(); ++r) {
        std::array<double, 5> x{};
        for (int v = 0; v < 5; ++v) x[v] = table.Number(r, columns[v]);
        const Posture p = PostureFromArray(x);
        const AeroCoefficients c = m.Evaluate(p, o->postures + " line " + std::to_string(table.LineOf(r)));
        writer.AddRow({x[0], x[1], x[2], x[3], x[4], c.S_L, c.S_D, c.Q_M});
      }
      WriteFileAtomically(o->out, writer.ToString(), o->force);
      std::fprintf(stderr, "wrote %zu evaluations to %s\n", table.rows(), o->out.c_str());
      if (!any_angle) return;
    }
    if (!(o->alpha && o->theta && o->sigma && o->lambda && o->phi))
      throw UsageError("a posture needs all five angles: --alpha --theta --sigma --lambda --phi (deg)");
    const Posture p{*o->alpha, *o->theta, *o->sigma, *o->lambda, *o->phi};
    const AeroCoefficients c = m.Evaluate(p, "the posture given");
    out["posture"] = PostureJson(p);
    out["S_L"] = c.S_L;
    out["S_D"] = c.S_D;
    out["Q_M"] = NumberOrNull(c.Q_M);
    out["in_domain"] = true;
    out.erase("integrity");
    out["integrity"] = {{"passed", integrity.passed}, {"summary", integrity.Summary()}};
    AeroPartials partials;
    if (o->gradient) {
      partials = m.Partials(p);
      Json g = Json::object();
      for (int v = 0; v < 5; ++v) {
        const std::string& name = PostureVariableNames()[v];
        g["dS_L_d" + name] = partials.dS_L[v];
        g["dS_D_d" + name] = partials.dS_D[v];
        g["dQ_M_d" + name] = NumberOrNull(partials.dQ_M[v]);
      }
      out["partials_per_deg"] = g;
    }
    if (o->json) {
      std::cout << DumpJson(out);
      return;
    }
    std::printf("model %s (integrity %s)\nposture %s (inside the model's domain)\n", m.name.c_str(),
                integrity.passed ? "passed" : "FAILED, forced", DescribePosture(p).c_str());
    std::printf("S_L = %.6f m^2\nS_D = %.6f m^2\n", c.S_L, c.S_D);
    if (std::isfinite(c.Q_M)) std::printf("Q_M = %.6f m^3\n", c.Q_M);
    if (o->gradient) {
      std::printf("%-8s %14s %14s %14s   (per deg)\n", "d/d", "dS_L", "dS_D", "dQ_M");
      for (int v = 0; v < 5; ++v)
        std::printf("%-8s %14.6g %14.6g %14.6g\n", PostureVariableNames()[v].c_str(), partials.dS_L[v], partials.dS_D[v],
                    partials.dQ_M[v]);
    }
  });
}

}  // namespace skjump::apps
