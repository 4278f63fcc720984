#pragma once
// Completion of hidden landmarks from rigid-body geometry, in world coordinates, before gap
// filling and filtering. The in-run barrier hides the right ankle and the ski tail around the
// take-off edge while the knee, the toe and the ski tip stay visible; the study digitised the
// lower shank instead. Later in the flight the ski tip leaves the picture first. Here the hidden
// points are placed from the visible ones:
//
//   ski_tail  from the rigid ski group: the toe is fixed in the binding, so toe, ski_tip and
//             ski_tail are one rigid body. The tail's coordinates in the frame with origin toe
//             and x-axis along toe->ski_tip (unit length: a rigid transform) are the median over
//             the reference frames (all three seen); placed where toe and tip are seen.
//   ski_tip   the same with the ends exchanged: placed where toe and tail are seen.
//   ankle     from two circles: shank length |knee-ankle| around the knee and foot length
//             |ankle-toe| around the toe (medians over the frames where all three are seen);
//             of the two intersections, the side (sign of (toe-knee) x (ankle-knee)) of the
//             reference frames. Circles that miss each other by more than `circle_tolerance`
//             leave the ankle missing; within the tolerance the tangent point is used.
//
//   const LandmarkCompletion c = CompleteHiddenLandmarks(world, LandmarkCompletionOptions{});
//   for (const CompletedLandmark& l : c.completed) ... l.landmark, l.frames, l.method
//   ComputeKinematics(c.series, ...)
//
// Only observed, trusted samples (quality NaN or >= min_quality) are references and inputs; a
// completed point never serves as either. A flagged ankle or ski end (the tracker's q < 0.5, e.g.
// a re-acquisition guess at the barrier's edge) is treated as hidden.
// A group with fewer than `min_reference_frames` reference frames is not completed (`problem`).
#include <string>
#include <vector>

#include "core/landmarks.h"

namespace skjump {

struct LandmarkCompletionOptions {
  int min_reference_frames = 5;   // frames with every point of the group seen
  double circle_tolerance = 0.01;  // m, how far the knee-toe distance may lie outside the
                                   // range |shank - foot| .. shank + foot and still be tangent
  double min_quality = 0.5;  // samples with a quality below this (the tracker's "flagged") are
                             // neither references nor inputs, and a flagged ankle or tail is
                             // replaced by its completion where that can be computed
};

// One landmark's completion (also reported when nothing could be completed).
struct CompletedLandmark {
  std::string landmark;          // "ski_tail", "ski_tip" or "ankle"
  std::string method;            // "rigid ski group (toe, ski_tip)", "... (toe, ski_tail)" or
                                 // "knee-toe circles"
  std::vector<int> frames;       // video frame numbers that were completed
  int reference_frames = 0;      // frames the geometry was measured in
  std::vector<double> geometry;  // ski_tail (ski_tip): the end's (along, across) toe->other end, m;
                                 // ankle: shank, foot (m), side (+1 / -1)
  std::vector<int> replaced_flagged;  // of `frames`: where a flagged sample was replaced
  std::vector<int> unreachable;  // ankle: frames left missing because the circles do not meet
  std::string problem;           // why nothing was completed (no reference), else empty
};

struct LandmarkCompletion {
  LandmarkSeries series;                  // the input with the completed points filled in
  std::vector<CompletedLandmark> completed;  // ski_tail, ski_tip, then ankle, when the group's
                                             // landmarks are in the series
};

// `world` must be in metres. Landmarks other than ankle, ski_tail and ski_tip are returned
// unchanged; the completed points get quality NaN. A series without the group's landmarks is returned as
// is with no entry for that group.
LandmarkCompletion CompleteHiddenLandmarks(const LandmarkSeries& world, const LandmarkCompletionOptions& options);

}  // namespace skjump
