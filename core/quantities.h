#pragma once
// How skjump presents each quantity it reports: for every key of results.json (and of the CSV
// files) its name in plain words, its symbol, the unit it is shown in, a one-line definition and
// the shown precision. The reports take every label, hover text and rounding from this one table
// (docs: the definitions are those of the study's chapter 4, Fig. 17, and the force-plate method);
// study/quantities.h lists which of these keys the study database stores.
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace skjump {

struct Quantity {
  std::string_view key;         // as in results.json: "epsilon"; context-qualified where a key means two things ("trial.distance")
  std::string_view name;        // plain words: "hip angle"
  std::string_view symbol;      // "ε"; empty when the name says it all
  std::string_view unit;        // the unit shown: "deg", "m/s", "mm"; empty for a count or a ratio
  double scale;                 // shown value = stored value x scale (stored m shown in mm: 1000)
  int decimals;                 // decimals shown
  std::string_view definition;  // one line, for hover texts and the legend section
};

// The entry of `key`; nullptr when the table does not know it.
const Quantity* FindQuantity(std::string_view key);
// Every entry, in the table's order (for tests and legends).
const std::vector<Quantity>& AllQuantities();

// "hip angle ε (deg)"; an unknown key is returned as it is.
std::string QuantityLabel(std::string_view key);
// "ε (deg)": symbol (or name when there is none) and unit, for narrow headers and axis titles.
std::string QuantityShortLabel(std::string_view key);
// The stored value as shown: scaled and rounded, without the unit ("126.0", "1.75", "-645");
// an en dash for a missing (non-finite) value; an unknown key with 3 decimals.
std::string FormatQuantity(std::string_view key, double value);
// The same with the unit: "126.0 deg", "23.54 m/s".
std::string FormatQuantityWithUnit(std::string_view key, double value);
// The stored value in the shown unit, unrounded (for plot data).
double ShownValue(std::string_view key, double value);

}  // namespace skjump
