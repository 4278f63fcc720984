#include "flight/aero_model_io.h"

#include <algorithm>
#include <cmath>
#include <set>

#include "core/csv.h"
#include "core/data_path.h"
#include "core/error.h"

namespace skjump::flight {
namespace fs = std::filesystem;

PosturePolynomial ReadCoefficientsCsv(const fs::path& path, const PolynomialDegrees* degrees, int* rows_read) {
  const CsvTable table = CsvTable::Read(path.string());
  static const std::array<const char*, 5> kIndexColumns{"i", "j", "k", "l", "m"};
  std::array<size_t, 5> index_column{};
  for (int v = 0; v < 5; ++v) index_column[v] = table.Column(kIndexColumns[v]);
  const size_t value_column = table.Column("value");
  std::vector<PolynomialTerm> terms;
  PolynomialDegrees found{{0, 0, 0, 0, 0}};
  std::set<std::array<int, 5>> seen;
  for (size_t row = 0; row < table.rows(); ++row) {
    const std::string where = "line " + std::to_string(table.LineOf(row));
    PolynomialTerm term;
    for (int v = 0; v < 5; ++v) {
      const double p = table.Number(row, index_column[v]);
      if (!(p >= 0 && p <= kMaxDegree && p == std::floor(p)))
        throw InputError(path.string(), where, std::string("index ") + kIndexColumns[v] + " must be an integer 0.." +
                                                   std::to_string(kMaxDegree));
      term.powers[v] = static_cast<int>(p);
      found.max[v] = std::max(found.max[v], term.powers[v]);
      if (degrees && term.powers[v] > degrees->max[v])
        throw InputError(path.string(), where,
                         std::string("index ") + kIndexColumns[v] + " = " + std::to_string(term.powers[v]) +
                             " is above the model's degree " + std::to_string(degrees->max[v]),
                         "check the file or the model's \"degrees\"");
    }
    term.value = table.Number(row, value_column);
    if (!std::isfinite(term.value)) throw InputError(path.string(), where, "value is empty or not finite");
    if (!seen.insert(term.powers).second)
      throw InputError(path.string(), where, "the term (i,j,k,l,m) appears twice", "keep one row per term");
    terms.push_back(term);
  }
  if (terms.empty()) throw InputError(path.string(), "", "has no coefficient rows");
  if (rows_read) *rows_read = static_cast<int>(terms.size());
  const PolynomialDegrees use = degrees ? *degrees : found;
  int tail = 1;
  for (int v = 1; v < 5; ++v) tail *= use.max[v] + 1;
  if (tail > kMaxTailTerms) throw InputError(path.string(), "", "has too many terms for this program");
  return PosturePolynomial::FromTerms(use, terms);
}

std::string CoefficientsCsv(const PosturePolynomial& polynomial) {
  CsvWriter writer({"i", "j", "k", "l", "m", "value"});
  for (const auto& term : polynomial.Terms()) {
    writer.AddRow({double(term.powers[0]), double(term.powers[1]), double(term.powers[2]), double(term.powers[3]),
                   double(term.powers[4]), term.value});
  }
  return writer.ToString();
}

std::vector<std::string> AvailableAeroModels() {
  std::vector<std::string> names;
  const fs::path root = DataDirectory() / "aero_models";
  std::error_code ec;
  if (fs::is_directory(root, ec))
    for (const auto& entry : fs::directory_iterator(root, ec))
      if (entry.is_directory()) names.push_back(entry.path().filename().string());
  std::sort(names.begin(), names.end());
  return names;
}

fs::path ResolveAeroModelFolder(const std::string& name_or_path) {
  std::error_code ec;
  if (fs::is_directory(name_or_path, ec)) return name_or_path;
  const fs::path candidate = DataDirectory() / "aero_models" / name_or_path;
  if (fs::is_directory(candidate, ec)) return candidate;
  std::string names;
  for (const auto& name : AvailableAeroModels()) names += (names.empty() ? "" : ", ") + name;
  throw InputError(name_or_path, "", "is neither a model folder nor a model in " + (DataDirectory() / "aero_models").string(),
                   "give a folder with SL/SD/QM_coefficients.csv or one of: " + (names.empty() ? "(none)" : names));
}

namespace {

PostureDomain ParseDomain(const Json& json, const std::string& file) {
  PostureDomain domain = StudyDomain();
  if (json.is_null()) return domain;
  if (!json.is_object()) throw InputError(file, "field 'domain'", "must be an object like {\"alpha\": [-5, 60]}");
  for (auto it = json.begin(); it != json.end(); ++it) {
    const int v = PostureVariableIndex(it.key());
    if (v < 0) throw InputError(file, "domain." + it.key(), "is not a posture variable", "use alpha, theta, sigma, lambda, phi");
    const Json& range = it.value();
    if (!range.is_array() || range.size() != 2 || !range[0].is_number() || !range[1].is_number() ||
        !(range[0].get<double>() < range[1].get<double>()))
      throw InputError(file, "domain." + it.key(), "must be [min, max] with min < max (deg)");
    domain.min[v] = range[0].get<double>();
    domain.max[v] = range[1].get<double>();
  }
  return domain;
}

}  // namespace

LoadedAeroModel LoadAeroModel(const fs::path& folder) {
  LoadedAeroModel loaded;
  loaded.metadata = Json::object();
  loaded.folder = folder;
  const fs::path meta_path = folder / "model.json";
  std::optional<PolynomialDegrees> degrees;
  PostureAeroModel& model = loaded.model;
  model.name = folder.filename().string();
  if (model.name.empty()) model.name = folder.parent_path().filename().string();
  if (fs::is_regular_file(meta_path)) {
    loaded.metadata = ReadJsonFile(meta_path);
    const Json& meta = loaded.metadata;
    const std::string file = meta_path.string();
    if (!meta.is_object()) throw InputError(file, "", "must be a JSON object");
    if (meta.contains("name")) model.name = RequireString(meta, "name", file);
    if (meta.contains("source")) model.source = RequireString(meta, "source", file);
    if (meta.contains("coefficients"))
      loaded.folder = (folder / RequireString(meta, "coefficients", file)).lexically_normal();
    if (meta.contains("angle_unit")) {
      const std::string unit = RequireString(meta, "angle_unit", file);
      if (unit == "deg")
        model.angle_unit = AngleUnit::kDegrees;
      else if (unit == "rad")
        model.angle_unit = AngleUnit::kRadians;
      else
        throw InputError(file, "field 'angle_unit'", "must be \"deg\" or \"rad\", not \"" + unit + "\"");
    }
    if (meta.contains("degrees")) {
      const Json& d = meta.at("degrees");
      if (!d.is_array() || d.size() != 5)
        throw InputError(file, "field 'degrees'", "must be five integers for alpha,theta,sigma,lambda,phi");
      PolynomialDegrees parsed;
      for (int v = 0; v < 5; ++v) {
        if (!d[v].is_number_integer() || d[v].get<int>() < 0 || d[v].get<int>() > kMaxDegree)
          throw InputError(file, "degrees[" + std::to_string(v) + "]", "must be an integer 0.." + std::to_string(kMaxDegree));
        parsed.max[v] = d[v].get<int>();
      }
      degrees = parsed;
    }
    if (meta.contains("domain")) model.domain = ParseDomain(meta.at("domain"), file);
  }
  const fs::path sl = loaded.folder / "SL_coefficients.csv";
  const fs::path sd = loaded.folder / "SD_coefficients.csv";
  const fs::path qm = loaded.folder / "QM_coefficients.csv";
  for (const auto& required : {sl, sd})
    if (!fs::is_regular_file(required))
      throw InputError(required.string(), "", "is missing", "a model folder needs SL_coefficients.csv and SD_coefficients.csv");
  const PolynomialDegrees* use = degrees ? &*degrees : nullptr;
  model.S_L = ReadCoefficientsCsv(sl, use, &loaded.terms_in_files[0]);
  // Without declared degrees the three polynomials share the largest powers found.
  PolynomialDegrees shared = model.S_L.degrees();
  model.S_D = ReadCoefficientsCsv(sd, use, &loaded.terms_in_files[1]);
  if (fs::is_regular_file(qm)) model.Q_M = ReadCoefficientsCsv(qm, use, &loaded.terms_in_files[2]);
  if (!degrees) {
    for (int v = 0; v < 5; ++v) {
      shared.max[v] = std::max(shared.max[v], model.S_D.degrees().max[v]);
      if (model.Q_M) shared.max[v] = std::max(shared.max[v], model.Q_M->degrees().max[v]);
    }
    model.S_L = ReadCoefficientsCsv(sl, &shared, nullptr);
    model.S_D = ReadCoefficientsCsv(sd, &shared, nullptr);
    if (model.Q_M) model.Q_M = ReadCoefficientsCsv(qm, &shared, nullptr);
  }
  return loaded;
}

Json AeroModelJson(const PostureAeroModel& model, const Json& extra) {
  Json json = {{"name", model.name},
               {"source", model.source},
               {"angle_unit", AngleUnitName(model.angle_unit)},
               {"degrees", model.S_L.degrees().max},
               {"terms", model.S_L.degrees().Terms()},
               {"domain", Json::object()}};
  for (int v = 0; v < 5; ++v)
    json["domain"][PostureVariableNames()[v]] = {model.domain.min[v], model.domain.max[v]};
  for (auto it = extra.begin(); it != extra.end(); ++it) json[it.key()] = it.value();
  return json;
}

}  // namespace skjump::flight
