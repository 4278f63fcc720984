#pragma once
// The static scene of a synthetic trial, seen by the trial's camera: sky with clouds, a distant
// tree line, the landing slope falling away after the edge, the in-run (side wall, snow band,
// profile from InrunProfile continued to 14 m before the edge), the take-off edge with a red
// marker stripe on the table's front face, and the side barrier as a separate layer that is drawn
// over the athlete.
#include <functional>

#include <Eigen/Core>
#include <opencv2/core.hpp>

#include "calib/camera_model.h"
#include "core/inrun_profile.h"
#include "synth/render_raster.h"
#include "synth/scene_style.h"

namespace skjump {

inline constexpr int kSupersampling = 4;       // samples per pixel along each axis
inline constexpr double kInrunDrawnLength = 14.0;  // m of in-run drawn before the edge

// Height (world Y) of the in-run surface at world X <= 0 (the profile continued uphill).
double InrunSurfaceY(const InrunProfile& hill, double x);
// Height of the landing slope (the knoll falling away after the edge) at world X >= 0.
double LandingSlopeY(double x);

struct SceneLayers {
  cv::Mat background;        // CV_32FC3 BGR, everything behind the athlete
  cv::Mat barrier_colour;    // CV_32FC3 premultiplied barrier layer (zero without barrier)
  cv::Mat barrier_alpha;     // CV_32FC1 its coverage in [0, 1]
};

struct SceneOptions {
  bool barrier = true;
  double barrier_height = 0.20;  // m
  double barrier_z = 0.6;        // m
  // Samples per pixel along each axis of the `extra` objects. The calibration frame uses more
  // than the video: 4x4 puts its tag edges on a quarter-pixel grid, which biases detected corners
  // by up to 0.1 px.
  int extra_supersampling = kSupersampling;
  SceneStyle style;  // sky and clutter (synth/render_clutter.h); the default is the plain scene
};
// Draws the static scene. `extra` is called with an empty full-image canvas after the textured
// scene is composed, to add objects standing in front of it and behind the barrier (the
// calibration frame); they are drawn without texture.
SceneLayers RenderScene(const CameraModel& camera, const InrunProfile& hill, const SceneOptions& options,
                        const std::function<void(SampleCanvas&)>& extra = {});

// The barrier's polygon in world metres (its plane is Z = options.barrier_z).
Polygon BarrierPolygon(const InrunProfile& hill, const SceneOptions& options);

}  // namespace skjump
