// report_html.h — the flight pages, built with core/report_page.h (self-contained: the Vega-Lite
// libraries are inlined, the page works offline): the simulated flight with stick pictures every
// 0.1 s (the study's Fig. 47) and the flight path over the landing-hill profile, and the residual
// plots of an aero fit. All text is HTML-escaped. Writers only build strings; apps/ writes them.
// Rendering throws InputError when the plotting libraries are not installed.
#pragma once

#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "core/html_escape.h"
#include "core/json_file.h"
#include "flight/aero_fit.h"
#include "flight/flight_simulator.h"
#include "flight/hill_profile.h"
#include "flight/posture_series.h"
#include "flight/wind_tunnel_table.h"

namespace skjump::flight {

struct SimulationReport {
  std::string title;
  std::vector<std::pair<std::string, std::string>> summary;  ///< label, value (plain text)
  /// Rows of a comparison table (first row is the header), e.g. simulated vs the study.
  std::vector<std::vector<std::string>> comparison;
  std::vector<std::string> notes;
  const Trajectory* trajectory = nullptr;
  const HillProfile* hill = nullptr;
  std::optional<PostureSeries> posture;  ///< for the stick pictures (without it: CoG marks only)
  double stick_interval = 0.1;           ///< s
  double stick_until = 1.0;              ///< s (the study drew the first second)
};

/// The stick pictures' segments as chart rows {"t", "segment", "x", "y", "x2", "y2"}: one
/// picture (skis, leg, trunk, head, arms) every stick_interval from 0 to min(stick_until,
/// landing); empty without a posture.
Json StickPictureRows(const SimulationReport& report);

std::string SimulationReportHtml(const SimulationReport& report);

/// Residuals against fitted values and measured against fitted, per output.
std::string FitResidualsHtml(const std::string& title, const WindTunnelTable& table, const AeroFitResult& fit);

}  // namespace skjump::flight
