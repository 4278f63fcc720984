#include "core/quantity_columns.h"

#include <cmath>

#include "core/quantities.h"

namespace skjump {
namespace {

std::string WithoutSuffix(const std::string& name, const std::string& suffix) {
  return name.size() > suffix.size() && name.compare(name.size() - suffix.size(), suffix.size(), suffix) == 0
             ? name.substr(0, name.size() - suffix.size())
             : std::string();
}

// The stored unit of a quantity shown scaled: the table scales only metres to millimetres.
ExportColumn StoredColumn(const std::string& name, const Quantity& q) {
  if (q.scale == 1) return {name, std::string(q.unit), q.decimals};
  const int extra = static_cast<int>(std::lround(std::log10(q.scale)));
  return {name, q.unit == "mm" ? "m" : std::string(), q.decimals + extra};
}

}  // namespace

ExportColumn QuantityColumn(const std::string& name) {
  std::string base = name;
  for (const char* bound : {"_lo", "_hi"})
    if (const std::string stripped = WithoutSuffix(name, bound); !stripped.empty()) base = stripped;
  if (const Quantity* q = FindQuantity(base)) return StoredColumn(name, *q);
  if (!WithoutSuffix(base, "_x").empty() || !WithoutSuffix(base, "_y").empty()) return {name, "m", 3};
  return {name, "", -1};
}

}  // namespace skjump
