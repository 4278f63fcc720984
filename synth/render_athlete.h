#pragma once
// The athlete as the renderer draws it: filled limbs in the athlete's plane (world metres), back
// to front, then optional joint markers (a bright disc inside a dark ring, centred exactly on each
// of the seven landmarks).
#include <vector>

#include <opencv2/core.hpp>

#include "synth/body_pose.h"
#include "synth/render_raster.h"

namespace skjump {

struct AthleteShape {
  Polygon world;      // m, in the athlete's plane
  cv::Vec3b colour;   // BGR
};

inline constexpr double kMarkerRingFactor = 1.8;  // ring outer radius / disc radius
const cv::Vec3b kMarkerDisc(250, 250, 250);
const cv::Vec3b kMarkerRing(15, 15, 15);

// Limbs: skis, trunk, neck, head, thigh, shank, boot, arm (drawing order); then, when
// marker_radius > 0, the seven dark rings and then the seven bright discs (kLandmarkNames order).
std::vector<AthleteShape> AthleteShapes(const BodyPose& pose, double marker_radius);

}  // namespace skjump
