#include "flight/posture.h"

#include <cmath>
#include <cstdio>

namespace skjump::flight {
namespace {

std::string Format(double value) {
  char buffer[32];
  std::snprintf(buffer, sizeof buffer, "%.6g", value);
  return buffer;
}

}  // namespace

const std::array<std::string, kPostureVariables>& PostureVariableNames() {
  static const std::array<std::string, kPostureVariables> names{"alpha", "theta", "sigma", "lambda", "phi"};
  return names;
}

int PostureVariableIndex(const std::string& name) {
  const auto& names = PostureVariableNames();
  for (int v = 0; v < kPostureVariables; ++v)
    if (names[v] == name) return v;
  return -1;
}

double PostureValue(const Posture& p, int variable) {
  switch (variable) {
    case 0: return p.alpha;
    case 1: return p.theta;
    case 2: return p.sigma;
    case 3: return p.lambda;
    default: return p.phi;
  }
}

void SetPostureValue(Posture& p, int variable, double value) {
  switch (variable) {
    case 0: p.alpha = value; break;
    case 1: p.theta = value; break;
    case 2: p.sigma = value; break;
    case 3: p.lambda = value; break;
    default: p.phi = value; break;
  }
}

std::array<double, kPostureVariables> PostureArray(const Posture& p) {
  return {p.alpha, p.theta, p.sigma, p.lambda, p.phi};
}

Posture PostureFromArray(const std::array<double, kPostureVariables>& v) { return {v[0], v[1], v[2], v[3], v[4]}; }

PostureDomain StudyDomain() { return PostureDomain{}; }

std::vector<DomainViolation> DomainViolations(const Posture& p, const PostureDomain& domain) {
  constexpr double kTolerance = 1e-9;
  std::vector<DomainViolation> out;
  for (int v = 0; v < kPostureVariables; ++v) {
    const double x = PostureValue(p, v);
    if (!(x >= domain.min[v] - kTolerance && x <= domain.max[v] + kTolerance))  // NaN fails too
      out.push_back({v, x, domain.min[v], domain.max[v]});
  }
  return out;
}

std::string DescribeViolations(const std::vector<DomainViolation>& violations) {
  std::string text;
  for (const auto& v : violations) {
    if (!text.empty()) text += "; ";
    text += PostureVariableNames()[v.variable] + " " + Format(v.value) + " deg is outside the model's range " +
            Format(v.min) + ".." + Format(v.max) + " deg";
  }
  return text;
}

std::string DescribePosture(const Posture& p) {
  std::string text;
  const auto values = PostureArray(p);
  for (int v = 0; v < kPostureVariables; ++v) {
    if (v) text += ", ";
    text += PostureVariableNames()[v] + " " + Format(values[v]);
  }
  return text;
}

}  // namespace skjump::flight
