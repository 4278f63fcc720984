#include "flight/aero_model.h"

#include <cmath>
#include <limits>
#include <numbers>

namespace skjump::flight {

std::string AngleUnitName(AngleUnit unit) { return unit == AngleUnit::kDegrees ? "deg" : "rad"; }

OutsideDomainError::OutsideDomainError(const std::string& context, const Posture& posture,
                                       std::vector<DomainViolation> violations)
    : InputError(context, DescribePosture(posture), DescribeViolations(violations),
                 "the model is valid only inside its wind-tunnel ranges; it is never extrapolated"),
      violations_(std::move(violations)) {}

std::array<double, 5> PostureAeroModel::Variables(const Posture& posture) const {
  std::array<double, 5> x = PostureArray(posture);
  if (angle_unit == AngleUnit::kRadians)
    for (double& v : x) v *= std::numbers::pi / 180.0;
  return x;
}

AeroCoefficients PostureAeroModel::EvaluateInsideDomain(const Posture& posture) const {
  const auto x = Variables(posture);
  const PosturePolynomial* polys[3] = {&S_L, &S_D, has_moment() ? &*Q_M : nullptr};
  double values[3] = {0.0, 0.0, std::numeric_limits<double>::quiet_NaN()};
  PosturePolynomial::EvaluateMany(polys, has_moment() ? 3 : 2, x, values);
  return {values[0], values[1], values[2]};
}

AeroCoefficients PostureAeroModel::Evaluate(const Posture& posture, const std::string& context) const {
  auto violations = DomainViolations(posture, domain);
  if (!violations.empty()) throw OutsideDomainError(context, posture, std::move(violations));
  return EvaluateInsideDomain(posture);
}

AeroPartials PostureAeroModel::Partials(const Posture& posture, const std::string& context) const {
  auto violations = DomainViolations(posture, domain);
  if (!violations.empty()) throw OutsideDomainError(context, posture, std::move(violations));
  const auto x = Variables(posture);
  const double chain = angle_unit == AngleUnit::kRadians ? std::numbers::pi / 180.0 : 1.0;
  AeroPartials partials;
  partials.dS_L = S_L.Gradient(x);
  partials.dS_D = S_D.Gradient(x);
  if (has_moment())
    partials.dQ_M = Q_M->Gradient(x);
  else
    partials.dQ_M.fill(std::numeric_limits<double>::quiet_NaN());
  for (int v = 0; v < 5; ++v) {
    partials.dS_L[v] *= chain;
    partials.dS_D[v] *= chain;
    partials.dQ_M[v] *= chain;
  }
  return partials;
}

}  // namespace skjump::flight
