#pragma once
// Angles of docs/kinematic_quantities.md, in degrees, counter-clockwise positive in the right-side view
// (X right, Y up), and the unwrapping that keeps angle series free of 360-degree jumps.
#include <vector>

#include <Eigen/Core>

namespace skjump {

// ang(v) = atan2(v_y, v_x) in degrees, (-180, 180]; NaN when v has a NaN.
double DirectionDeg(const Eigen::Vector2d& v);

// The interior angle a-vertex-b in degrees, [0, 180] (e.g. knee = InteriorAngleDeg(hip, knee, ankle)).
double InteriorAngleDeg(const Eigen::Vector2d& a, const Eigen::Vector2d& vertex, const Eigen::Vector2d& b);

// Removes 360-degree jumps inside each contiguous run of finite samples (each step is taken
// as the shortest turn), then shifts each run by a multiple of 360 so that its median lies in
// [lowest, lowest + 360). NaNs stay NaN.
void UnwrapDeg(std::vector<double>& angles, double lowest = -180);

// a wrapped into [lowest, lowest + 360).
double WrapDeg(double a, double lowest = -180);

}  // namespace skjump
