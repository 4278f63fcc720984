#pragma once
// The quantities of docs/kinematic_quantities.md computed from exact (unfiltered) landmarks and the exact CoG
// velocity: the synthetic truth. Written independently of kinematics/ so that the two can be
// compared.
#include <array>
#include <string>
#include <vector>

#include <Eigen/Core>

namespace skjump {

struct TruthPosture {
  double beta = 0, gamma = 0, alpha = 0, tau = 0, kappa = 0, theta = 0, epsilon = 0, sigma = 0;
  double knee = 0, hip = 0, thigh = 0, shank = 0, foot = 0;
};

// Landmarks in kLandmarkNames order (m), CoG velocity (m/s).
TruthPosture ComputeTruthPosture(const std::array<Eigen::Vector2d, 7>& landmarks, const Eigen::Vector2d& velocity);

// Names and values in the documented order: beta, gamma, alpha, tau, kappa, theta, epsilon, sigma, knee,
// hip, thigh, shank, foot.
const std::vector<std::string>& TruthPostureNames();
std::vector<double> TruthPostureValues(const TruthPosture& posture);

// Interior angle at b between a and c (deg, 0..180).
double InteriorAngle(const Eigen::Vector2d& a, const Eigen::Vector2d& b, const Eigen::Vector2d& c);

}  // namespace skjump
