#pragma once
// Drawing of the annotated video (overlay.mp4): the stick figure of the seven landmarks,
// the hip and knee angle arcs, tau/kappa/theta/gamma against the horizontal, the CoG and its
// path, the velocity vector, the take-off edge and 0..5 m marks, frame number and time, and an
// inset of the force curve with a cursor. Everything arrives in pixels already; this file only
// draws (no science here).
#include <array>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include <Eigen/Core>
#include <opencv2/core.hpp>

namespace skjump {

// What is drawn on one video frame. NaN marks what is unknown in that frame.
struct OverlayFrame {
  int frame = 0;
  double t = 0;                                  // s on the trial clock (force recorder's)
  std::array<Eigen::Vector2d, 7> landmarks_px;   // kLandmarkNames order
  Eigen::Vector2d cog_px = Eigen::Vector2d::Constant(NAN);
  Eigen::Vector2d velocity_tip_px = Eigen::Vector2d::Constant(NAN);  // arrow end of the CoG velocity
  double hip = NAN, knee = NAN, tau = NAN, kappa = NAN, theta = NAN, gamma = NAN;  // deg
  bool is_takeoff = false;                       // the take-off instant's frame
};

// What stays the same over the clip.
struct OverlayScene {
  std::vector<std::pair<std::string, Eigen::Vector2d>> ground_marks_px;  // ("0 m", px), ...
  std::vector<Eigen::Vector2d> cog_path_px;                             // every frame's CoG
  std::vector<double> force_t, force_value;                            // inset curve
  std::string force_label = "F (N/kg)";
  std::string title;
  // The jump goes to the image's left (a left-side camera): the horizontal references of tau,
  // kappa and gamma point forward, to the left.
  bool jump_to_left = false;
};

struct OverlayStyle {
  double scale = 1.0;  // line widths and fonts grow with the image (1 at 640x480)
  static OverlayStyle ForImage(int width, int height);
};

// Draws the overlay onto a copy of `image` (BGR). The hip point is drawn as a filled magenta
// disc centred on the hip with sub-pixel accuracy, so tests can find it again.
cv::Mat DrawOverlay(const cv::Mat& image, const OverlayFrame& frame, const OverlayScene& scene, const OverlayStyle& style);

// The colour of the hip marker (BGR), for tests that look for it.
cv::Scalar HipMarkerColour();

}  // namespace skjump
