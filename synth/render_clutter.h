#pragma once
// The background clutter of a SceneStyle (synth/scene_style.h), drawn into the static scene once
// per clip: a terraced far ground with textured trees, spectators, a fence and advertising boards
// standing on it behind the flight path and the in-run (all behind the athlete's plane), the
// in-run's track grooves and the table's lip in the in-run's plane, and hard-edged shadows.
#include <opencv2/core.hpp>

#include "calib/camera_model.h"
#include "core/inrun_profile.h"
#include "synth/render_raster.h"
#include "synth/scene_style.h"

namespace skjump {

// Objects behind the hill's plane (Z < 0): call after the distant tree line, before the landing
// slope and the in-run are filled over them.
void DrawFarClutter(SampleCanvas& canvas, const CameraModel& camera, const SceneStyle& style);
// Grooves and lip in the plane Z = 0: call after the in-run.
void DrawInrunClutter(SampleCanvas& canvas, const CameraModel& camera, const InrunProfile& hill, const SceneStyle& style);
// Darkens hard-edged shadow bands of the plane Z = 0 (landing slope, in-run) in `background`
// (CV_32FC3).
void ApplyShadows(cv::Mat& background, const CameraModel& camera, const InrunProfile& hill, const SceneStyle& style);

}  // namespace skjump
