#pragma once
// How a synthetic scene looks (`skjump synth --scene NAME`): background clutter, light over the
// clip, camera shake, distance and roll, the athlete's colours, the joint markers' style, sensor
// noise, exposure, codec, frame rate and size. `plain` is the project's original scene; the
// named variants change one aspect each; `random` draws every aspect from the seed, so a tracker
// can be measured on many scenes it was not tuned on (synth/README.md "Scenes").
//
// Every choice is geometric-truth preserving: clutter lies behind the athlete (or is the barrier
// in front, as before), light multiplies the whole picture, shake moves the whole picture by a
// known sub-pixel offset per frame (truth/frames.csv includes it), markers are point-symmetric
// about their landmark.
#include <cstdint>
#include <string>
#include <vector>

#include <Eigen/Core>
#include <opencv2/core.hpp>

#include "core/json_file.h"

namespace skjump {

// Joint marker drawing: none; disc (a bright disc in a dark ring, the original); white (a white
// disc, no ring); rings (black-white concentric rings, white centre); tape (a bright tape band
// across the limb at the joint).
enum class MarkerStyle { kNone, kDisc, kWhite, kRings, kTape };
const std::vector<std::string>& MarkerStyleNames();  // "none", "disc", "white", "rings", "tape"
MarkerStyle MarkerStyleByName(const std::string& name);  // UsageError naming --markers
std::string MarkerStyleName(MarkerStyle style);

// The athlete's colours (BGR).
struct AthleteLook {
  cv::Vec3b ski{0, 200, 250}, boot{35, 35, 40}, shank{45, 55, 185}, thigh{35, 110, 225}, trunk{50, 60, 205};
  cv::Vec3b arm{60, 70, 160}, neck{90, 130, 200}, helmet{140, 50, 25}, glove{60, 70, 160};
  std::string suit = "red";  // a word for the family table ("red", "dark", "light", ...)
};

struct SceneStyle {
  std::string name = "plain";
  // Background (drawn once per clip, behind the athlete).
  bool custom_sky = false;             // a drawn sky gradient instead of the original
  cv::Vec3f sky_top{205, 150, 95}, sky_bottom{240, 222, 200};
  bool tree_texture = false;           // individual trees with texture in front of the tree line
  int fence_posts = 0;                 // posts of a fence behind the flight path (0 = none)
  int boards = 0;                      // advertising boards / striped banners with hard edges
  int spectators = 0;                  // people standing behind the landing slope
  bool grooves = false;                // the in-run's two track grooves
  bool lip = false;                    // the table's end drawn as a contrasting lip / corner
  bool shadows = false;                // hard-edged shadow bands over the snow
  uint64_t layout_seed = 0;            // where the clutter goes
  // Light over the clip: gain(t) = (1 + flicker) * (1 - cloud).
  double flicker_depth = 0;            // relative amplitude of the mains flicker (0 = steady)
  double flicker_hz = 100;             // light's flicker frequency (twice the mains: 100 or 120 Hz)
  double flicker_phase = 0;            // rad
  double cloud_depth = 0;              // relative dimming when a cloud passes (0 = none)
  double cloud_centre = 0.5, cloud_width = 0.3;  // of the clip's duration (fractions)
  // Camera.
  double shake_px = 0;                 // peak camera vibration (whole-picture shift), px
  double distance_m = 10;              // camera to the calibration plane
  double zoom = 1;                     // focal length / the one that frames the study's view at distance_m
  double roll_deg = 0;                 // rotation about the optical axis
  AthleteLook look;
  // What the user may override by an option (SynthOptions fields; applied by ApplySceneStyle).
  MarkerStyle markers = MarkerStyle::kDisc;
  double noise = 2.0;                  // grey levels
  double exposure_s = 1.0 / 1000;      // s
  std::string codec;                   // "" = the default (MJPEG), "h264" = libx264 at `crf`
  int crf = 0;
  double fps = 240;
  int width = 1280, height = 720;

  bool HasClutter() const {
    return custom_sky || tree_texture || fence_posts || boards || spectators || grooves || lip || shadows;
  }
  // Relative brightness of frame time t (s from the clip's start) of a clip lasting `duration`,
  // averaged over the exposure.
  double LightGain(double t, double duration, double exposure) const;
  // Camera shake (whole-picture shift, px) of frame n; zero when shake_px = 0.
  Eigen::Vector2d Shake(int n, double fps) const;
};

// "plain", "cluttered", "dark_suit", "light_suit", "flicker", "cloud", "shake", "h264", "far",
// "hard", "random".
const std::vector<std::string>& SceneNames();
// The named scene (`random`: every aspect drawn from the seed). UsageError naming --scene for an
// unknown name.
SceneStyle SceneStyleFor(const std::string& name, uint64_t seed);
// The drawn choices (truth/scene.json) with "family": one word per aspect the validation harness
// groups by (background, light, blur, fps, size, side, markers, suit, codec, shake).
Json SceneStyleJson(const SceneStyle& style);

}  // namespace skjump
