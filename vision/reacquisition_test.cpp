#include "vision/reacquisition.h"

#include <cmath>

#include <gtest/gtest.h>

namespace skjump {
namespace {

TEST(FitRigid, RecoversRotationAndTranslation) {
  const double angle = 0.3;
  Eigen::Matrix2d r;
  r << std::cos(angle), -std::sin(angle), std::sin(angle), std::cos(angle);
  const Eigen::Vector2d t(12.5, -3.25);
  const std::vector<Eigen::Vector2d> from = {{0, 0}, {80, 4}, {-60, -3}};
  std::vector<Eigen::Vector2d> to;
  for (const auto& p : from) to.push_back(r * p + t);
  const auto fit = FitRigid(from, to);
  ASSERT_TRUE(fit.has_value());
  EXPECT_NEAR((fit->rotation - r).norm(), 0, 1e-12);
  EXPECT_NEAR((fit->translation - t).norm(), 0, 1e-9);
  // A third point of the same body follows: the ski tip from the toe and the tail.
  const Eigen::Vector2d tip(80, 4);
  const auto two = FitRigid({from[0], from[2]}, {to[0], to[2]});
  ASSERT_TRUE(two.has_value());
  EXPECT_NEAR(((*two)(tip) - (r * tip + t)).norm(), 0, 1e-9);
}

TEST(FitRigid, RefusesDegenerateInput) {
  EXPECT_FALSE(FitRigid({{1, 1}}, {{2, 2}}).has_value());
  EXPECT_FALSE(FitRigid({{1, 1}, {1, 1}}, {{2, 2}, {2, 2}}).has_value());
  EXPECT_FALSE(FitRigid({{1, 1}, {2, 2}}, {{2, 2}}).has_value());
}

TEST(ChooseCandidate, TakesTheOneOnTheShankCircleNotTheHip) {
  // Knee at (100, 100), shank 50 px; the hip (tracked) is also 50 px from the knee, and a
  // stray blob sits 30 px from the knee. Only the ankle candidate may be chosen.
  const Eigen::Vector2d knee(100, 100), hip(70, 60), ankle(110, 149);
  const std::vector<ReacquireCandidate> candidates = {{hip, 0.95}, {Eigen::Vector2d(120, 120), 0.9}, {ankle, 0.9}};
  const std::vector<LengthConstraint> constraints = {{knee, 50, 3}};
  const CandidateChoice choice =
      ChooseCandidate(candidates, Eigen::Vector2d(105, 140), 40, constraints, {knee, hip}, 6, 4);
  EXPECT_EQ(choice.index, 2);
  EXPECT_EQ(choice.plausible, 1);
  EXPECT_FALSE(choice.ambiguous);
}

TEST(ChooseCandidate, TwoEquallyGoodCandidatesAreAmbiguous) {
  const std::vector<ReacquireCandidate> candidates = {{Eigen::Vector2d(10, 0), 0.9}, {Eigen::Vector2d(-11, 0), 0.9}};
  const CandidateChoice choice = ChooseCandidate(candidates, Eigen::Vector2d(0, 0), 20, {}, {}, 5, 4);
  EXPECT_EQ(choice.index, -1);
  EXPECT_TRUE(choice.ambiguous);
  EXPECT_EQ(choice.plausible, 2);
  // Clearly nearer: chosen.
  const CandidateChoice clear =
      ChooseCandidate({{Eigen::Vector2d(2, 0), 0.9}, {Eigen::Vector2d(-11, 0), 0.9}}, Eigen::Vector2d(0, 0), 20, {}, {}, 5, 4);
  EXPECT_EQ(clear.index, 0);
}

TEST(ChooseCandidate, NothingBeyondTheSearchDistanceOrOnAnotherLandmark) {
  const std::vector<ReacquireCandidate> candidates = {{Eigen::Vector2d(30, 0), 0.99}, {Eigen::Vector2d(1, 1), 0.99}};
  const CandidateChoice choice =
      ChooseCandidate(candidates, Eigen::Vector2d(0, 0), 20, {}, {Eigen::Vector2d(0, 0)}, 5, 4);
  EXPECT_EQ(choice.index, -1);
  EXPECT_EQ(choice.plausible, 0);
  EXPECT_FALSE(choice.ambiguous);
}

}  // namespace
}  // namespace skjump
