#include "flight/hill_profile.h"

#include <cmath>
#include <stdexcept>

namespace skjump::flight {

double HillPiece::Y(double x) const {
  switch (type) {
    case Type::kCubic: return ((c3 * x + c2) * x + c1) * x + c0;
    case Type::kLine: return y_ref + slope * (x - x_ref);
    case Type::kCircleArc: return -(std::sqrt(R * R - (x - xc) * (x - xc)) - c);
  }
  return NAN;
}

double HillPiece::Slope(double x) const {
  switch (type) {
    case Type::kCubic: return (3 * c3 * x + 2 * c2) * x + c1;
    case Type::kLine: return slope;
    case Type::kCircleArc: return (x - xc) / std::sqrt(R * R - (x - xc) * (x - xc));
  }
  return NAN;
}

HillProfile::HillProfile(std::string name, std::vector<HillPiece> pieces)
    : name_(std::move(name)), pieces_(std::move(pieces)) {
  if (pieces_.empty()) throw std::invalid_argument("HillProfile: no pieces");
  for (size_t i = 0; i < pieces_.size(); ++i) {
    if (!(pieces_[i].x_max > pieces_[i].x_min)) throw std::invalid_argument("HillProfile: empty piece");
    if (i > 0 && std::abs(pieces_[i].x_min - pieces_[i - 1].x_max) > 1e-9)
      throw std::invalid_argument("HillProfile: pieces must follow each other");
    if (pieces_[i].type == HillPiece::Type::kCircleArc &&
        (std::abs(pieces_[i].x_min - pieces_[i].xc) > pieces_[i].R || std::abs(pieces_[i].x_max - pieces_[i].xc) > pieces_[i].R))
      throw std::invalid_argument("HillProfile: arc piece reaches beyond its circle");
  }
  cumulative_.push_back(0.0);
  for (const auto& piece : pieces_) cumulative_.push_back(cumulative_.back() + PieceLength(piece, piece.x_min, piece.x_max));
}

const HillPiece& HillProfile::PieceAt(double x) const {
  if (!(x >= x_min() - 1e-12 && x <= x_max() + 1e-12)) throw std::out_of_range("HillProfile: x outside the profile");
  for (const auto& piece : pieces_)
    if (x <= piece.x_max) return piece;
  return pieces_.back();
}

double HillProfile::HeightAt(double x) const { return PieceAt(x).Y(x); }
double HillProfile::SlopeAt(double x) const { return PieceAt(x).Slope(x); }

double HillProfile::PieceLength(const HillPiece& piece, double a, double b) const {
  if (b <= a) return 0.0;
  if (piece.type == HillPiece::Type::kLine) return (b - a) * std::sqrt(1 + piece.slope * piece.slope);
  if (piece.type == HillPiece::Type::kCircleArc) {
    // Arc length of a circle between two abscissae: R * (difference of the angles).
    return piece.R * std::abs(std::asin((b - piece.xc) / piece.R) - std::asin((a - piece.xc) / piece.R));
  }
  // Cubic: composite 10-point Gauss-Legendre on 1 m sub-intervals (the integrand is smooth).
  static const double xg[5] = {0.1488743389816312, 0.4333953941292472, 0.6794095682990244, 0.8650633666889845,
                               0.9739065285171717};
  static const double wg[5] = {0.2955242247147529, 0.2692667193099963, 0.2190863625159820, 0.1494513491505806,
                               0.0666713443086881};
  const int parts = std::max(1, static_cast<int>(std::ceil(b - a)));
  double total = 0;
  for (int p = 0; p < parts; ++p) {
    const double lo = a + (b - a) * p / parts, hi = a + (b - a) * (p + 1) / parts;
    const double mid = 0.5 * (lo + hi), half = 0.5 * (hi - lo);
    for (int g = 0; g < 5; ++g)
      for (int sign : {-1, 1}) {
        const double s = piece.Slope(mid + sign * half * xg[g]);
        total += wg[g] * half * std::sqrt(1 + s * s);
      }
  }
  return total;
}

double HillProfile::ArcLength(double x) const {
  if (!(x >= x_min() - 1e-12 && x <= x_max() + 1e-12)) throw std::out_of_range("HillProfile: x outside the profile");
  for (size_t i = 0; i < pieces_.size(); ++i)
    if (x <= pieces_[i].x_max || i + 1 == pieces_.size())
      return cumulative_[i] + PieceLength(pieces_[i], pieces_[i].x_min, x);
  return cumulative_.back();
}

double RoundDownToStep(double distance, double step) {
  // A small tolerance so that 91.5 computed as 91.4999999999 still counts as 91.5.
  return std::floor(distance / step + 1e-9) * step;
}

}  // namespace skjump::flight
