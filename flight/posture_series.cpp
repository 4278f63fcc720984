#include "flight/posture_series.h"

#include <algorithm>
#include <cmath>

#include "core/error.h"

namespace skjump::flight {

Posture PostureSeries::At(double t) const {
  Posture p;
  for (int v = 0; v < kPostureVariables; ++v) SetPostureValue(p, v, variables[v].Value(t) + offsets[v]);
  return p;
}

double PostureSeries::LastKnotTime() const {
  double last = 0.0;
  for (const auto& s : variables)
    if (!s.empty()) last = std::max(last, s.last_time());
  return last;
}

std::pair<int, double> ParseWhatIf(const std::string& text) {
  const auto eq = text.find('=');
  const std::string usage = "--what-if '" + text + "': expected VARIABLE=OFFSET in degrees, e.g. sigma=-5 (variables: alpha, theta, sigma, lambda, phi)";
  if (eq == std::string::npos) throw UsageError(usage);
  const int v = PostureVariableIndex(text.substr(0, eq));
  if (v < 0) throw UsageError(usage);
  try {
    size_t used = 0;
    const std::string number = text.substr(eq + 1);
    const double offset = std::stod(number, &used);
    if (used != number.size() || !std::isfinite(offset)) throw UsageError(usage);
    return {v, offset};
  } catch (const std::logic_error&) {
    throw UsageError(usage);
  }
}

}  // namespace skjump::flight
