#pragma once
// Finding a lost landmark again (it was hidden, e.g. the feet and skis behind the in-run
// barrier, and comes back into view): the geometry part, as pure functions.
//
//  - FitRigid / Rigid2: the skis, the boot's toe and the ski's ends move as one rigid body in
//    the athlete's plane; two of them tracked give the third's position through the
//    rotation + translation that maps the seed frame's positions onto the current ones.
//  - ChooseCandidate: of the marker-like (or template-like) places found near a prediction,
//    the one that agrees with every known segment length to a tracked neighbour, is not on
//    another tracked landmark, and is clearly nearer the prediction than any rival. When two
//    places are about equally good, none is chosen: a lost point stays lost rather than be
//    guessed (a later frame may be unambiguous).
#include <optional>
#include <vector>

#include <Eigen/Core>

namespace skjump {

// p -> rotation * p + translation (a proper rotation, no scale).
struct Rigid2 {
  Eigen::Matrix2d rotation = Eigen::Matrix2d::Identity();
  Eigen::Vector2d translation = Eigen::Vector2d::Zero();
  Eigen::Vector2d operator()(const Eigen::Vector2d& p) const { return rotation * p + translation; }
};

// Least-squares rigid motion mapping from[i] onto to[i] (at least two pairs, not all at one
// point); nothing when the pairs cannot fix a rotation.
std::optional<Rigid2> FitRigid(const std::vector<Eigen::Vector2d>& from, const std::vector<Eigen::Vector2d>& to);

// The lost point must lie `length` px (within tolerance_px) from a tracked `anchor`.
struct LengthConstraint {
  Eigen::Vector2d anchor = Eigen::Vector2d::Zero();
  double length = 0;
  double tolerance_px = 0;
};

struct ReacquireCandidate {
  Eigen::Vector2d position = Eigen::Vector2d::Zero();
  double score = 0;  // how much it looks like the landmark (NCC), informative only
};

struct CandidateChoice {
  int index = -1;           // into the candidates, -1 = none chosen
  int plausible = 0;        // candidates that passed every constraint
  bool ambiguous = false;   // more than one passed and none was clearly nearest
};

// Picks the candidate for a lost point predicted at `predicted`: it must lie within
// `max_distance` px of the prediction, satisfy every length constraint, and be at least
// `min_separation` px from every `occupied` position (the other landmarks tracked in this
// frame). Among those, the nearest to the prediction wins when every other one is at least
// `margin` px farther; otherwise the choice is ambiguous and none is taken.
CandidateChoice ChooseCandidate(const std::vector<ReacquireCandidate>& candidates, const Eigen::Vector2d& predicted,
                                double max_distance, const std::vector<LengthConstraint>& constraints,
                                const std::vector<Eigen::Vector2d>& occupied, double min_separation, double margin);

}  // namespace skjump
