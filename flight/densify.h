// densify.h — the study's interpolation of measured wind-tunnel series (thesis appendix
// A.1): within an experimental case (all angles fixed but alpha, alpha -5..40 in
// 5 deg steps) values between angles of attack come from piecewise cubic Hermite interpolation
// (PCHIP, Fritsch & Carlson 1980, as MATLAB's pchip); between cases that differ in one angle
// only, two cases are interpolated linearly and three or more by PCHIP across that angle.
// This is how 1920 measured postures became 4857.
#pragma once

#include <vector>

#include "flight/wind_tunnel_table.h"

namespace skjump::flight {

/// Shape-preserving piecewise cubic Hermite interpolation of (x, y) at xq (x strictly increasing,
/// at least 2 points; 2 points give the straight line). xq outside [x0, xn] throws
/// std::invalid_argument: PCHIP here never extrapolates.
std::vector<double> Pchip(const std::vector<double>& x, const std::vector<double>& y, const std::vector<double>& xq);

/// Adds interpolated rows along one posture variable (0 alpha .. 4 phi): rows are grouped by the
/// other four angles; within each group with at least two distinct values of the variable, new
/// rows are made at every multiple of `step` strictly between the group's smallest and largest
/// value that is not already measured (two values: linear; three or more: PCHIP). The new rows'
/// `origin` says "interpolated (<variable> PCHIP|linear)". Measured rows are kept unchanged.
WindTunnelTable DensifyAlong(const WindTunnelTable& table, int variable, double step);

}  // namespace skjump::flight
