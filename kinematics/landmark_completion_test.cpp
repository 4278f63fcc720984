// Unit tests of the completion of hidden landmarks: exact on rigid synthetic geometry, the side
// of the two circle intersections, no reference frames, circles that do not meet, and the
// completion inside ComputeKinematics (take-off found only with it).
#include <cmath>
#include <numbers>

#include <gtest/gtest.h>

#include "kinematics/kinematics.h"
#include "kinematics/landmark_completion.h"

namespace skjump {
namespace {

const double kNaN = std::nan("");
constexpr double kDeg = std::numbers::pi / 180;

Eigen::Vector2d Dir(double deg) { return {std::cos(deg * kDeg), std::sin(deg * kDeg)}; }

// A skier-like rigid chain moving forward: shank 0.45 m, foot 0.20 m, ski 2.5 m with the toe
// 1.1 m behind the tip and the ski 3 cm below the toe line. `mirror` flips the foot to the other
// side of the knee->toe line.
struct Truth {
  LandmarkSeries series;
  static constexpr double shank = 0.45, foot = 0.20;
};

Truth MakeTruth(int frames, bool mirror = false) {
  std::vector<std::string> names(kLandmarkNames.begin(), kLandmarkNames.end());
  std::vector<int> f(frames);
  for (int i = 0; i < frames; ++i) f[i] = 100 + i;
  Truth t{LandmarkSeries::Empty(names, f, LandmarkUnit::kMetres)};
  for (int i = 0; i < frames; ++i) {
    const double s = i / 240.0;
    const Eigen::Vector2d ankle(25 * (s - 80 / 240.0), -0.3 * s + 0.1 * std::sin(3 * s));
    const double shank_dir = 60 + 20 * std::sin(2 * s);       // ankle -> knee
    const double foot_dir = (mirror ? 180 : 0) - 10 + 8 * s;  // ankle -> toe
    const double ski_dir = -10 + 12 * s;                      // tail -> tip
    const Eigen::Vector2d knee = ankle + Truth::shank * Dir(shank_dir);
    const Eigen::Vector2d toe = ankle + Truth::foot * Dir(foot_dir);
    const Eigen::Vector2d e = Dir(ski_dir), n(-e.y(), e.x());
    const Eigen::Vector2d tip = toe + 1.1 * e - 0.03 * n, tail = toe - 1.4 * e - 0.03 * n;
    const Eigen::Vector2d hip = knee + 0.5 * Dir(100), shoulder = hip + 0.6 * Dir(40);
    const Eigen::Vector2d p[7] = {shoulder, hip, knee, ankle, toe, tip, tail};
    for (int k = 0; k < 7; ++k) t.series.points[k][i] = p[k];
  }
  return t;
}

int Index(const LandmarkSeries& s, const char* name) { return s.IndexOf(name); }

void Hide(LandmarkSeries& s, const char* name, int first_row, int last_row) {
  for (int r = first_row; r <= last_row; ++r) s.points[Index(s, name)][r] = {kNaN, kNaN};
}

const CompletedLandmark& Entry(const LandmarkCompletion& c, const std::string& name) {
  for (const CompletedLandmark& l : c.completed)
    if (l.landmark == name) return l;
  throw std::runtime_error("no entry " + name);
}

TEST(LandmarkCompletion, ExactOnRigidGeometry) {
  const Truth truth = MakeTruth(60);
  LandmarkSeries observed = truth.series;
  Hide(observed, "ankle", 20, 32);
  Hide(observed, "ski_tail", 20, 40);
  Hide(observed, "toe", 38, 39);  // the tail cannot be placed without the toe
  Hide(observed, "ski_tip", 50, 59);  // out of the picture
  const LandmarkCompletion c = CompleteHiddenLandmarks(observed, {});
  ASSERT_EQ(c.completed.size(), 3u);
  const CompletedLandmark& tail = Entry(c, "ski_tail");
  const CompletedLandmark& tip = Entry(c, "ski_tip");
  const CompletedLandmark& ankle = Entry(c, "ankle");
  EXPECT_TRUE(tail.problem.empty());
  EXPECT_EQ(tail.reference_frames, 60 - 21 - 10);  // toe hidden only where the tail is hidden too
  EXPECT_EQ(tip.reference_frames, tail.reference_frames);
  EXPECT_EQ(tip.method, "rigid ski group (toe, ski_tail)");
  ASSERT_EQ(tip.frames.size(), 10u);
  EXPECT_EQ(tip.frames.front(), 150);
  EXPECT_NEAR(tip.geometry[0], (1.1 * -1.4 + 0.03 * 0.03) / std::hypot(1.4, 0.03), 1e-12);
  EXPECT_EQ(tail.frames.size(), 19u);              // 21 hidden minus the two without a toe
  EXPECT_EQ(tail.frames.front(), 120);
  EXPECT_EQ(tail.frames.back(), 140);
  // The tail in the toe->tip frame: toe->tip = 1.1 e - 0.03 n, toe->tail = -1.4 e - 0.03 n.
  const double tip_len = std::hypot(1.1, 0.03);
  EXPECT_NEAR(tail.geometry[0], (-1.4 * 1.1 + 0.03 * 0.03) / tip_len, 1e-12);
  EXPECT_NEAR(tail.geometry[1], (1.1 * -0.03 - (-0.03) * -1.4) / tip_len, 1e-12);
  EXPECT_EQ(ankle.frames.size(), 13u);
  EXPECT_NEAR(ankle.geometry[0], Truth::shank, 1e-12);
  EXPECT_NEAR(ankle.geometry[1], Truth::foot, 1e-12);
  const int ia = Index(c.series, "ankle"), it = Index(c.series, "ski_tail"), io = Index(c.series, "toe");
  const int ip = Index(c.series, "ski_tip");
  for (int r = 0; r < 60; ++r) {
    EXPECT_NEAR((c.series.points[ip][r] - truth.series.points[ip][r]).norm(), 0, 1e-12) << "tip row " << r;
    EXPECT_NEAR((c.series.points[ia][r] - truth.series.points[ia][r]).norm(), 0, 1e-12) << "ankle row " << r;
    if (r == 38 || r == 39) {
      EXPECT_TRUE(std::isnan(c.series.points[it][r].x()));
      EXPECT_TRUE(std::isnan(c.series.points[io][r].x()));
    } else {
      EXPECT_NEAR((c.series.points[it][r] - truth.series.points[it][r]).norm(), 0, 1e-12) << "tail row " << r;
    }
  }
  EXPECT_TRUE(std::isnan(c.series.quality[ia][25]));
  // The other landmarks are untouched.
  for (const char* name : {"shoulder", "hip", "knee"})
    for (int r = 0; r < 60; ++r)
      EXPECT_EQ(c.series.points[Index(c.series, name)][r], observed.points[Index(observed, name)][r]);
}

TEST(LandmarkCompletion, ChoosesTheSideOfTheReferenceFrames) {
  for (const bool mirror : {false, true}) {
    const Truth truth = MakeTruth(40, mirror);
    LandmarkSeries observed = truth.series;
    Hide(observed, "ankle", 10, 20);
    const LandmarkCompletion c = CompleteHiddenLandmarks(observed, {});
    const CompletedLandmark& ankle = Entry(c, "ankle");
    ASSERT_EQ(ankle.geometry.size(), 3u);
    const int ia = Index(c.series, "ankle");
    for (int r = 10; r <= 20; ++r)
      EXPECT_NEAR((c.series.points[ia][r] - truth.series.points[ia][r]).norm(), 0, 1e-12)
          << (mirror ? "mirrored" : "normal") << " row " << r;
    // Toe ahead of the ankle: the ankle lies clockwise of knee->toe (negative cross product);
    // mirrored (toe behind), counter-clockwise.
    EXPECT_EQ(ankle.geometry[2], mirror ? 1.0 : -1.0);
  }
}

TEST(LandmarkCompletion, NothingWithoutReferenceFrames) {
  const Truth truth = MakeTruth(30);
  LandmarkSeries observed = truth.series;
  Hide(observed, "ankle", 4, 29);      // 4 frames with knee, ankle, toe: fewer than 5
  Hide(observed, "ski_tail", 0, 25);   // 4 frames with the ski group
  const LandmarkCompletion c = CompleteHiddenLandmarks(observed, {});
  for (const char* name : {"ankle", "ski_tail"}) {
    const CompletedLandmark& e = Entry(c, name);
    EXPECT_EQ(e.reference_frames, 4) << name;
    EXPECT_TRUE(e.frames.empty()) << name;
    EXPECT_NE(e.problem.find("only 4 frames"), std::string::npos) << e.problem;
    const int i = Index(c.series, name);
    for (int r = 0; r < 30; ++r)
      EXPECT_EQ(std::isnan(c.series.points[i][r].x()), std::isnan(observed.points[i][r].x())) << name << " " << r;
  }
  // With a lower threshold the same data are completed.
  LandmarkCompletionOptions o;
  o.min_reference_frames = 4;
  EXPECT_EQ(Entry(CompleteHiddenLandmarks(observed, o), "ankle").frames.size(), 26u);
  // A series without the ski group: no entry for it, nothing changed.
  LandmarkSeries body = LandmarkSeries::Empty({"hip", "knee", "ankle"}, {1, 2, 3}, LandmarkUnit::kMetres);
  EXPECT_TRUE(CompleteHiddenLandmarks(body, {}).completed.empty());
  // Pixels are refused.
  LandmarkSeries px = observed;
  px.unit = LandmarkUnit::kPixels;
  EXPECT_THROW(CompleteHiddenLandmarks(px, {}), std::invalid_argument);
}

TEST(LandmarkCompletion, CirclesThatDoNotMeetLeaveTheAnkleMissing) {
  const Truth truth = MakeTruth(30);
  LandmarkSeries observed = truth.series;
  Hide(observed, "ankle", 10, 14);
  const int ik = Index(observed, "knee"), io = Index(observed, "toe"), ia = Index(observed, "ankle");
  // Row 11: knee moved 5 cm beyond reach (out of range by more than the 1 cm tolerance);
  // row 12: 0.5 cm beyond reach (within it: the tangent point on the knee-toe line);
  // row 13: knee almost on the toe (closer than shank - foot by more than the tolerance).
  auto push_knee = [&](int r, double beyond) {
    const Eigen::Vector2d u = (observed.points[ik][r] - observed.points[io][r]).normalized();
    observed.points[ik][r] = observed.points[io][r] + (Truth::shank + Truth::foot + beyond) * u;
  };
  push_knee(11, 0.05);
  push_knee(12, 0.005);
  observed.points[ik][13] = observed.points[io][13] + Eigen::Vector2d(0.05, 0.0);
  const LandmarkCompletion c = CompleteHiddenLandmarks(observed, {});
  const CompletedLandmark& ankle = Entry(c, "ankle");
  EXPECT_EQ(ankle.unreachable, (std::vector<int>{111, 113}));
  EXPECT_EQ(ankle.frames, (std::vector<int>{110, 112, 114}));
  EXPECT_TRUE(std::isnan(c.series.points[ia][11].x()));
  EXPECT_TRUE(std::isnan(c.series.points[ia][13].x()));
  // Tangent: on the knee-toe line at the shank length from the knee.
  const Eigen::Vector2d k = c.series.points[ik][12], a = c.series.points[ia][12], t = c.series.points[io][12];
  EXPECT_NEAR((a - k).norm(), Truth::shank, 1e-12);
  EXPECT_NEAR((a - k).x() * (t - k).y() - (a - k).y() * (t - k).x(), 0, 1e-12);
  EXPECT_NEAR((c.series.points[ia][10] - truth.series.points[ia][10]).norm(), 0, 1e-12);
}

TEST(LandmarkCompletion, FlaggedSamplesAreNotTrusted) {
  const Truth truth = MakeTruth(40);
  LandmarkSeries observed = truth.series;
  for (auto& q : observed.quality) q.assign(observed.rows(), 1.0);
  const int ia = Index(observed, "ankle"), io = Index(observed, "toe"), ik = Index(observed, "knee");
  // Rows 10-12: the ankle is a flagged guess 1 cm off; row 12's toe is flagged too, so that
  // ankle cannot be completed and keeps its (flagged) value. Row 30: a flagged knee 5 cm off
  // with a trusted ankle: not a reference (the median would not notice one, so it is checked
  // through the reference count) and the trusted ankle is kept.
  for (int r = 10; r <= 12; ++r) {
    observed.points[ia][r] += Eigen::Vector2d(0.01, 0);
    observed.quality[ia][r] = 0.1;
  }
  observed.quality[io][12] = 0.3;
  observed.points[ik][30] += Eigen::Vector2d(0, 0.05);
  observed.quality[ik][30] = 0.2;
  const LandmarkCompletion c = CompleteHiddenLandmarks(observed, {});
  const CompletedLandmark& ankle = Entry(c, "ankle");
  EXPECT_EQ(ankle.reference_frames, 40 - 3 - 1);
  EXPECT_EQ(ankle.frames, (std::vector<int>{110, 111}));
  EXPECT_EQ(ankle.replaced_flagged, (std::vector<int>{110, 111}));
  for (int r = 10; r <= 11; ++r)
    EXPECT_NEAR((c.series.points[ia][r] - truth.series.points[ia][r]).norm(), 0, 1e-12) << r;
  EXPECT_EQ(c.series.points[ia][12], observed.points[ia][12]);
  EXPECT_EQ(c.series.points[ia][30], observed.points[ia][30]);
  // With min_quality 0 the flags are ignored: the flagged guesses stay.
  LandmarkCompletionOptions o;
  o.min_quality = 0;
  EXPECT_TRUE(Entry(CompleteHiddenLandmarks(observed, o), "ankle").frames.empty());
}

TEST(LandmarkCompletion, ComputeKinematicsFindsTheTakeoffOnlyWithCompletion) {
  // The ankle crosses X = 0 at row 80 (frame 180): hide it in rows 70-90.
  const Truth truth = MakeTruth(200);
  LandmarkSeries observed = truth.series;
  Hide(observed, "ankle", 70, 90);
  Hide(observed, "ski_tail", 70, 100);
  KinematicsOptions o;
  o.cutoff_mode = CutoffMode::kNone;
  const Json athlete = {{"name", "walker"}, {"height", 1.75}, {"body_mass", 61.6}, {"equipment", Json::array()}};  // walking, no skis
  const VideoSegmentModel model =
      BuildVideoSegmentModel(AnthropometricTable::Winter1990(), ParseAthlete(athlete, ".", "test"));
  const KinematicsResult with = ComputeKinematics(observed, 240, model, o);
  ASSERT_TRUE(with.takeoff) << with.takeoff_problem;
  ASSERT_EQ(with.completed.size(), 3u);  // ski_tail, ski_tip (nothing to do), ankle
  EXPECT_NEAR(with.takeoff->frame, 180, 1e-6);
  o.complete_landmarks = false;
  const KinematicsResult without = ComputeKinematics(observed, 240, model, o);
  EXPECT_FALSE(without.takeoff);
  EXPECT_TRUE(without.completed.empty());
  // The take-off values equal those of the unhidden truth.
  const KinematicsResult reference = ComputeKinematics(truth.series, 240, model, o);
  ASSERT_TRUE(reference.takeoff);
  for (const char* q : {"tau", "gamma", "theta", "knee", "CGx", "Vx"})
    EXPECT_NEAR(with.takeoff->values.at(q), reference.takeoff->values.at(q), 1e-9) << q;
}

}  // namespace
}  // namespace skjump
