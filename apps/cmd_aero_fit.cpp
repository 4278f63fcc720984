// skjump aero-fit: least-squares fit of the study's polynomial form (thesis eq. 7-9) to a
// wind-tunnel table, optionally densified first as the study did (appendix A.1). Writes a model
// folder usable with `skjump aero --coefficients DIR` and `skjump simulate --aero DIR`.
#include <cmath>
#include <cstdio>
#include <iostream>

#include "apps/commands.h"
#include "core/csv.h"
#include "core/error.h"
#include "core/json_file.h"
#include "core/output_files.h"
#include "flight/aero_fit.h"
#include "flight/aero_model_io.h"
#include "flight/densify.h"
#include "flight/integrity_check.h"
#include "flight/report_html.h"

namespace skjump::apps {
namespace {

using namespace skjump::flight;

std::pair<int, double> ParseDensify(const std::string& text) {
  const auto colon = text.find(':');
  const std::string usage = "--densify '" + text + "': expected VARIABLE:STEP in degrees, e.g. alpha:2.5";
  if (colon == std::string::npos) throw UsageError(usage);
  const int v = PostureVariableIndex(text.substr(0, colon));
  if (v < 0) throw UsageError(usage);
  try {
    size_t used = 0;
    const std::string number = text.substr(colon + 1);
    const double step = std::stod(number, &used);
    if (used != number.size() || !(step > 0)) throw UsageError(usage);
    return {v, step};
  } catch (const std::logic_error&) {
    throw UsageError(usage);
  }
}

}  // namespace

void AddAeroFitCommand(CLI::App& app) {
  auto* cmd = app.add_subcommand(
      "aero-fit",
      "Fit the study's polynomial aerodynamic model (S_L, S_D, Q_M of alpha, theta, sigma, lambda, phi; thesis eq. 7-9) "
      "to a wind-tunnel table by least squares (scaled Legendre basis, Householder QR).\n"
      "Input CSV: alpha,theta,sigma,lambda,phi,S_L,S_D[,Q_M] (deg, m^2, m^3). Writes DIR/SL_coefficients.csv, "
      "SD_coefficients.csv, QM_coefficients.csv, model.json, residuals.csv, residuals.html, integrity.json.");
  struct Options {
    std::string table, out, degrees = "4,5,5,4,1", unit = "deg", name;
    std::vector<std::string> densify;
    bool json = false, force = false;
  };
  auto o = std::make_shared<Options>();
  cmd->add_option("WIND_TUNNEL.csv", o->table, "Wind-tunnel table")->required();
  cmd->add_option("--out", o->out, "Output model folder")->required();
  cmd->add_option("--degrees", o->degrees, "Highest powers of alpha,theta,sigma,lambda,phi")->capture_default_str();
  cmd->add_option("--angle-unit", o->unit, "Unit of the written coefficients' variables: deg (as the study) or rad")
      ->capture_default_str()
      ->check(CLI::IsMember({"deg", "rad"}));
  cmd->add_option("--densify", o->densify,
                  "VARIABLE:STEP, repeatable, applied in order: add interpolated postures along the variable at every "
                  "multiple of STEP between measured values (two values linear, three or more PCHIP), e.g. alpha:2.5");
  cmd->add_option("--name", o->name, "Model name (default: the output folder's name)");
  cmd->add_flag("--json", o->json, "Print the fit summary as JSON");
  cmd->add_flag("--force", o->force, "Replace an existing output folder");
  cmd->callback([o] {
    FitOptions options;
    options.degrees = ParseDegrees(o->degrees);
    options.angle_unit = o->unit == "rad" ? AngleUnit::kRadians : AngleUnit::kDegrees;
    std::vector<std::pair<int, double>> densify;
    for (const auto& d : o->densify) densify.push_back(ParseDensify(d));
    OutputDirectory dir(o->out, o->force);  // refuses an existing folder before the work
    options.name = o->name.empty() ? std::filesystem::path(o->out).filename().string() : o->name;
    if (options.name.empty()) options.name = "fitted";

    WindTunnelTable table = ReadWindTunnelCsv(o->table);
    const size_t measured = table.rows.size();
    for (const auto& [variable, step] : densify) {
      const size_t before = table.rows.size();
      table = DensifyAlong(table, variable, step);
      std::fprintf(stderr, "densified along %s every %g deg: %zu -> %zu postures\n", PostureVariableNames()[variable].c_str(),
                   step, before, table.rows.size());
    }
    std::fprintf(stderr, "fitting %d terms (degrees %s) to %zu postures...\n", options.degrees.Terms(),
                 options.degrees.ToString().c_str(), table.rows.size());
    const AeroFitResult fit = FitAeroModel(table, options);
    const IntegrityReport integrity = CheckIntegrity(fit.model);

    Json stats = Json::array();
    for (const auto& s : fit.stats)
      stats.push_back({{"output", s.output}, {"n", s.n}, {"terms", s.p}, {"R2", s.R2}, {"standard_error", s.standard_error},
                       {"rmse", s.rmse}, {"max_abs_residual", s.max_abs_residual}, {"slope", s.slope},
                       {"expansion_error", s.expansion_error}});
    Json scaling = Json::object();
    for (int v = 0; v < 5; ++v)
      scaling[PostureVariableNames()[v]] = {{"centre", fit.centre[v]}, {"half_range", fit.half_range[v]}};
    Json summary = {{"model", fit.model.name},
                    {"table", o->table},
                    {"postures_measured", measured},
                    {"postures_used", table.rows.size()},
                    {"densify", o->densify},
                    {"degrees", options.degrees.max},
                    {"terms", options.degrees.Terms()},
                    {"angle_unit", AngleUnitName(options.angle_unit)},
                    {"fit", stats},
                    {"qr_diagonal_ratio", fit.diagonal_ratio},
                    {"scaling", scaling},
                    {"integrity", {{"passed", integrity.passed}, {"summary", integrity.Summary()}}},
                    {"out", o->out}};
    PostureAeroModel model = fit.model;
    model.source = "skjump aero-fit of " + o->table;
    dir.Write("SL_coefficients.csv", CoefficientsCsv(model.S_L));
    dir.Write("SD_coefficients.csv", CoefficientsCsv(model.S_D));
    if (model.has_moment()) dir.Write("QM_coefficients.csv", CoefficientsCsv(*model.Q_M));
    dir.Write("model.json", DumpJson(AeroModelJson(model, {{"fit", summary}})));
    // Residuals per posture.
    std::vector<std::string> header{"alpha", "theta", "sigma", "lambda", "phi", "origin", "S_L", "S_L_fit", "S_L_residual",
                                    "S_D", "S_D_fit", "S_D_residual"};
    if (model.has_moment()) header.insert(header.end(), {"Q_M", "Q_M_fit", "Q_M_residual"});
    CsvWriter residuals(header);
    for (size_t r = 0; r < table.rows.size(); ++r) {
      const auto& row = table.rows[r];
      const auto& f = fit.fitted[r];
      const auto a = PostureArray(row.posture);
      std::vector<std::string> cells{FormatNumber(a[0]), FormatNumber(a[1]), FormatNumber(a[2]), FormatNumber(a[3]),
                                     FormatNumber(a[4]), row.origin, FormatNumber(row.S_L), FormatNumber(f.S_L),
                                     FormatNumber(row.S_L - f.S_L), FormatNumber(row.S_D), FormatNumber(f.S_D),
                                     FormatNumber(row.S_D - f.S_D)};
      if (model.has_moment())
        cells.insert(cells.end(), {FormatNumber(row.Q_M), FormatNumber(f.Q_M), FormatNumber(row.Q_M - f.Q_M)});
      residuals.AddTextRow(cells);
    }
    dir.Write("residuals.csv", residuals.ToString());
    dir.Write("residuals.html", FitResidualsHtml("Aerodynamic fit " + model.name + " of " + o->table, table, fit));
    Json integrity_json = {{"passed", integrity.passed}, {"summary", integrity.Summary()}, {"criteria", Json::array()}};
    for (const auto& c : integrity.criteria)
      integrity_json["criteria"].push_back({{"id", c.id}, {"passed", c.passed()}, {"failed_grid", c.failed_grid},
                                            {"failed_typical", c.failed_typical}, {"description", c.description}});
    dir.Write("integrity.json", DumpJson(integrity_json));
    if (!densify.empty()) dir.Write("densified.csv", WindTunnelCsv(table));
    dir.Commit();

    if (o->json) {
      std::cout << DumpJson(summary);
      return;
    }
    std::printf("fitted model '%s': %d terms (degrees %s, angles in %s) to %zu postures (%zu measured)\n",
                model.name.c_str(), options.degrees.Terms(), options.degrees.ToString().c_str(),
                AngleUnitName(options.angle_unit).c_str(), table.rows.size(), measured);
    std::printf("%-5s %10s %16s %12s %12s %8s\n", "", "R^2", "standard error", "RMSE", "max |res|", "slope");
    for (const auto& s : fit.stats)
      std::printf("%-5s %10.6f %16.6f %12.6f %12.6f %8.4f\n", s.output.c_str(), s.R2, s.standard_error, s.rmse,
                  s.max_abs_residual, s.slope);
    std::printf("(the study reports R^2 0.999/0.999/0.997 and standard errors 0.006 m^2, 0.006 m^2, 0.003 m^3)\n");
    std::printf("integrity check of the fitted model: %s\n", integrity.Summary().c_str());
    std::printf("written to %s\n", o->out.c_str());
  });
}

}  // namespace skjump::apps
