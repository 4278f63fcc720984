// aero_model.h — a posture aerodynamic model: lift area S_L (m^2), drag area S_D (m^2) and
// pitching-moment volume Q_M (m^3) as polynomials of the posture (equations 7-9), with the
// validity domain it was fitted on.
//
// Evaluation is checked: a posture outside the domain throws OutsideDomainError (an InputError,
// exit code 2) instead of extrapolating. Angles are given in degrees; a model whose coefficients
// were fitted in radians (angle_unit kRadians) converts internally.
#pragma once

#include <array>
#include <optional>
#include <string>
#include <vector>

#include "core/error.h"
#include "flight/posture.h"
#include "flight/posture_polynomial.h"

namespace skjump::flight {

enum class AngleUnit { kDegrees, kRadians };
std::string AngleUnitName(AngleUnit unit);  // "deg" / "rad"

/// S_L, S_D (m^2) and Q_M (m^3; NaN when the model has no moment polynomial).
struct AeroCoefficients {
  double S_L = 0.0;
  double S_D = 0.0;
  double Q_M = 0.0;
};

/// Partial derivatives per degree of each posture variable (alpha..phi).
struct AeroPartials {
  std::array<double, 5> dS_L{};
  std::array<double, 5> dS_D{};
  std::array<double, 5> dQ_M{};
};

/// A posture outside the model's domain. `where` names the posture, problem the violations.
class OutsideDomainError : public InputError {
 public:
  OutsideDomainError(const std::string& context, const Posture& posture, std::vector<DomainViolation> violations);
  const std::vector<DomainViolation>& violations() const { return violations_; }

 private:
  std::vector<DomainViolation> violations_;
};

struct PostureAeroModel {
  std::string name;
  std::string source;
  AngleUnit angle_unit = AngleUnit::kDegrees;
  PostureDomain domain = StudyDomain();
  PosturePolynomial S_L;
  PosturePolynomial S_D;
  std::optional<PosturePolynomial> Q_M;

  bool has_moment() const { return Q_M.has_value() && !Q_M->empty(); }

  /// Checked evaluation; `context` (e.g. "t = 0.35 s") is put into the error message.
  AeroCoefficients Evaluate(const Posture& posture, const std::string& context = "posture") const;
  /// For callers that already know the posture is inside the domain (the integrity grid).
  AeroCoefficients EvaluateInsideDomain(const Posture& posture) const;
  /// Checked partial derivatives (per degree).
  AeroPartials Partials(const Posture& posture, const std::string& context = "posture") const;
  /// The polynomial variables for a posture in degrees (degrees or radians as the model needs).
  std::array<double, 5> Variables(const Posture& posture) const;
};

}  // namespace skjump::flight
