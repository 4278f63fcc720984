#include "flight/hill_profile_io.h"

#include "core/data_path.h"
#include "core/error.h"
#include "core/json_file.h"

namespace skjump::flight {

HillProfile LoadHillProfile(const std::string& name_or_path) {
  const std::filesystem::path path = ResolveDataFile(name_or_path, "hills");
  const std::string file = path.string();
  const Json json = ReadJsonFile(path);
  if (!json.contains("pieces") || !json.at("pieces").is_array() || json.at("pieces").empty())
    throw InputError(file, "field 'pieces'", "is missing: the file has no landing-hill profile y(x)",
                     "use a landing-hill file such as data/hills/okurayama_k120.json");
  std::vector<HillPiece> pieces;
  const Json& list = json.at("pieces");
  for (size_t i = 0; i < list.size(); ++i) {
    const Json& p = list[i];
    const std::string where = file + " pieces[" + std::to_string(i) + "]";
    HillPiece piece;
    piece.x_min = RequireNumber(p, "x_min", where);
    piece.x_max = RequireNumber(p, "x_max", where);
    const std::string type = RequireString(p, "type", where);
    if (type == "cubic") {
      piece.type = HillPiece::Type::kCubic;
      const Json& c = p.contains("coefficients_x3_x2_x1_x0") ? p.at("coefficients_x3_x2_x1_x0") : Json();
      if (!c.is_array() || c.size() != 4)
        throw InputError(file, "pieces[" + std::to_string(i) + "].coefficients_x3_x2_x1_x0", "must be four numbers");
      piece.c3 = c[0].get<double>();
      piece.c2 = c[1].get<double>();
      piece.c1 = c[2].get<double>();
      piece.c0 = c[3].get<double>();
    } else if (type == "line") {
      piece.type = HillPiece::Type::kLine;
      piece.slope = RequireNumber(p, "slope", where);
      piece.x_ref = RequireNumber(p, "x_ref", where);
      piece.y_ref = RequireNumber(p, "y_ref", where);
    } else if (type == "circle_arc") {
      piece.type = HillPiece::Type::kCircleArc;
      piece.R = RequireNumber(p, "R", where);
      piece.xc = RequireNumber(p, "xc", where);
      piece.c = RequireNumber(p, "c", where);
    } else {
      throw InputError(file, "pieces[" + std::to_string(i) + "].type", "'" + type + "' is not cubic, line or circle_arc");
    }
    pieces.push_back(piece);
  }
  const std::string name = json.contains("name") && json.at("name").is_string() ? json.at("name").get<std::string>()
                                                                                 : path.stem().string();
  try {
    return HillProfile(name, pieces);
  } catch (const std::invalid_argument& e) {
    throw InputError(file, "pieces", e.what(), "pieces must follow each other in increasing x");
  }
}

}  // namespace skjump::flight
