// aero_model_io.h — reading and writing posture aerodynamic models.
//
// A model is a folder holding
//   SL_coefficients.csv, SD_coefficients.csv [, QM_coefficients.csv]   columns i,j,k,l,m,value
//   model.json (optional): {"name", "source", "angle_unit": "deg"|"rad",
//                           "degrees": [4,5,5,4,1], "domain": {"alpha": [-5, 60], ...},
//                           "coefficients": "<folder of the CSVs, relative to model.json>"}
// Without "degrees" they are the largest powers found in the CSVs; without "domain" the study's.
//
// Named models live in data/aero_models/NAME/ (`--model NAME`); `thesis-printed` is
// data/aero_models/thesis-printed/model.json pointing at the printed tables in data/aero/.
// `--coefficients DIR` reads any folder of the same form.
#pragma once

#include <array>
#include <filesystem>
#include <string>
#include <vector>

#include "core/json_file.h"
#include "flight/aero_model.h"

namespace skjump::flight {

struct LoadedAeroModel {
  PostureAeroModel model;
  std::filesystem::path folder;               ///< where the CSVs were read
  std::array<int, 3> terms_in_files{0, 0, 0};  ///< rows read from the SL, SD, QM files (0: no file)
  Json metadata;                               ///< model.json as read (empty object if none)
};

/// Reads a coefficient CSV. Every (i,j,k,l,m) at most once, within `degrees` when given.
/// Throws InputError naming the file and line.
PosturePolynomial ReadCoefficientsCsv(const std::filesystem::path& path, const PolynomialDegrees* degrees,
                                      int* rows_read = nullptr);
/// The CSV text of a polynomial (every term, 17 significant digits).
std::string CoefficientsCsv(const PosturePolynomial& polynomial);

/// The folder of `name_or_path`: an existing folder as given, else data/aero_models/NAME.
std::filesystem::path ResolveAeroModelFolder(const std::string& name_or_path);
/// Names of the models in data/aero_models/.
std::vector<std::string> AvailableAeroModels();

/// Reads a model folder (see above).
LoadedAeroModel LoadAeroModel(const std::filesystem::path& folder);

/// model.json for a model written by aero-fit; `extra` fields are merged in.
Json AeroModelJson(const PostureAeroModel& model, const Json& extra);

}  // namespace skjump::flight
