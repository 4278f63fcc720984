// hill_profile.h — a landing-hill profile y(x) in the world frame (origin at the take-off edge,
// X forward, Y up), made of pieces as in the study's equation 16 for Okurayama K120
// (thesis 5.2.3.b; data/hills/okurayama_k120.json): cubics, straight lines and circular arcs
// y = -(sqrt(R^2 - (x - xc)^2) - c).
//
// The landing is where the CoG path meets the profile (the study, 5.3.3.c, after Tani 1971 and
// Seo 1999/2004). The jump length is the distance along the profile from its start below the
// edge (x = x_min) to the landing point, and the competition rules measure it in 0.5 m steps,
// rounded down.
#pragma once

#include <string>
#include <vector>

namespace skjump::flight {

struct HillPiece {
  enum class Type { kCubic, kLine, kCircleArc };
  Type type = Type::kLine;
  double x_min = 0.0, x_max = 0.0;   ///< the piece covers (x_min, x_max]
  double c3 = 0, c2 = 0, c1 = 0, c0 = 0;  ///< cubic: y = c3 x^3 + c2 x^2 + c1 x + c0
  double slope = 0, x_ref = 0, y_ref = 0; ///< line: y = y_ref + slope (x - x_ref)
  double R = 0, xc = 0, c = 0;            ///< arc: y = -(sqrt(R^2 - (x - xc)^2) - c)
  double Y(double x) const;
  double Slope(double x) const;  ///< dy/dx
};

class HillProfile {
 public:
  HillProfile() = default;
  /// Pieces in increasing x, each starting where the previous ends. Throws std::invalid_argument otherwise.
  HillProfile(std::string name, std::vector<HillPiece> pieces);

  const std::string& name() const { return name_; }
  const std::vector<HillPiece>& pieces() const { return pieces_; }
  double x_min() const { return pieces_.front().x_min; }
  double x_max() const { return pieces_.back().x_max; }
  /// y(x) for x_min <= x <= x_max (the first piece also at x_min); throws std::out_of_range outside.
  double HeightAt(double x) const;
  double SlopeAt(double x) const;
  /// Length along the profile from x_min to x (m), accurate to about 1e-9 m.
  double ArcLength(double x) const;

 private:
  const HillPiece& PieceAt(double x) const;
  double PieceLength(const HillPiece& piece, double a, double b) const;
  std::string name_;
  std::vector<HillPiece> pieces_;
  std::vector<double> cumulative_;  // length up to the start of each piece
};

/// Rounds a jump length down to the rules' step (0.5 m): 91.8 -> 91.5.
double RoundDownToStep(double distance, double step = 0.5);

}  // namespace skjump::flight
