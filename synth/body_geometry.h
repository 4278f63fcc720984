#pragma once
// The synthetic athlete's body: segment lengths from Winter's table (kinematics/segment_model.h)
// times the height, the skis (1.46 x height), and the boot/binding geometry that places the
// foot on the ski. A pose is built from five angles (the planar chain ski -> foot -> shank ->
// thigh -> trunk) and the position of the ski tail; its centre of gravity is the video segment
// model's (CentreOfGravity), so every synthetic pose has a known segment-model CoG.
#include <array>

#include <Eigen/Core>

#include "core/athlete.h"
#include "kinematics/segment_model.h"
#include "synth/body_pose.h"

namespace skjump {

struct BodyGeometry {
  // Segment lengths (m): hip-knee, knee-ankle, ankle-toe (Winter: lateral malleolus to the head
  // of metatarsal II), hip-shoulder (HAT = trunk length), shoulder-head centre, shoulder-wrist.
  double thigh = 0, shank = 0, foot = 0, hat = 0, head = 0, arm = 0;
  double ski_length = 0;
  // The boot on the ski, in the ski's frame (x from the tail along the ski, y up from the
  // running surface). The ski_tail / ski_tip landmarks lie on the ski's centre line, half the
  // ski's thickness above the running surface (which is what touches the in-run).
  double ski_half_thickness = 0.018;
  double toe_x = 0, toe_y = 0;      // metatarsal head: 6 cm behind the boot's front, which sits
                                    // at 43 % of the ski length from the tail (FIS: <= 57 % from the tip)
  double ankle_y = 0;               // lateral malleolus above the running surface, heel down
  double foot_angle = 0;            // deg, toe->ankle above the ski's direction with the heel down
  Eigen::Vector2d heel_from_toe = Eigen::Vector2d::Zero();  // back of the boot, ski frame, heel down
  double head_angle = 15;           // deg, head centre direction from the shoulder above the trunk line
  double arm_angle = 192;           // deg, wrist direction from the shoulder relative to the trunk
                                    // (arms back along the body, thesis phi = 170 deg)
  VideoSegmentModel model;          // masses for the CoG (HAT, thigh, shank, foot, skis)

  // From the anthropometric table and the athlete (height, body mass, equipment incl. the skis'
  // length_per_height). Throws InputError when the athlete has no skis in the equipment.
  static BodyGeometry ForAthlete(const AnthropometricTable& table, const Athlete& athlete);
};

// The five angles of the planar chain, degrees, docs/kinematic_quantities.md conventions (counter-clockwise
// positive in the right-side view).
struct BodyAngles {
  double gamma = 0;      // ski, ang(ski_tip - ski_tail)
  double heel_lift = 0;  // foot rotated about the toe relative to the ski, heel up (>= 0)
  double tau = 0;        // leg, ang(hip - ankle)
  double knee = 0;       // interior knee angle hip-knee-ankle (knee in front of the hip-ankle line)
  double kappa = 0;      // trunk, ang(shoulder - hip)
};

// The pose with the tail end of the ski's running surface at `tail` (world, m). Throws std::domain_error for a knee angle
// outside (0, 180).
BodyPose BuildPose(const BodyGeometry& geometry, const BodyAngles& angles, const Eigen::Vector2d& tail);

// The segment-model centre of gravity of a pose.
Eigen::Vector2d PoseCentreOfGravity(const BodyGeometry& geometry, const BodyPose& pose);

// The pose moved rigidly by `offset`.
BodyPose Translated(const BodyPose& pose, const Eigen::Vector2d& offset);

// Unit vector at `deg` degrees.
Eigen::Vector2d Direction(double deg);
// ang(v) in degrees, (-180, 180].
double AngleOf(const Eigen::Vector2d& v);

}  // namespace skjump
