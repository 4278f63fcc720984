#pragma once
// The virtual hill's athlete: one jump from the in-run (about 16 m before the edge) to about 6 m
// of flight, as a pure function of time on the trial clock (t = 0 when the right ankle's X
// crosses the edge, which is also the 0 m photocell's cut).
//
// In-run (t <= 0). The CoG is given in the in-run's curvilinear coordinates: s_c(t), the
// along-track position of its foot point, and h(t), its distance from the surface.
//   - Tangentially the CoG moves at v_t(t) = v_edge + a_t t (gravity minus friction and drag;
//     s_c follows from ds_c/dt = -v_t / (1 - h / r(s_c)) so that the CoG's speed is smooth over
//     the transition's end).
//   - Normally h(t) = h_hold + TakeoffPush displacement: the crouch is held until the plate has
//     taken the load, then the push designed for the requested Fmax2/Fmax1 and Vmax.
//   - The posture: the skis lie on the surface (tail and tip on the profile) and rotate about the
//     tail off the table in the last `lift_time`; the leg and trunk angles relative to the
//     surface under the skis move from the crouch to the take-off posture from `extension_start`
//     on (ending on the flight's angles and angular velocities); the knee and
//     the skis' place along the track are solved so that the segment-model CoG is exactly the
//     CoG above (knees and hips extend as h rises).
//   - The contact force normal to the in-run is the net-force model of docs/force_metrics.md §3 on these coordinates:
//     N = m (h'' + g cos(slope(s_c)) + v^2 / r(s_c)) with v = -ds_c/dt, r = 85 m on the
//     transition (infinite on the table). The force plate carries the share PlateFraction(t) of
//     it (0 before the skis reach it, a 10 ms loading ramp, then 1).
// Flight (t > 0): the CoG obeys the study's flight equations (flight/flight_equations.h) with the
// preset's lift and drag areas, RK4 at 0.1 ms steps; the posture follows cubic splines through
// the preset's knots (placed where the ankle's X is 0..5 m), the knee straightens and the heels
// lift; the body is placed so that its segment-model CoG is the flight CoG.
// Posture angles, CoG position and velocity are continuous at take-off (C1).
#include <array>
#include <optional>
#include <vector>

#include <Eigen/Core>
#include <Eigen/LU>

#include "core/inrun_profile.h"
#include "synth/body_geometry.h"
#include "synth/body_pose.h"
#include "synth/cubic_spline.h"
#include "synth/implied_areas.h"
#include "synth/posture_presets.h"
#include "synth/takeoff_push.h"

namespace skjump {

struct SynthMotionSettings {
  PosturePreset preset;                 // edge_speed, vmax, f2_f1 may be overridden in it
  double tangential_acceleration = 0.25;  // m/s^2 along the track
  double load_delay = 0.015;            // s from the ankle passing the plate start to the load's arrival
                                        // (shank lean, sensor transient: the study's Ts at s = 9.53-9.40)
  double load_ramp = 0.010;             // s, loading ramp (load rises as 5x^4 - 4x^5: heel-heavy sole)
  double extension_start = -0.30;       // s, hips and leg begin to move from the crouch
  double lift_time = 0.03;              // s before the edge, the skis start to rotate about their tails
  double knee_flight = 165;             // deg, the knee straightens towards this in flight
  double heel_lift = 15, heel_lift_time = 0.15;  // deg, s: the heels lift in flight
  double end_distance = 6.0;            // m, the motion ends when the ankle's X reaches this
  double push_rise1 = 0.04, push_rise2 = 0.10, push_unload = 0.006;  // s, TakeoffPush timing
};

struct CogState {
  Eigen::Vector2d position = Eigen::Vector2d::Zero();  // m
  Eigen::Vector2d velocity = Eigen::Vector2d::Zero();  // m/s
};

class SynthMotion {
 public:
  // Builds the motion (a few fixed-point passes; well under a second). Throws UsageError when
  // the requested force style cannot be produced (e.g. an F2/F1 and Vmax that need a push
  // outside the table).
  SynthMotion(const InrunProfile& hill, const BodyGeometry& body, const ImpliedAreas& aero,
              const SynthMotionSettings& settings);

