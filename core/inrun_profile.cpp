#include "core/inrun_profile.h"

#include <cmath>
#include <limits>
#include <numbers>

#include "core/error.h"

namespace skjump {
namespace {

constexpr double kDegToRad = std::numbers::pi / 180.0;

}  // namespace

InrunProfile InrunProfile::Parse(const Json& json, const std::string& file) {
  InrunProfile profile;
  profile.name_ = json.value("name", file);
  if (!json.contains("profile") || !json.at("profile").is_array() || json.at("profile").empty())
    throw InputError(file, "field 'profile'", "is missing or empty", "list the arcs and lines from the plate start to the edge");
  double previous_end = std::numeric_limits<double>::quiet_NaN();
  for (const Json& entry : json.at("profile")) {
    InrunPiece piece;
    piece.kind = RequireString(entry, "kind", file);
    piece.name = entry.value("name", piece.kind);
    piece.s_from = RequireNumber(entry, "s_from", file);
    piece.s_to = RequireNumber(entry, "s_to", file);
    if (piece.s_from <= piece.s_to)
      throw InputError(file, "piece '" + piece.name + "'", "s_from must be greater than s_to (s counts metres before the edge)");
    if (!std::isnan(previous_end) && std::abs(previous_end - piece.s_from) > 1e-9)
      throw InputError(file, "piece '" + piece.name + "'", "does not start where the previous piece ends");
    previous_end = piece.s_to;
    if (piece.kind == "arc") {
      piece.radius = RequireNumber(entry, "radius", file);
      piece.slope_from = RequireNumber(entry, "slope_from", file);
      piece.slope_to = RequireNumber(entry, "slope_to", file);
      if (piece.radius <= 0) throw InputError(file, "piece '" + piece.name + "'", "radius must be positive");
    } else if (piece.kind == "line") {
      piece.slope_from = piece.slope_to = RequireNumber(entry, "slope", file);
    } else {
      throw InputError(file, "piece '" + piece.name + "'", "unknown kind '" + piece.kind + "'", "use arc or line");
    }
    profile.pieces_.push_back(piece);
  }
  if (std::abs(profile.pieces_.back().s_to) > 1e-9)
    throw InputError(file, "field 'profile'", "must end at the edge (s_to = 0)");
  if (json.contains("force_plate")) {
    profile.plate_start_ = OptionalNumber(json.at("force_plate"), "s_start", profile.pieces_.front().s_from, file);
    profile.plate_end_ = OptionalNumber(json.at("force_plate"), "s_end", 0.0, file);
  } else {
    profile.plate_start_ = profile.pieces_.front().s_from;
  }
  if (json.contains("photocells_s")) {
    const Json& cells = json.at("photocells_s");
    if (cells.contains("experiment_1")) profile.photocells_exp1_ = cells.at("experiment_1").get<std::vector<double>>();
    if (cells.contains("experiment_2")) profile.photocells_exp2_ = cells.at("experiment_2").get<std::vector<double>>();
  }
  profile.trigger_photocell_ = OptionalNumber(json, "camera_trigger_photocell_s", 12.0, file);
  return profile;
}

InrunProfile InrunProfile::Load(const std::filesystem::path& path) { return Parse(ReadJsonFile(path), path.string()); }

std::vector<double> InrunProfile::Photocells(const std::string& protocol) const {
  if (protocol == "experiment_1" || protocol == "exp1") return photocells_exp1_;
  return photocells_exp2_;
}

size_t InrunProfile::PieceAt(double s) const {
  for (size_t i = 0; i < pieces_.size(); ++i)
    if (s > pieces_[i].s_to) return i;
  return pieces_.size() - 1;
}

double InrunProfile::SlopeDeg(double s) const {
  const InrunPiece& piece = pieces_[PieceAt(s)];
  if (piece.kind == "line") return piece.slope_from;
  // On a concave arc the slope falls linearly with track distance: d(slope)/ds = 1/R (rad).
  return piece.slope_to + (s - piece.s_to) / piece.radius / kDegToRad;
}

double InrunProfile::Radius(double s) const {
  const InrunPiece& piece = pieces_[PieceAt(s)];
  return piece.kind == "arc" ? piece.radius : std::numeric_limits<double>::infinity();
}

Eigen::Vector2d InrunProfile::Tangent(double s) const {
  const double slope = SlopeDeg(s) * kDegToRad;
  return {std::cos(slope), -std::sin(slope)};
}

Eigen::Vector2d InrunProfile::Normal(double s) const {
  const double slope = SlopeDeg(s) * kDegToRad;
  return {std::sin(slope), std::cos(slope)};
}

Eigen::Vector2d InrunProfile::SurfacePoint(double s) const {
  if (s <= 0) {  // past the edge: continue the last piece's tangent
    const double slope = pieces_.back().slope_to * kDegToRad;
    return -s * Eigen::Vector2d(std::cos(slope), -std::sin(slope));
  }
  // Walk uphill from the edge piece by piece; within a piece the position is closed-form.
  Eigen::Vector2d point(0, 0);
  for (size_t k = pieces_.size(); k-- > 0;) {
    const InrunPiece& piece = pieces_[k];
    const double upper = k == 0 ? s : std::min(s, piece.s_from);
    if (upper <= piece.s_to) break;
    if (piece.kind == "line") {
      const double slope = piece.slope_from * kDegToRad;
      point += (upper - piece.s_to) * Eigen::Vector2d(-std::cos(slope), std::sin(slope));
    } else {
      const double a0 = SlopeDeg(piece.s_to) * kDegToRad;
      const double a1 = SlopeDeg(upper) * kDegToRad;
      // Going uphill on the concave arc, x falls by R (sin a1 - sin a0), y rises by R (cos a0 - cos a1).
      point += Eigen::Vector2d(-piece.radius * (std::sin(a1) - std::sin(a0)),
                               piece.radius * (std::cos(a0) - std::cos(a1)));
    }
  }
  return point;
}

}  // namespace skjump
