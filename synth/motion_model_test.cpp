// The synthetic athlete's motion against its own definitions and against the thesis's numbers.
#include "synth/motion_model.h"

#include <cmath>
#include <numbers>
#include <regex>

#include <gtest/gtest.h>

#include "core/error.h"
#include "flight/flight_equations.h"
#include "synth/synth_test_support.h"
#include "synth/truth_files.h"

namespace skjump {
namespace {

using synth_test::Body;
using synth_test::Hill;
using synth_test::Motion;

constexpr double kDeg = std::numbers::pi / 180.0;
enum : int { kShoulder = 0, kHip, kKnee, kAnkle, kToe, kSkiTip, kSkiTail };

const std::vector<std::string> kPresets = {"hip_large", "hip_small", "mh"};

// Distance of the running surface under a ski landmark from the in-run surface (m).
double RunningSurfaceGap(const BodyPose& pose, int landmark) {
  const double gamma = std::atan2(pose.landmarks[kSkiTip].y() - pose.landmarks[kSkiTail].y(),
                                  pose.landmarks[kSkiTip].x() - pose.landmarks[kSkiTail].x());
  const Eigen::Vector2d normal(-std::sin(gamma), std::cos(gamma));
  const Eigen::Vector2d point = pose.landmarks[landmark] - Body().ski_half_thickness * normal;
  // Foot point on the profile by Newton on (P - S(s)).T(s) = 0.
  double s = -point.x();
  for (int i = 0; i < 30; ++i) s -= (point - Hill().SurfacePoint(s)).dot(Hill().Tangent(s));
  return (point - Hill().SurfacePoint(s)).dot(Hill().Normal(s));
}

TEST(SynthMotion, TakeoffIsTheAnkleCrossingTheEdgeAtTimeZero) {
  for (const auto& name : kPresets) {
    const SynthMotion& m = Motion(name);
    EXPECT_NEAR(m.AnkleX(0), 0, 1e-9) << name;
    EXPECT_NEAR(m.TimeAnkleReachesX(0), 0, 1e-9) << name;
    EXPECT_LT(m.AnkleX(-1e-4), 0) << name;
    EXPECT_GT(m.AnkleX(1e-4), 0) << name;
  }
}

TEST(SynthMotion, CoversTheRecordingAndTheFirstMetresOfFlight) {
  const SynthMotion& m = Motion("hip_large");
  EXPECT_GT(m.AnkleS(m.t_begin()), 15.0);  // the recorder starts ~0.2 s before the 12 m photocell
  EXPECT_NEAR(m.AnkleX(m.t_end()), 6.0, 1e-6);
}

TEST(SynthMotion, CogIsTheSegmentModelCogOfThePose) {
  for (const auto& name : kPresets) {
    const SynthMotion& m = Motion(name);
    for (double t = m.t_begin(); t <= m.t_end(); t += 0.0137) {
      const Eigen::Vector2d cog = PoseCentreOfGravity(Body(), m.Pose(t));
      EXPECT_LT((cog - m.Cog(t).position).norm(), 1e-9) << name << " t=" << t;
    }
  }
}

TEST(SynthMotion, CogVelocityIsTheDerivativeOfItsPosition) {
  const SynthMotion& m = Motion("hip_large");
  for (double t : {-0.7, -0.43, -0.3, -0.27, -0.26, -0.2, -0.1, -0.01, -1e-3, 1e-3, 0.05, 0.1999, 0.2001, 0.25}) {
    const double h = 1e-6;
    const Eigen::Vector2d numeric = (m.Cog(t + h).position - m.Cog(t - h).position) / (2 * h);
    EXPECT_LT((numeric - m.Cog(t).velocity).norm(), 2e-3) << "t=" << t;
  }
}

TEST(SynthMotion, SkisLieOnTheInrunUntilTheyLiftAtTheEdge) {
  for (const auto& name : kPresets) {
    const SynthMotion& m = Motion(name);
    for (double t = m.t_begin(); t < -m.settings().lift_time; t += 0.01) {
      const BodyPose pose = m.Pose(t);
      EXPECT_NEAR(RunningSurfaceGap(pose, kSkiTail), 0, 1e-9) << name << " t=" << t;
      EXPECT_NEAR(RunningSurfaceGap(pose, kSkiTip), 0, 1e-9) << name << " t=" << t;
    }
    // While lifting the tail stays on the table; after the edge it clears it.
    for (double t = -m.settings().lift_time; t <= 0; t += 0.005)
      EXPECT_NEAR(RunningSurfaceGap(m.Pose(t), kSkiTail), 0, 1e-9) << name << " t=" << t;
    for (double t = 0.002; t < 0.08; t += 0.002) {
      const BodyPose pose = m.Pose(t);
      if (pose.landmarks[kSkiTail].x() < 0) {
        EXPECT_GT(RunningSurfaceGap(pose, kSkiTail), 0) << name << " t=" << t;
      }
    }
  }
}

TEST(SynthMotion, PoseAndAnglesAreContinuousAtTakeoff) {
  for (const auto& name : kPresets) {
    const SynthMotion& m = Motion(name);
    const double h = 1e-7;
    const BodyPose before = m.Pose(-h), after = m.Pose(h);
    for (int i = 0; i < 7; ++i) EXPECT_LT((before.landmarks[i] - after.landmarks[i]).norm(), 1e-4) << name << " " << i;
    // Angular velocities match on both sides (C1): one-sided differences over 0.1 ms.
    const double d = 1e-4;
    const BodyAngles a0 = m.Angles(0), am = m.Angles(-d), ap = m.Angles(d);
    EXPECT_NEAR((a0.tau - am.tau) / d, (ap.tau - a0.tau) / d, 5.0) << name;
    EXPECT_NEAR((a0.kappa - am.kappa) / d, (ap.kappa - a0.kappa) / d, 5.0) << name;
    EXPECT_NEAR((a0.gamma - am.gamma) / d, (ap.gamma - a0.gamma) / d, 5.0) << name;
    EXPECT_NEAR((a0.knee - am.knee) / d, (ap.knee - a0.knee) / d, 20.0) << name;
  }
}

TEST(SynthMotion, CrouchIsHeldUntilThePlateHasTakenTheLoad) {
  for (const auto& name : kPresets) {
    const SynthMotion& m = Motion(name);
    const double loaded = m.LoadArrival() + m.settings().load_ramp;
    EXPECT_LE(loaded, m.push().parameters().t_hold) << name;
    for (double t = m.t_begin(); t < loaded; t += 0.01) {
      EXPECT_EQ(m.NormalVelocity(t), 0) << name;
      EXPECT_NEAR(m.NormalHeight(t), m.HoldHeight(), 1e-15) << name;
    }
    EXPECT_GT(m.CrouchKnee(), 55) << name;
    EXPECT_LT(m.CrouchKnee(), 90) << name;
    // The load arrives after the 10 m photocell (ankle at s = 10), its middle near the study's Ts.
    EXPECT_GT(m.AnkleS(m.LoadArrival()), 9.4) << name;
    EXPECT_LT(m.AnkleS(m.LoadArrival()), 10.0) << name;
  }
}

TEST(SynthMotion, FlightObeysTheFlightEquations) {
  // An independent integration at a 10x finer step from the take-off state.
  for (const auto& name : kPresets) {
    const SynthMotion& m = Motion(name);
    const ImpliedAreas aero = ImpliedAreas::Load(DataDirectory() / "aero" / "thesis_implied_areas.json",
                                                 m.settings().preset.aero_model);
    const CogState start = m.Cog(0);
    flight::FlightState s{start.position.x(), start.position.y(), start.velocity.x(), start.velocity.y()};
    const double h = 1e-5;
    for (int i = 0; i < 25000; ++i) {
      const double t = i * h;
      s = flight::Rk4Step(s, t, h, [&](double, const flight::FlightState&) { return aero.At(t + h / 2); }, m.mass(),
                          1.225, 9.81);
    }
    const CogState end = m.Cog(0.25);
    EXPECT_NEAR(end.position.x(), s.x, 1e-8) << name;
    EXPECT_NEAR(end.position.y(), s.y, 1e-8) << name;
    EXPECT_NEAR(end.velocity.x(), s.Vx, 1e-8) << name;
    EXPECT_NEAR(end.velocity.y(), s.Vy, 1e-8) << name;
  }
}

TEST(SynthMotion, EdgeSpeedAndNormalVelocityAsRequested) {
  for (const auto& name : kPresets) {
    const SynthMotion& m = Motion(name);
    const PosturePreset& p = m.settings().preset;
    EXPECT_NEAR(m.push().MaxVelocity(), p.vmax, 1e-6) << name;
    // Along the track the CoG moves at the edge speed at t = 0.
    const Eigen::Vector2d v = m.Cog(0).velocity;
    EXPECT_NEAR(v.dot(Hill().Tangent(0)), p.edge_speed, 1e-9) << name;
    EXPECT_NEAR(v.dot(Hill().Normal(0)), m.NormalVelocity(0), 1e-9) << name;
  }
}

// ---- thesis targets ----

struct Target {
  std::string quantity;  // a TruthPosture name
  double at = 0;         // m of the ankle's X, or s after take-off
  double value = 0;
  std::string source;
};

double Quantity(const TruthPosture& q, const std::string& name) {
  const auto& names = TruthPostureNames();
  const auto values = TruthPostureValues(q);
  for (size_t i = 0; i < names.size(); ++i)
    if (names[i] == name) return values[i];
  ADD_FAILURE() << "no quantity " << name;
  return 0;
}

// Chapter-4 by-distance targets of a group from data/thesis_reference.json.
std::vector<Target> ChapterFourTargets(const std::string& group) {
  const Json ref = ReadJsonFile(DataDirectory() / "thesis_reference.json");
  const Json& per_metre = ref.at("experiment3_chapter4").at("per_metre_0_5m");
  const std::map<std::string, std::string> quantity = {
      {"hip_angle_eps_deg", "epsilon"}, {"leg_ski_angle_theta_deg", "theta"}, {"attack_angle_alpha_deg", "alpha"},
      {"ski_angle_gamma_deg", "gamma"}, {"leg_angle_tau_deg", "tau"},        {"trunk_angle_kappa_deg", "kappa"},
      {"beta_deg", "beta"}};
  const std::regex key("^([0-5])m(_all12)?$");
  std::vector<Target> out;
  for (const auto& [field, name] : quantity) {
    for (auto it = per_metre.at(field).begin(); it != per_metre.at(field).end(); ++it) {
      std::smatch match;
      const std::string k = it.key();
      if (!std::regex_match(k, match, key)) continue;
      const double distance = std::stod(match[1]);
      const Json& entry = it.value();
      if (entry.contains("value")) {
        out.push_back({name, distance, entry.at("value").get<double>(), field + "." + k});
      } else if (entry.contains(group)) {
        out.push_back({name, distance, entry.at(group).at("value").get<double>(), field + "." + k + "." + group});
      }
    }
  }
  return out;
}

TEST(SynthMotion, GroupPosturesReproduceChapterFourWithin1Point5Degrees) {
  for (const auto& [preset, group] : std::vector<std::pair<std::string, std::string>>{{"hip_large", "Hip_Large"},
                                                                                     {"hip_small", "Hip_Small"}}) {
    const SynthMotion& m = Motion(preset);
    const std::vector<Target> targets = ChapterFourTargets(group);
    EXPECT_EQ(targets.size(), 19u) << preset;  // every angle the file gives for the group at 0-5 m
    for (const Target& target : targets) {
      const TruthSample s = SampleTruth(m, m.TimeAnkleReachesX(target.at));
      EXPECT_NEAR(Quantity(s.posture, target.quantity), target.value, 1.5) << preset << " " << target.source;
    }
  }
}

TEST(SynthMotion, GroupTakeoffMeansAreExact) {
  // The edge values the issue lists: exact up to the knot fit (1e-6 deg).
  struct Edge { std::string preset; double epsilon, theta, tau, kappa, gamma; };
  for (const Edge& e : {Edge{"hip_large", 126.0, 83.4, 74.3, 20.3, -9.1}, Edge{"hip_small", 113.7, 88.7, 79.6, 13.3, -9.1}}) {
    const TruthSample s = SampleTruth(Motion(e.preset), 0);
    EXPECT_NEAR(s.posture.epsilon, e.epsilon, 1e-6) << e.preset;
    EXPECT_NEAR(s.posture.theta, e.theta, 1e-6) << e.preset;
    EXPECT_NEAR(s.posture.tau, e.tau, 1e-6) << e.preset;
    EXPECT_NEAR(s.posture.kappa, e.kappa, 1e-6) << e.preset;
    EXPECT_NEAR(s.posture.gamma, e.gamma, 1e-6) << e.preset;
  }
}

TEST(SynthMotion, SubjectMHReproducesTheChapterFiveFlightModel) {
  const Json ref = ReadJsonFile(DataDirectory() / "thesis_reference.json");
  const Json& knots = ref.at("experiment4_chapter5").at("posture_knots_printed");
  const std::vector<double> times = knots.at("t_s").get<std::vector<double>>();
  const std::vector<double> theta = knots.at("theta_deg").at("value").get<std::vector<double>>();
  const std::vector<double> alpha = knots.at("alpha_deg").at("value").get<std::vector<double>>();
  const std::vector<double> sigma = knots.at("sigma_deg").at("M.H.").at("value").get<std::vector<double>>();
  const SynthMotion& m = Motion("mh");
  for (size_t i = 0; i < times.size(); ++i) {
    const TruthSample s = SampleTruth(m, times[i]);
    EXPECT_NEAR(s.posture.theta, theta[i], 1.5) << "t=" << times[i];
    EXPECT_NEAR(s.posture.alpha, alpha[i], 1.5) << "t=" << times[i];
    EXPECT_NEAR(s.posture.sigma, sigma[i], 1.5) << "t=" << times[i];
  }
  EXPECT_NEAR(SampleTruth(m, 0).posture.epsilon, knots.at("eps_at_takeoff_MH_deg").at("value").get<double>(), 1e-6);
  // M.H. flexes the hip again after its maximum extension near 0.09 s (thesis 5.2.3.c): epsilon peaks
  // between 0.07 and 0.11 s.
  double best_t = 0, best = -1;
  for (double t = 0; t < 0.2; t += 0.001) {
    const double e = SampleTruth(m, t).posture.epsilon;
    if (e > best) best = e, best_t = t;
  }
  EXPECT_GT(best_t, 0.07);
  EXPECT_LT(best_t, 0.11);
}

TEST(SynthMotion, ChapterThreeJointAnglesAtTheZeroMetrePhotocell) {
  for (const auto& name : {"hip_large", "hip_small"}) {
    const TruthSample s = SampleTruth(Motion(name), 0);
    EXPECT_GE(s.posture.knee, 115) << name;
    EXPECT_LE(s.posture.knee, 125) << name;
    EXPECT_GE(s.posture.hip, 77) << name;
    EXPECT_LE(s.posture.hip, 95) << name;
  }
  // The knee extends from the crouch (~70-80 deg) in the last ~0.3 s.
  const SynthMotion& m = Motion("hip_large");
  EXPECT_LT(SampleTruth(m, -0.3).posture.knee, 85);
  EXPECT_GT(SampleTruth(m, -0.3).posture.knee, 60);
}

TEST(SynthMotion, TakeoffCogNearTableSeven) {
  // Table 7: the CoG at the ankle's X = 0 (CGx 0.40-0.42, CGy 0.68-0.74 m). Those come from the
  // chapter-5 models, which share M.H.'s leg and ski angles, so the chapter-4 groups' own postures
  // agree only roughly (Hip_Small's more upright leg puts its CoG less far forward).
  for (const auto& name : kPresets) {
    const Eigen::Vector2d cog = Motion(name).Cog(0).position;
    EXPECT_NEAR(cog.x(), 0.41, 0.09) << name;
    EXPECT_NEAR(cog.y(), 0.71, 0.06) << name;
  }
  EXPECT_NEAR(Motion("hip_large").Cog(0).position.x(), 0.41, 0.04);
  EXPECT_NEAR(Motion("hip_large").Cog(0).position.y(), 0.72, 0.02);
  EXPECT_NEAR(Motion("mh").Cog(0).position.y(), 0.74, 0.02);
}

TEST(SynthMotion, ForceStylesAcrossTheSeasonRange) {
  for (double ratio : {1.05, 1.5}) {
    SynthMotionSettings settings = synth_test::SettingsFor("hip_large");
    settings.preset.f2_f1 = ratio;
    settings.preset.vmax = 2.3;
    const auto m = synth_test::MakeMotion(settings);
    EXPECT_NEAR(m->push().MaxVelocity(), 2.3, 1e-6);
    EXPECT_GT(m->CrouchKnee(), 50);
    EXPECT_LT(m->CrouchKnee(), 95);
  }
}

TEST(SynthMotion, ImpossibleForceStyleIsAUsageError) {
  SynthMotionSettings settings = synth_test::SettingsFor("hip_large");
  settings.preset.f2_f1 = 1.0;
  settings.preset.vmax = 3.0;
  EXPECT_THROW(synth_test::MakeMotion(settings), UsageError);
}

}  // namespace
}  // namespace skjump