  double t_begin() const { return t_begin_; }
  double t_end() const { return t_end_; }
  double mass() const { return mass_; }
  const BodyGeometry& body() const { return body_; }
  const InrunProfile& hill() const { return hill_; }
  const SynthMotionSettings& settings() const { return settings_; }
  const TakeoffPush& push() const { return push_; }

  BodyPose Pose(double t) const;
  BodyAngles Angles(double t) const;
  CogState Cog(double t) const;

  // In-run quantities (t <= 0): the CoG's curvilinear coordinates and their rates.
  double CogAlongTrack(double t) const;       // s_c (m before the edge)
  double CogTrackSpeed(double t) const;       // -ds_c/dt (m/s)
  double NormalHeight(double t) const;        // h (m)
  double NormalVelocity(double t) const;      // h' (m/s), the truth CoG velocity normal to the in-run
  double NormalAcceleration(double t) const;  // h'' (m/s^2)
  double HoldHeight() const { return h_hold_; }
  double CrouchKnee() const { return crouch_knee_; }  // knee when the plate takes the load

  // Normal contact force on the skis (N): the model above (docs/force_metrics.md §3); 0 from the edge on.
  double ContactForce(double t) const;
  // Share of the contact force on the force plate (0 before the load arrives, 1 after the ramp).
  double PlateFraction(double t) const;
  double LoadArrival() const { return t_load_; }  // s, the ramp's start

  // The right ankle: X and along-track position s (the s whose surface point has that X).
  double AnkleX(double t) const;
  double AnkleS(double t) const;
  // First time the ankle's X reaches x (bisection in [t_begin, t_end]); NaN if never.
  double TimeAnkleReachesX(double x) const;
  // Where the flight knots were placed (s after take-off), in preset order.
  const std::vector<double>& KnotTimes() const { return knot_times_; }

 private:
  struct InrunSolution {
    double s_tail = 0, knee = 0;
  };
  double ChordAngle(double s_tail) const;
  BodyAngles InrunAngles(double t, double s_tail, double knee) const;
  BodyPose InrunPose(double t, const InrunSolution& x) const;
  Eigen::Vector2d InrunTarget(double t) const;
  InrunSolution SolveInrun(double t, InrunSolution guess) const;
  InrunSolution InrunGuess(double t) const;
  BodyAngles FlightAngles(double t) const;
  double FlightKnee(double t) const;
  void BuildTrackTable();
  void BuildFlightTable();
  void BuildFlightSplines();
  void BuildInrunTable();
  void DesignPush();
  double SurfaceSOfX(double x) const;

  InrunProfile hill_;
  BodyGeometry body_;
  ImpliedAreas aero_;
  SynthMotionSettings settings_;
  double mass_ = 0, g_ = 9.81;
  double t_begin_ = 0, t_end_ = 0, t_flight_max_ = 0;

  // Take-off posture (t = 0).
  BodyAngles angles0_;
  double s_tail0_ = 0, s_c0_ = 0, h0_ = 0, h_hold_ = 0;
  double crouch_knee_ = 0;

  // Timing found by the fixed point: ankle at s = 10 and 6.2, load arrival.
  double t_ankle10_ = 0, t_ankle62_ = 0, t_load_ = 0;
  TakeoffPush push_;

  // s_c(t) on a uniform grid (cubic Hermite between nodes).
  double track_dt_ = 1e-4;
  std::vector<double> track_s_, track_rate_;

  // Flight CoG on a uniform grid from t = 0 (x, y, Vx, Vy).
  double flight_dt_ = 1e-4;
  std::vector<std::array<double, 4>> flight_state_;

  // Flight posture.
  std::vector<double> knot_times_;
  CubicSpline gamma_, tau_, kappa_;
  double knee_rate0_ = 600, knee_time_ = 0.06;

  // In-run transitions (quintic Hermite to the take-off values and slopes).
  double theta0_ = 0, theta_rate0_ = 0, trunk0_ = 0, trunk_rate0_ = 0, lift0_ = 0, lift_rate0_ = 0;

  // In-run solutions on a grid (Newton's starting points).
  double inrun_dt_ = 5e-4;
  std::vector<InrunSolution> inrun_;
};

}  // namespace skjump
