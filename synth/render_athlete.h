#pragma once
// The athlete as the renderer draws it: filled limbs in the athlete's plane (world metres), back
// to front, then optional joint markers of a style (synth/scene_style.h), each point-symmetric
// about its landmark so that its centroid is the landmark.
#include <vector>

#include <opencv2/core.hpp>

#include "synth/body_pose.h"
#include "synth/render_raster.h"
#include "synth/scene_style.h"

namespace skjump {

struct AthleteShape {
  Polygon world;      // m, in the athlete's plane
  cv::Vec3b colour;   // BGR
};

inline constexpr double kMarkerRingFactor = 1.8;  // ring outer radius / disc radius
const cv::Vec3b kMarkerDisc(250, 250, 250);
const cv::Vec3b kMarkerRing(15, 15, 15);

inline constexpr double kTapeHalfWidth = 0.35;    // tape band half-width along the limb / marker radius
inline constexpr double kTapeHalfLength = 1.3;    // its half-length across the limb / marker radius

// Limbs: skis, trunk, neck, head, thigh, shank, boot, arm, glove (drawing order, colours of
// `look`); then, when marker_radius > 0 and the style is not kNone, the markers: for kDisc the
// seven dark rings and then the seven bright discs (kLandmarkNames order; all rings first, so a
// ring never cuts into a neighbour's disc), for kWhite the discs alone, for kRings four
// alternating black and white rings per landmark (outer radius kMarkerRingFactor x the radius,
// white centre), for kTape a bright band across the limb (kTapeHalfLength x kTapeHalfWidth).
std::vector<AthleteShape> AthleteShapes(const BodyPose& pose, double marker_radius, const AthleteLook& look = {},
                                        MarkerStyle style = MarkerStyle::kDisc);

}  // namespace skjump
