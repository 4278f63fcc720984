// wind_tunnel_table.h — a table of measured postures and their aerodynamic coefficients, the
// input of the regression fit (thesis 5.2.1: S_L = L / (rho U^2 / 2), S_D, Q_M likewise).
//
// CSV columns: alpha,theta,sigma,lambda,phi,S_L,S_D[,Q_M][,origin]   (deg, m^2, m^3)
// `origin` is "measured" or says how a row was interpolated; it is optional on input.
#pragma once

#include <filesystem>
#include <string>
#include <vector>

#include "flight/posture.h"

namespace skjump::flight {

struct WindTunnelRow {
  Posture posture;
  double S_L = 0.0;
  double S_D = 0.0;
  double Q_M = 0.0;  ///< NaN when not measured
  std::string origin = "measured";
};

struct WindTunnelTable {
  std::string name;  ///< file name, for messages
  std::vector<WindTunnelRow> rows;
  bool has_moment = false;  ///< every row has a finite Q_M
};

/// Reads the CSV. Angles must be in degrees (values are checked against the study's domain only
/// as far as they are finite; the fit records the ranges it saw). Throws InputError naming the line.
WindTunnelTable ReadWindTunnelCsv(const std::filesystem::path& path);

/// The CSV text of a table (same columns, with `origin`).
std::string WindTunnelCsv(const WindTunnelTable& table);

}  // namespace skjump::flight
