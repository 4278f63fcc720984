#pragma once
// The unit and the rounding of every reported quantity as written to the export tables
// (core/export_table.h), taken from the one table of quantities (core/quantities.h) and written
// in the stored SI unit: a quantity shown in mm is exported in m with three more decimals (mm
// resolution), angles 0.1 deg, velocities 0.01 m/s, forces 0.01 N/kg. Added columns such as
// interval bounds (tau_lo, tau_hi) get their quantity's unit and rounding by name.
#include <string>

#include "core/export_table.h"

namespace skjump {

// The column of quantity `name` (a key of core/quantities.h, a landmark coordinate
// "<landmark>_x"/"_y", or either with a "_lo"/"_hi" suffix). Unknown names keep full precision
// and no unit.
ExportColumn QuantityColumn(const std::string& name);

}  // namespace skjump
