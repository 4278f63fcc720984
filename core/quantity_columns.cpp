#include "core/quantity_columns.h"

#include <map>

namespace skjump {
namespace {

struct Rounding {
  const char* unit;
  int decimals;
};

const std::map<std::string, Rounding>& Table() {
  static const std::map<std::string, Rounding> table = [] {
    std::map<std::string, Rounding> t;
    for (const char* angle : {"beta", "gamma", "alpha", "tau", "kappa", "theta", "epsilon", "sigma", "knee", "hip", "thigh",
                              "shank", "foot", "knee_0m", "hip_0m", "delta_kappa", "delta_tau"})
      t[angle] = {"deg", 1};
    for (const char* rate : {"kappa_dot", "tau_dot"}) t[rate] = {"deg/s", 1};
    for (const char* position : {"CGx", "CGy", "DCGy", "DCG_min", "DCG_0m", "distance", "s", "Ts_s"}) t[position] = {"m", 3};
    for (const char* speed : {"Vx", "Vy", "V", "dVx", "dVy", "Vmax", "speed", "v"}) t[speed] = {"m/s", 2};
    for (const char* force : {"F_mean_6_0", "Fz_peak", "Fmax1", "Fmax2"}) t[force] = {"N/kg", 2};
    t["I_6_0"] = {"N s/kg", 3};
    t["F2_F1"] = {"", 3};
    t["t"] = {"s", 4};
    t["T1"] = {"s", 3};
    t["frame"] = {"", 2};
    return t;
  }();
  return table;
}

std::string WithoutSuffix(const std::string& name, const std::string& suffix) {
  return name.size() > suffix.size() && name.compare(name.size() - suffix.size(), suffix.size(), suffix) == 0
             ? name.substr(0, name.size() - suffix.size())
             : std::string();
}

}  // namespace

ExportColumn QuantityColumn(const std::string& name) {
  std::string base = name;
  for (const char* bound : {"_lo", "_hi"})
    if (const std::string stripped = WithoutSuffix(name, bound); !stripped.empty()) base = stripped;
  if (const auto it = Table().find(base); it != Table().end()) return {name, it->second.unit, it->second.decimals};
  if (!WithoutSuffix(base, "_x").empty() || !WithoutSuffix(base, "_y").empty()) return {name, "m", 3};
  return {name, "", -1};
}

}  // namespace skjump
