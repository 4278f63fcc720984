#pragma once
// The take-off and early-flight postures the synthetic athlete reproduces (`--posture`): the
// chapter-4 group means Hip_Large and Hip_Small along 0-5 m (thesis 4.3, Figs. 18-24) and the
// chapter-5 flight model of subject M.H. (thesis 5.2.3.c, 5.4.3.a, Table 7), with the in-run
// speed and force style of the chapter-3 jumpers (thesis 3.3.5, Table 5).
//
// A knot gives target angles (docs/kinematic_quantities.md, degrees) at a place: the ankle's X in metres
// (chapter 4's by-distance values) or the time after take-off (chapter 5's spline knots). Only
// the angles the thesis gives (or that follow from its other values) are set; the motion model
// derives the ski, leg and trunk angles from them (gamma from alpha and the simulated beta,
// tau = theta + gamma, kappa = epsilon - 180 + tau).
#include <optional>
#include <string>
#include <vector>

namespace skjump {

struct PostureKnot {
  double at = 0;  // m (ankle X) or s after take-off, see PosturePreset::knots_by_time
  std::optional<double> epsilon, theta, tau, kappa, gamma, alpha;
};

struct PosturePreset {
  std::string name;         // hip_large, hip_small, mh
  std::string description;  // one line, with its source
  std::string aero_model;   // model in data/aero/thesis_implied_areas.json
  bool knots_by_time = false;
  std::vector<PostureKnot> knots;  // the first at 0 (take-off) with tau, kappa and gamma derivable
  double tau_dot_0 = -200;  // deg/s, leg angular velocity at take-off (Fig. 19b: about -200 for both groups)
  double knee_0 = 120;      // deg, knee at the 0 m photocell (chapter 3, Fig. 15d: 118-124)
  double edge_speed = 23.5; // m/s, CoG speed along the track at the edge
  double vmax = 2.3;        // m/s, maximum CoG velocity normal to the in-run (chapter 3: 2.1 +- 0.19, 2.30-2.37)
  double f2_f1 = 1.26;      // Fmax2 / Fmax1 (Table 5: 1.09-1.50, mean 1.26)
  // In-run crouch, angles measured from the direction of the in-run surface under the skis
  // (deg): leg (hip - ankle) and trunk (shoulder - hip). The knee is what holds the CoG at the
  // crouch height, which follows from the take-off posture and the push.
  double crouch_theta = 106, crouch_trunk = 10;
  std::vector<std::string> notes;  // choices made where the thesis is silent
};

// The preset of a --posture name; throws UsageError for an unknown name.
PosturePreset PosturePresetByName(const std::string& name);
std::vector<std::string> PosturePresetNames();

}  // namespace skjump
