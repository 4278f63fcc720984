#pragma once
// The unit and the rounding of every SPEC quantity as written to the export tables
// (core/export_table.h): angles 0.1 deg, velocities 0.01 m/s, forces 0.01 N/kg, positions mm.
// One table for every writer, so that added columns (e.g. interval bounds tau_lo, tau_hi) get
// their quantity's unit and rounding by name.
#include <string>

#include "core/export_table.h"

namespace skjump {

// The column of quantity `name` (a SPEC name, a landmark coordinate "<landmark>_x", or either
// with a "_lo"/"_hi" suffix). Unknown names keep full precision and no unit.
ExportColumn QuantityColumn(const std::string& name);

}  // namespace skjump
