#pragma once
// The end of the in-run (the force-plate hill geometry, e.g. Hakuba K90), read from a data file
// (data/hills/*_takeoff.json). s is the along-track distance before the edge (s = 0 at the edge).
// Pieces are circular arcs or straight lines; slopes are downward inclinations in degrees.
#include <filesystem>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "core/json_file.h"

namespace skjump {

struct InrunPiece {
  std::string kind;  // "arc" or "line"
  std::string name;
  double s_from = 0, s_to = 0;          // s_from > s_to (uphill end first)
  double slope_from = 0, slope_to = 0;  // deg, at s_from and s_to
  double radius = 0;                    // m, arcs only (concave, the in-run's transition)
};

class InrunProfile {
 public:
  static InrunProfile Parse(const Json& json, const std::string& file);
  static InrunProfile Load(const std::filesystem::path& path);

  const std::string& name() const { return name_; }
  const std::vector<InrunPiece>& pieces() const { return pieces_; }
  double plate_start() const { return plate_start_; }  // s where the force plate begins
  double plate_end() const { return plate_end_; }
  // Photocell positions (s) of a protocol, e.g. "experiment_2".
  std::vector<double> Photocells(const std::string& protocol) const;
  double trigger_photocell() const { return trigger_photocell_; }

  // Downward slope at s in degrees. Beyond the uphill end the first piece is continued
  // (for an arc: the same curvature), beyond the edge the last piece.
  double SlopeDeg(double s) const;
  // Radius of curvature at s (infinity on straight parts).
  double Radius(double s) const;
  // The piece index holding s (the continued end pieces outside the profile).
  size_t PieceAt(double s) const;
  // The in-run surface point at s in the world frame (origin at the edge, X forward, Y up).
  Eigen::Vector2d SurfacePoint(double s) const;
  // Unit tangent (pointing down-track, towards the edge) and unit normal (away from the surface).
  Eigen::Vector2d Tangent(double s) const;
  Eigen::Vector2d Normal(double s) const;

 private:
  std::string name_;
  std::vector<InrunPiece> pieces_;
  std::vector<double> photocells_exp1_, photocells_exp2_;
  double plate_start_ = 10, plate_end_ = 0, trigger_photocell_ = 12;
};

}  // namespace skjump
