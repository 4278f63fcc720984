// ComputeKinematics on analytic trajectories: landmark paths built from known segment angles,
// so every angle, the CoG, the velocities and the events have exact expected values.
#include "kinematics/kinematics.h"

#include <cmath>
#include <numbers>

#include <gtest/gtest.h>

#include "core/error.h"
#include "kinematics/angles.h"
#include "kinematics/kinematics_output.h"

namespace skjump {
namespace {

constexpr double kFps = 240;
constexpr double kTakeoffFrame = 80.3;  // the ankle's X = 0 at t = 0
constexpr double kDeg = std::numbers::pi / 180;

double Wrap180(double a) { return WrapDeg(a, -180); }

// The analytic jumper: time t in s relative to take-off.
struct Pose {
  Eigen::Vector2d shoulder, hip, knee, ankle, toe, tip, tail;
};
double Shank(double t) { return 60 + 20 * t + 30 * t * t; }
double Thigh(double t) { return 140 - 40 * t; }
double Kappa(double t) { return 20 + 15 * std::sin(3 * t); }
double Foot(double t) { return 175 + 30 * t; }  // through 180 degrees: must be unwrapped
double Gamma(double t) { return -9 + 20 * t * t; }
Eigen::Vector2d Dir(double deg) { return {std::cos(deg * kDeg), std::sin(deg * kDeg)}; }

Pose PoseAt(double t) {
  Pose p;
  p.ankle = {24 * t + 0.5 * t * t, 0.1 - 4 * t - 2 * t * t};
  p.knee = p.ankle + 0.43 * Dir(Shank(t));
  p.hip = p.knee + 0.43 * Dir(Thigh(t));
  p.shoulder = p.hip + 0.50 * Dir(Kappa(t));
  p.toe = p.ankle - 0.23 * Dir(Foot(t));
  p.tail = p.ankle + Eigen::Vector2d(0, -0.1) - 0.9 * Dir(Gamma(t));
  p.tip = p.tail + 2.555 * Dir(Gamma(t));
  return p;
}

std::array<Eigen::Vector2d, 7> AsArray(const Pose& p) { return {p.shoulder, p.hip, p.knee, p.ankle, p.toe, p.tip, p.tail}; }

double TimeOfFrame(double frame) { return (frame - kTakeoffFrame) / kFps; }

LandmarkSeries Series(int first, int last, int step = 1) {
  std::vector<std::string> names(kLandmarkNames.begin(), kLandmarkNames.end());
  std::vector<int> frames;
  for (int f = first; f <= last; f += step) frames.push_back(f);
  LandmarkSeries s = LandmarkSeries::Empty(names, frames, LandmarkUnit::kMetres);
  for (size_t r = 0; r < frames.size(); ++r) {
    const auto pts = AsArray(PoseAt(TimeOfFrame(frames[r])));
    for (size_t i = 0; i < 7; ++i) s.points[i][r] = pts[i];
  }
  return s;
}

Athlete ThesisAthlete() {
  const Json json = {{"name", "model"}, {"height", 1.75}, {"body_mass", 61.6}, {"equipment", "thesis_table6.json"}};
  return ParseAthlete(json, std::string(SKJUMP_SOURCE_DIR) + "/data/equipment", "test");
}

VideoSegmentModel Model() { return BuildVideoSegmentModel(AnthropometricTable::Winter1990(), ThesisAthlete()); }

KinematicsOptions Unfiltered() {
  KinematicsOptions o;
  o.cutoff_mode = CutoffMode::kNone;
  return o;
}

// The expected angles at time t from the construction (not through the code's formulas).
std::map<std::string, double> ExpectedAngles(double t) {
  const Pose p = PoseAt(t);
  const Eigen::Vector2d leg = p.hip - p.ankle;
  const double tau = std::atan2(leg.y(), leg.x()) / kDeg;
  std::map<std::string, double> e;
  e["gamma"] = Gamma(t);
  e["kappa"] = Kappa(t);
  e["tau"] = tau;
  e["theta"] = tau - Gamma(t);
  e["epsilon"] = 180 + Kappa(t) - tau;
  e["sigma"] = tau - Kappa(t);
  e["thigh"] = Thigh(t);
  e["shank"] = Shank(t);
  e["foot"] = Foot(t);
  e["knee"] = std::abs(Wrap180(Thigh(t) - (Shank(t) + 180)));
  e["hip"] = std::abs(Wrap180(Kappa(t) - (Thigh(t) + 180)));
  return e;
}

Eigen::Vector2d ExactCg(const VideoSegmentModel& model, double t) { return CentreOfGravity(model, AsArray(PoseAt(t))); }
Eigen::Vector2d ExactCgVelocity(const VideoSegmentModel& model, double t) {
  const double h = 1e-5;
  return (ExactCg(model, t + h) - ExactCg(model, t - h)) / (2 * h);
}

TEST(Kinematics, UnfilteredAnglesCogAndVelocitiesMatchTheConstruction) {
  const VideoSegmentModel model = Model();
  const KinematicsResult r = ComputeKinematics(Series(0, 180), kFps, model, Unfiltered());
  const KinematicsTable& k = r.frames;
  ASSERT_EQ(k.rows(), 181u);
  EXPECT_TRUE(r.ski_trial);
  EXPECT_TRUE(r.omitted.empty());
  double worst_angle = 0, worst_v = 0;
  for (size_t i = 0; i < k.rows(); ++i) {
    const double t = TimeOfFrame(k.frames[i]);
    EXPECT_NEAR(k.t[i], k.frames[i] / kFps, 1e-12);
    for (const auto& [name, value] : ExpectedAngles(t)) {
      // Angles are continuous series; compare modulo 360 (the construction's foot passes 180).
      const double diff = Wrap180(k.Column(name)[i] - value);
      EXPECT_NEAR(diff, 0, 1e-9) << name << " frame " << k.frames[i];
      worst_angle = std::max(worst_angle, std::abs(diff));
    }
    const Eigen::Vector2d cg = ExactCg(model, t);
    EXPECT_NEAR(k.Column("CGx")[i], cg.x(), 1e-12);
    EXPECT_NEAR(k.Column("CGy")[i], cg.y(), 1e-12);
    const Eigen::Vector2d v = ExactCgVelocity(model, t);
    const double tol = k.one_sided[i] ? 5e-3 : 1e-3;  // O(h^2) differences
    EXPECT_NEAR(k.Column("Vx")[i], v.x(), tol) << i;
    EXPECT_NEAR(k.Column("Vy")[i], v.y(), tol) << i;
    worst_v = std::max(worst_v, std::abs(k.Column("Vy")[i] - v.y()));
    EXPECT_NEAR(k.Column("V")[i], v.norm(), tol);
    EXPECT_NEAR(k.Column("beta")[i], std::atan2(v.y(), v.x()) / kDeg, 0.01);
    EXPECT_NEAR(k.Column("alpha")[i], Gamma(t) - std::atan2(v.y(), v.x()) / kDeg, 0.01);
    EXPECT_NEAR(k.Column("kappa_dot")[i], 45 * std::cos(3 * t) / kDeg * kDeg * 1.0, k.one_sided[i] ? 0.05 : 0.01);
  }
  // No 360-degree jump anywhere in the foot angle, which passes 180 degrees.
  const auto& foot = k.Column("foot");
  for (size_t i = 1; i < k.rows(); ++i) EXPECT_LT(std::abs(foot[i] - foot[i - 1]), 1.0);
  // The CoG velocity's quadratic end fit spans 0.1 s: 25 samples, the 12 at each end flagged.
  EXPECT_TRUE(k.one_sided.front() && k.one_sided[11] && k.one_sided[169] && k.one_sided.back());
  EXPECT_FALSE(k.one_sided[12] || k.one_sided[90] || k.one_sided[168]);
  std::printf("unfiltered: worst angle error %.2e deg, worst Vy error %.2e m/s\n", worst_angle, worst_v);
}

TEST(Kinematics, TakeoffByDistanceAndPhotocellAreInterpolatedBetweenFrames) {
  const VideoSegmentModel model = Model();
  KinematicsOptions o = Unfiltered();
  o.t0 = -0.5;
  o.photocell_time = o.t0 + kTakeoffFrame / kFps + 0.003;
  const KinematicsResult r = ComputeKinematics(Series(0, 180), kFps, model, o);
  ASSERT_TRUE(r.takeoff) << r.takeoff_problem;
  EXPECT_NEAR(r.takeoff->frame, kTakeoffFrame, 1e-6);
  EXPECT_NEAR(r.takeoff->t, o.t0 + kTakeoffFrame / kFps, 1e-8);
  for (const auto& [name, value] : ExpectedAngles(0)) EXPECT_NEAR(r.takeoff->values.at(name), value, 2e-4) << name;
  EXPECT_NEAR(r.takeoff->values.at("ankle_x"), 0, 1e-9);
  ASSERT_TRUE(r.photocell_0m) << r.photocell_problem;
  EXPECT_NEAR(r.photocell_0m->knee_0m, ExpectedAngles(0.003).at("knee"), 2e-4);
  EXPECT_NEAR(r.photocell_0m->hip_0m, ExpectedAngles(0.003).at("hip"), 2e-4);
  EXPECT_NEAR(r.photocell_0m->minus_takeoff, 0.003, 1e-8);
  ASSERT_EQ(r.by_distance.size(), 6u);
  const Eigen::Vector2d v0 = ExactCgVelocity(model, 0);
  for (const DistanceSample& d : r.by_distance) {
    ASSERT_TRUE(d.sample) << d.problem;
    const double t = -24 + std::sqrt(576 + 2 * d.distance);  // 24 t + t^2 / 2 = d
    EXPECT_NEAR(d.sample->t, o.t0 + kTakeoffFrame / kFps + t, 1e-8) << d.distance;
    for (const auto& [name, value] : ExpectedAngles(t)) EXPECT_NEAR(d.sample->values.at(name), value, 2e-4) << name;
    const Eigen::Vector2d v = ExactCgVelocity(model, t);
    EXPECT_NEAR(d.sample->values.at("dVx"), v.x() - v0.x(), 2e-3);
    EXPECT_NEAR(d.sample->values.at("dVy"), v.y() - v0.y(), 2e-3);
    EXPECT_NEAR(d.sample->values.at("DCGy"), ExactCg(model, t).y() - ExactCg(model, 0).y(), 1e-6);
  }
  const double t5 = -24 + std::sqrt(576 + 10.0);
  EXPECT_NEAR(r.delta_kappa, Kappa(t5) - Kappa(0), 2e-4);
  EXPECT_NEAR(r.delta_tau, ExpectedAngles(t5).at("tau") - ExpectedAngles(0).at("tau"), 2e-4);
  // The posture row and the files.
  const std::vector<double> row = TakeoffPostureRow(r);
  ASSERT_EQ(row.size(), TakeoffPostureColumns().size());
  EXPECT_NEAR(row[0], r.takeoff->t, 0);
  const std::string csv = KinematicsCsvText(r);
  EXPECT_EQ(csv.substr(0, csv.find('\n')),
            "frame,t,shoulder_x,shoulder_y,hip_x,hip_y,knee_x,knee_y,ankle_x,ankle_y,toe_x,toe_y,ski_tip_x,ski_tip_y,"
            "ski_tail_x,ski_tail_y,CGx,CGy,Vx,Vy,V,beta,gamma,alpha,tau,kappa,theta,epsilon,sigma,knee,hip,thigh,shank,"
            "foot,kappa_dot,tau_dot");
  const std::string by = ByDistanceCsvText(r, "jump 1");
  EXPECT_EQ(std::count(by.begin(), by.end(), '\n'), 8);  // header, units row, 0..5 m
  EXPECT_EQ(by.substr(0, by.find(',', by.find('\n'))), "trial,distance,frame,t,CGx,CGy,Vx,Vy,V,beta,gamma,alpha,tau,kappa,theta,"
            "epsilon,sigma,knee,hip,thigh,shank,foot,kappa_dot,tau_dot,dVx,dVy,DCGy\n# units");
  EXPECT_NE(by.find("\njump 1,0,"), std::string::npos);  // distances in whole metres
  const Json json = KinematicsJson(r);
  EXPECT_NEAR(json.at("takeoff").at("epsilon").get<double>(), r.takeoff->values.at("epsilon"), 0);
  EXPECT_EQ(json.at("by_distance").size(), 6u);
}

TEST(Kinematics, EveryOtherFrameDigitisedGivesTheSameEvents) {
  const KinematicsResult r = ComputeKinematics(Series(0, 180, 2), kFps, Model(), Unfiltered());
  EXPECT_EQ(r.frame_step, 2);
  EXPECT_EQ(r.sample_rate, 120);
  ASSERT_TRUE(r.takeoff);
  EXPECT_NEAR(r.takeoff->frame, kTakeoffFrame, 1e-5);
  EXPECT_NEAR(r.takeoff->values.at("kappa"), Kappa(0), 1e-3);
}

// With the study's 6 Hz filter: a short gap changes nothing that matters; a long one is
// reported instead of a guessed posture.
TEST(Kinematics, GapsAroundTheTakeoff) {
  const VideoSegmentModel model = Model();
  KinematicsOptions o;  // 6 Hz, order 2, max gap 5
  const KinematicsResult full = ComputeKinematics(Series(0, 180), kFps, model, o);
  ASSERT_TRUE(full.takeoff);
  std::printf("6 Hz filter bias at take-off (analytic trajectory):");
  for (const auto& [name, value] : ExpectedAngles(0))
    std::printf(" %s %+.4f", name.c_str(), full.takeoff->values.at(name) - value);
  std::printf(" deg\n");

  LandmarkSeries gap3 = Series(0, 180);
  for (auto& track : gap3.points)
    for (int f = 78; f <= 80; ++f) track[f] = Eigen::Vector2d(std::nan(""), std::nan(""));
  const KinematicsResult with3 = ComputeKinematics(gap3, kFps, model, o);
  ASSERT_TRUE(with3.takeoff) << with3.takeoff_problem;
  ASSERT_EQ(with3.gaps.size(), 7u);
  EXPECT_TRUE(with3.gaps[0].filled);
  EXPECT_EQ(with3.gaps[0].first_frame, 78);
  EXPECT_EQ(with3.gaps[0].frames, 3);
  double worst = 0;
  for (const auto& [name, value] : ExpectedAngles(0))
    worst = std::max(worst, std::abs(with3.takeoff->values.at(name) - full.takeoff->values.at(name)));
  EXPECT_LT(worst, 0.2);
  std::printf("3-frame gap at take-off: worst posture change %.4f deg\n", worst);

  LandmarkSeries gap40 = Series(0, 180);
  for (auto& track : gap40.points)
    for (int f = 60; f < 100; ++f) track[f] = Eigen::Vector2d(std::nan(""), std::nan(""));
  const KinematicsResult with40 = ComputeKinematics(gap40, kFps, model, o);
  EXPECT_FALSE(with40.takeoff);
  EXPECT_NE(with40.takeoff_problem.find("cannot be computed"), std::string::npos) << with40.takeoff_problem;
  EXPECT_NE(with40.takeoff_problem.find("'ankle'"), std::string::npos) << with40.takeoff_problem;
  EXPECT_NE(with40.takeoff_problem.find("missing in frames 60-99 (40 frames"), std::string::npos) << with40.takeoff_problem;
  EXPECT_THROW(TakeoffPostureRow(with40), InputError);
  EXPECT_FALSE(with40.gaps[0].filled);
  std::printf("40-frame gap: %s\n", with40.takeoff_problem.c_str());

  // Only the shoulder lost around the take-off: the ankle event exists, the posture does not.
  LandmarkSeries shoulder = Series(0, 180);
  for (int f = 70; f < 90; ++f) shoulder.points[0][f] = Eigen::Vector2d(std::nan(""), std::nan(""));
  const KinematicsResult ws = ComputeKinematics(shoulder, kFps, model, o);
  EXPECT_FALSE(ws.takeoff);
  EXPECT_NE(ws.takeoff_problem.find("'shoulder' is missing"), std::string::npos) << ws.takeoff_problem;
  EXPECT_NE(ws.takeoff_problem.find("kappa"), std::string::npos) << ws.takeoff_problem;
}

TEST(Kinematics, FlaggedSamplesAreGapsNotData) {
  const VideoSegmentModel model = Model();
  const KinematicsOptions o;  // 6 Hz, max gap 5
  LandmarkSeries missing = Series(0, 180), flagged = Series(0, 180);
  for (int f = 78; f <= 80; ++f) {
    missing.points[2][f] = Eigen::Vector2d(std::nan(""), std::nan(""));
    flagged.points[2][f] += Eigen::Vector2d(0.3, -0.2);  // a tracker's guess, 30 cm off
    flagged.quality[2][f] = 0.2;
  }
  flagged.quality[2][90] = 0.9;  // trusted samples keep their quality and their place
  const KinematicsResult a = ComputeKinematics(missing, kFps, model, o);
  const KinematicsResult b = ComputeKinematics(flagged, kFps, model, o);
  ASSERT_EQ(b.gaps.size(), 1u);
  EXPECT_EQ(b.gaps[0].landmark, "knee");
  EXPECT_EQ(b.gaps[0].first_frame, 78);
  EXPECT_TRUE(b.gaps[0].filled);
  EXPECT_EQ(a.frames.Column("knee"), b.frames.Column("knee"));
  EXPECT_EQ(a.frames.Column("CGy"), b.frames.Column("CGy"));
}

TEST(Kinematics, SplitAtTakeoffKeepsTheAccelerationJumpOutOfBothSides) {
  // The construction with the whole body dropping at 20 m/s^2 more from the take-off on: the
  // acceleration jumps at t = 0 as when the contact force ends.
  const VideoSegmentModel model = Model();
  LandmarkSeries s = Series(0, 180);
  for (size_t r = 0; r < s.rows(); ++r) {
    const double t = TimeOfFrame(s.frames[r]);
    for (auto& track : s.points) track[r].y() -= t > 0 ? 10 * t * t : 0;
  }
  KinematicsOptions across;  // the study's 6 Hz across the take-off
  KinematicsOptions split = across;
  split.split_at_takeoff = true;
  const KinematicsResult a = ComputeKinematics(s, kFps, model, across);
  const KinematicsResult b = ComputeKinematics(s, kFps, model, split);
  ASSERT_TRUE(a.takeoff && b.takeoff);
  EXPECT_FALSE(a.split_frame);
  EXPECT_EQ(b.split_frame, 81);  // the first frame after kTakeoffFrame 80.3
  const double vy = ExactCgVelocity(model, 0).y();
  const double error_across = a.takeoff->values.at("Vy") - vy, error_split = b.takeoff->values.at("Vy") - vy;
  std::printf("Vy at the take-off, 6 Hz: across %+.4f m/s, split %+.4f m/s\n", error_across, error_split);
  EXPECT_GT(std::abs(error_across), 0.1);
  EXPECT_LT(std::abs(error_split), 0.02);
  // A side shorter than a filterable run stays joined (the feet seen just before the take-off).
  LandmarkSeries late = s;
  for (int f = 0; f < 78; ++f) late.points[3][f] = Eigen::Vector2d(std::nan(""), std::nan(""));
  const KinematicsResult c = ComputeKinematics(late, kFps, model, split);
  ASSERT_TRUE(c.takeoff) << c.takeoff_problem;
  EXPECT_TRUE(c.dropped.empty());
}

TEST(Kinematics, AWalkingTrialWithoutSkisOmitsTheSkiQuantities) {
  const LandmarkSeries all = Series(0, 180);
  LandmarkSeries legs = LandmarkSeries::Empty({"hip", "knee", "ankle", "toe"}, all.frames, LandmarkUnit::kMetres);
  for (size_t i = 0; i < 4; ++i) legs.points[i] = all.points[i + 1];
  const Json json = {{"name", "walker"}, {"height", 1.75}, {"body_mass", 70.0}, {"equipment", Json::array()}};  // walking, no skis
  const KinematicsResult r = ComputeKinematics(legs, 100, ParseAthlete(json, ".", "test"), Unfiltered());
  EXPECT_FALSE(r.ski_trial);
  EXPECT_FALSE(r.frames.Has("gamma") || r.frames.Has("alpha") || r.frames.Has("theta") || r.frames.Has("CGx") ||
               r.frames.Has("kappa") || r.frames.Has("hip"));
  ASSERT_TRUE(r.frames.Has("knee") && r.frames.Has("tau") && r.frames.Has("thigh") && r.frames.Has("foot") &&
              r.frames.Has("tau_dot"));
  for (size_t i = 0; i < r.frames.rows(); ++i)
    EXPECT_NEAR(r.frames.Column("knee")[i], ExpectedAngles(TimeOfFrame(i)).at("knee"), 1e-9);
  EXPECT_FALSE(r.omitted.empty());
  const std::string csv = KinematicsCsvText(r);
  EXPECT_EQ(csv.substr(0, csv.find('\n')),
            "frame,t,hip_x,hip_y,knee_x,knee_y,ankle_x,ankle_y,toe_x,toe_y,tau,knee,thigh,shank,foot,tau_dot");
  EXPECT_FALSE(KinematicsJson(r).contains("takeoff"));
}

TEST(Kinematics, BadOptionsAndDataAreRefused) {
  const VideoSegmentModel model = Model();
  const LandmarkSeries s = Series(0, 180);
  KinematicsOptions o;
  o.cutoff_hz = 130;
  EXPECT_THROW(ComputeKinematics(s, kFps, model, o), UsageError);
  o.cutoff_hz = 6;
  o.order = 0;
  EXPECT_THROW(ComputeKinematics(s, kFps, model, o), UsageError);
  EXPECT_THROW(ComputeKinematics(s, 0, model, KinematicsOptions{}), UsageError);
  EXPECT_THROW(ComputeKinematics(Series(0, 1), kFps, model, KinematicsOptions{}), InputError);
  // A run too short to filter is dropped and reported.
  LandmarkSeries shortrun = Series(0, 180);
  for (int f = 100; f <= 180; ++f)
    if (f < 150 || f > 155) shortrun.points[4][f] = Eigen::Vector2d(std::nan(""), std::nan(""));
  const KinematicsResult r = ComputeKinematics(shortrun, kFps, model, KinematicsOptions{});
  ASSERT_EQ(r.dropped.size(), 1u);
  EXPECT_EQ(r.dropped[0].landmark, "toe");
  EXPECT_EQ(r.dropped[0].first_frame, 150);
  EXPECT_TRUE(std::isnan(r.frames.Column("toe_x")[152]));
}

TEST(Kinematics, AutoCutoffIsReportedPerCoordinate) {
  KinematicsOptions o;
  o.cutoff_mode = CutoffMode::kAuto;
  const KinematicsResult r = ComputeKinematics(Series(0, 180), kFps, Model(), o);
  ASSERT_EQ(r.filter.size(), 14u);
  for (const CoordinateFilter& f : r.filter) {
    ASSERT_TRUE(f.residual);
    EXPECT_GT(f.cutoff_hz, 0.4);
    EXPECT_LE(f.cutoff_hz, 60.0 + 1e-9);
  }
  EXPECT_TRUE(KinematicsJson(r).at("filter").at("coordinates").contains("ankle_x"));
}

}  // namespace
}  // namespace skjump
