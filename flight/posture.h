// posture.h — the flight posture of the study's aerodynamic model (thesis 5.2.1, Fig. 30) and
// its validity domain.
//
//   alpha  angle of attack: skis to the CoG velocity (deg)
//   theta  lower limbs to skis (deg)
//   sigma  hip bending, sigma = 180 - epsilon (deg)
//   lambda ski opening (V) angle (deg)
//   phi    arm angle (deg)
//
// The wind-tunnel postures covered alpha -5..60, theta 0..90, sigma 0..90, lambda 0..20 and
// phi 170..201 (thesis 5.2.1); a regression model is only valid there, so every evaluation is checked
// against a PostureDomain and a posture outside it is an error, never an extrapolation.
#pragma once

#include <array>
#include <string>
#include <vector>

namespace skjump::flight {

/// The five posture angles, in degrees.
struct Posture {
  double alpha = 0.0;
  double theta = 0.0;
  double sigma = 0.0;
  double lambda = 0.0;
  double phi = 170.0;
};

/// Number of posture variables and their names in model order (alpha, theta, sigma, lambda, phi).
inline constexpr int kPostureVariables = 5;
const std::array<std::string, kPostureVariables>& PostureVariableNames();
/// Index of a variable name ("alpha".."phi"); -1 when unknown.
int PostureVariableIndex(const std::string& name);

/// Access by index 0..4 in model order.
double PostureValue(const Posture& p, int variable);
void SetPostureValue(Posture& p, int variable, double value);
std::array<double, kPostureVariables> PostureArray(const Posture& p);
Posture PostureFromArray(const std::array<double, kPostureVariables>& values);

/// Closed ranges [min, max] per variable, in degrees.
struct PostureDomain {
  std::array<double, kPostureVariables> min{-5.0, 0.0, 0.0, 0.0, 170.0};
  std::array<double, kPostureVariables> max{60.0, 90.0, 90.0, 20.0, 201.0};
};

/// The wind-tunnel ranges of the study (thesis 5.2.1).
PostureDomain StudyDomain();

/// One variable outside its range.
struct DomainViolation {
  int variable = 0;
  double value = 0.0;
  double min = 0.0;
  double max = 0.0;
};

/// Every variable of `p` outside `domain` (empty when the posture is valid). A tolerance of
/// 1e-9 deg absorbs rounding at the range ends.
std::vector<DomainViolation> DomainViolations(const Posture& p, const PostureDomain& domain);

/// "alpha 75 deg is outside the model's range -5..60 deg" for each violation, joined by "; ".
std::string DescribeViolations(const std::vector<DomainViolation>& violations);

/// "alpha 10, theta 75, sigma 70, lambda 0, phi 170" (deg), for messages and reports.
std::string DescribePosture(const Posture& p);

}  // namespace skjump::flight
