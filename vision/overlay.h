#pragma once
// Drawing of the annotated video (overlay.mp4): the stick figure of the seven landmarks,
// the hip and knee angle arcs, tau/kappa/gamma against the horizontal, the CoG and its path up
// to the current frame, the velocity vector, the take-off edge and 0..5 m marks, a scale bar in
// metres, a panel with every posture value of the frame (and, from the take-off on, the take-off
// values), and an inset of the force curve with axes, values and a cursor. Everything arrives in
// pixels already; this file only draws (no science here).
//
// Text is never placed by hand next to the figure: it goes into a few boxes (header, value
// panel, force inset, scale bar, distance marks, take-off banner) that a small layout step keeps
// apart from each other and, where it can, from the athlete's path. Every string drawn is kept
// in an OverlayLayout (its box and text), which tests read to check that nothing overlaps.
#include <array>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include <Eigen/Core>
#include <opencv2/core.hpp>

namespace skjump {

// The posture quantities of the value panel, in its order (names of docs/kinematic_quantities.md).
inline constexpr std::array<const char*, 10> kOverlayPostureQuantities = {"epsilon", "hip",   "knee",  "tau",  "kappa",
                                                                          "theta",   "gamma", "alpha", "beta", "sigma"};

// What is drawn on one video frame. NaN marks what is unknown in that frame.
struct OverlayFrame {
  int frame = 0;
  double t = 0;                                  // s on the trial clock (force recorder's)
  double t_from_takeoff = NAN;                   // s after the take-off instant (negative before)
  std::array<Eigen::Vector2d, 7> landmarks_px;   // kLandmarkNames order
  Eigen::Vector2d cog_px = Eigen::Vector2d::Constant(NAN);
  Eigen::Vector2d velocity_tip_px = Eigen::Vector2d::Constant(NAN);  // arrow end of the CoG velocity
  std::array<double, kOverlayPostureQuantities.size()> posture;     // deg, kOverlayPostureQuantities order
  double speed = NAN;                            // m/s, |V|
  bool is_takeoff = false;                       // the take-off instant's frame
  OverlayFrame() { posture.fill(NAN); }
  double Posture(const std::string& name) const;
};

// What stays the same over the clip.
struct OverlayScene {
  std::vector<std::pair<std::string, Eigen::Vector2d>> ground_marks_px;  // ("0 m", px), ...
  std::vector<Eigen::Vector2d> cog_path_px;                             // the CoG of every frame ...
  std::vector<int> cog_path_frames;                                     // ... and its frame
  std::vector<double> force_t, force_value;                            // inset curve (t on the trial clock)
  double force_t_origin = 0;        // s, the inset's time axis reads t - this (the take-off instant)
  std::string force_label = "F";    // quantity of the inset
  std::string force_unit = "N/kg";
  std::string title;
  double metre_px = NAN;            // px per metre along the ground at the edge (scale bar)
  Eigen::Vector2d scale_bar_at = Eigen::Vector2d::Constant(NAN);  // left end of the bar, px (NaN: bottom-left)
  std::optional<OverlayFrame> takeoff;  // the take-off frame's values, shown from the take-off on
  // The jump goes to the image's left (a left-side camera): the horizontal references of tau,
  // kappa and gamma point forward, to the left.
  bool jump_to_left = false;
};

struct OverlayStyle {
  double scale = 1.0;  // line widths and fonts grow with the image (1 at 640x480)
  static OverlayStyle ForImage(int width, int height);
};

// One string drawn and the box it covers (px, the image's frame).
struct OverlayText {
  std::string text;   // as a reader sees it, degree signs as "°"
  std::string role;   // "header", "panel", "takeoff", "force", "scale", "mark", "banner"
  std::string key;    // the quantity of a panel value ("epsilon", ...; "epsilon@takeoff"), else empty
  cv::Rect box;
};
struct OverlayLayout {
  std::vector<OverlayText> texts;
};

// Draws the overlay onto a copy of `image` (BGR); `layout` (optional) receives every string drawn.
// The hip point is drawn as a filled magenta disc centred on the hip with sub-pixel accuracy, so
// tests can find it again.
cv::Mat DrawOverlay(const cv::Mat& image, const OverlayFrame& frame, const OverlayScene& scene, const OverlayStyle& style,
                    OverlayLayout* layout = nullptr);

// The colour of the hip marker (BGR), for tests that look for it.
cv::Scalar HipMarkerColour();

// The text of a panel value: "126.0°" (one decimal, a degree sign), "-" when unknown.
std::string OverlayDegrees(double value);

}  // namespace skjump
