// aero_fit.h — least-squares fit of the study's polynomial form (equations 7-9) to a wind-tunnel
// table, as the study did for its 4857 postures (thesis 5.2.2, 5.3.2.a).
//
// Conditioning: raw-degree monomials up to alpha^4 theta^5 sigma^5 lambda^4 phi are hopeless
// as regressors (columns spanning 1 .. 1e22), so the fit is done in scaled variables
// u = (x - centre) / half_range in [-1, 1] with a Legendre basis per variable, columns normalised,
// by Householder QR (Eigen). The solution is then expanded exactly (binomial expansion) into the
// coefficients of the raw monomials in degrees (or radians) that the CSV format stores, and the
// expansion is verified against the scaled-basis prediction at every posture.
#pragma once

#include <string>
#include <vector>

#include "flight/aero_model.h"
#include "flight/wind_tunnel_table.h"

namespace skjump::flight {

struct FitOptions {
  PolynomialDegrees degrees;                 ///< default: the study's 4,5,5,4,1
  AngleUnit angle_unit = AngleUnit::kDegrees;  ///< unit of the raw variables of the written coefficients
  std::string name = "fitted";
};

/// Goodness of fit of one output (S_L, S_D or Q_M).
struct OutputFitStats {
  std::string output;      ///< "S_L", "S_D", "Q_M"
  int n = 0;               ///< postures
  int p = 0;               ///< terms
  double R2 = 0.0;
  double standard_error = 0.0;  ///< residual standard error sqrt(SS_res / (n - p)), m^2 or m^3
  double rmse = 0.0;            ///< sqrt(SS_res / n)
  double max_abs_residual = 0.0;
  double slope = 0.0;           ///< regression slope of measured on fitted (the study's Fig. 38: 1.0)
  double expansion_error = 0.0; ///< max |raw-monomial model - scaled-basis model| over the postures
};

struct AeroFitResult {
  PostureAeroModel model;
  std::vector<OutputFitStats> stats;       ///< S_L, S_D[, Q_M]
  std::vector<AeroCoefficients> fitted;    ///< per row of the table (scaled-basis prediction)
  double diagonal_ratio = 0.0;             ///< min |R_ii| / max |R_ii| of the QR (rank indicator)
  std::array<double, 5> centre{};          ///< scaling of each variable (model units)
  std::array<double, 5> half_range{};
};

/// Fits S_L, S_D (and Q_M when every row has it). The fitted model's domain is the range of the
/// table's postures (a fitted model is not valid outside what was measured).
/// Throws InputError (naming table.name) when there are fewer postures than terms, when a
/// variable has fewer distinct values than its degree needs, or when the design is rank deficient.
AeroFitResult FitAeroModel(const WindTunnelTable& table, const FitOptions& options);

}  // namespace skjump::flight
