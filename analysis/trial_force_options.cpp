#include "analysis/trial_force_options.h"

#include <cmath>

#include "core/error.h"

namespace skjump {
namespace {

double PositiveNumber(const Json& object, const char* key, double fallback, const std::string& file) {
  if (!object.contains(key)) return fallback;
  const Json& value = object.at(key);
  if (!value.is_number() || !(value.get<double>() > 0) || !std::isfinite(value.get<double>()))
    throw InputError(file, std::string("field 'force.") + key + "'", "must be a positive number", "e.g. 20 (Hz)");
  return value.get<double>();
}

}  // namespace

ForceOptions ForceOptionsOfTrial(const Trial& trial, ForceOptions base) {
  if (!trial.force) return base;
  const std::string file = trial.path.string();
  try {
    base.protocol = ParseForceProtocol(trial.force->protocol);
  } catch (const UsageError&) {
    throw InputError(file, "field 'force.protocol'", "'" + trial.force->protocol + "' is not a protocol",
                     "use \"experiment_1\", \"experiment_2\" or \"both\"");
  }
  if (!trial.raw.contains("force") || !trial.raw.at("force").is_object()) return base;
  const Json& force = trial.raw.at("force");
  base.cutoff_exp1 = PositiveNumber(force, "cutoff_exp1", base.cutoff_exp1, file);
  base.cutoff_exp2 = PositiveNumber(force, "cutoff_exp2", base.cutoff_exp2, file);
  if (force.contains("filter_order")) {
    const Json& order = force.at("filter_order");
    if (!order.is_number_integer() || order.get<int>() < 1 || order.get<int>() > 8)
      throw InputError(file, "field 'force.filter_order'", "must be an integer from 1 to 8", "the study used 2");
    base.filter_order = order.get<int>();
  }
  if (force.contains("dual_pass_correction")) {
    if (!force.at("dual_pass_correction").is_boolean())
      throw InputError(file, "field 'force.dual_pass_correction'", "must be true or false");
    base.dual_pass_correction = force.at("dual_pass_correction").get<bool>();
  }
  return base;
}

}  // namespace skjump
