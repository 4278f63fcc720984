#pragma once
// Seeds for the markerless limb model, refined on the seed frame before the model is cut from
// it: the model keeps each joint where its seed put it inside the limb's look, so a seed a few
// pixels off would stay off in every frame (and turn a segment by degrees).
//
// The limbs are uniform tubes whose joints lie on their centre lines: each segment's centre
// line is measured from the athlete's outline against the empty scene (the middle of the
// crossing of the limb, slice by slice across the seeded axis, then a robust straight line),
// and each seed moves onto it. A joint where two tubes meet at an angle (hip, knee) is their
// centre lines' crossing; the ski's ends are where its outline ends, less its half thickness.
// Along a straight limb (the shoulder on the trunk, the ankle on the shank) the outline says
// nothing, and that coordinate of the seed is kept (so is a ski end at an edge of the empty
// scene, e.g. the barrier's); the toe is kept.
#include <array>

#include <opencv2/core.hpp>

#include "vision/limb_model.h"

namespace skjump {

struct RefinedSeeds {
  LimbLandmarks points;               // kLandmarkNames order
  std::array<double, 7> moved{};      // px, how far each seed moved
  std::array<bool, 7> measured{};     // the outline placed it (else the seed is kept)
};

// `frame`, `background`: BGR CV_8UC3 of one size. Seeds the outline does not confirm (a limb
// not found within a few pixels, lines too unsteady) stay where they are.
RefinedSeeds RefineLimbSeeds(const cv::Mat& frame, const cv::Mat& background, const LimbLandmarks& seeds);

}  // namespace skjump
