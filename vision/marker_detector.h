#pragma once
// High-contrast joint markers: a bright disc inside a dark ring (as painted on suits for
// digitising, and as `skjump synth --markers on` renders them). Used to check seeds (a seed
// should sit on a marker when the video has markers), to snap a clicked seed onto its
// marker's centre, and to find the seven markers of a frame automatically.
#include <optional>
#include <vector>

#include <Eigen/Core>
#include <opencv2/core.hpp>

namespace skjump {

struct MarkerFit {
  bool is_marker = false;    // contrast and centring pass the test
  double contrast = 0;       // mean of the disc minus mean of the ring around it (grey levels)
  double radius = 0;         // px, disc radius with the best contrast
  Eigen::Vector2d centre = Eigen::Vector2d::Zero();  // intensity centroid of the disc (px)
};

// Looks for a marker centred at `near` (within about one disc radius) with a disc radius
// between min_radius and max_radius px. is_marker when the disc is at least `min_contrast`
// grey levels brighter than its ring and the centroid is within max(1.5, radius) px of `near`.
MarkerFit FitMarker(const cv::Mat& image, const Eigen::Vector2d& near, double min_radius = 1.5,
                    double max_radius = 12, double min_contrast = 50);

// Every marker-like blob in the image (local maxima of disc-minus-ring contrast), strongest
// first, at most `max_count`.
std::vector<MarkerFit> FindMarkers(const cv::Mat& image, double min_radius = 1.5, double max_radius = 12,
                                   double min_contrast = 50, int max_count = 40);

// Where the jump goes in the image: to the right (the right-side view), to the left (a camera on
// the in-run's other side), or auto: both tried, the more body-like assignment kept (the mirrored
// one of a true view breaks the anatomy checks below, about +1 each).
enum class JumpSide { kAuto, kRight, kLeft };

// Names seven marker positions (kLandmarkNames order) from blobs found in one frame of the
// right-side view: the two blobs farthest apart are the ski's ends (tip to the image's right,
// the jump direction; to the left with JumpSide::kLeft, the whole test mirrored), and the remaining chain shoulder-hip-knee-ankle-toe is the ordering
// whose segment lengths best match Winter's proportions scaled by the ski (1.46 x height), with
// the toe ahead of the ankle, the knee bent forward and the trunk leaning forward at the hip.
// Returns nothing when fewer than seven blobs or no plausible assignment.
std::optional<std::vector<Eigen::Vector2d>> AssignMarkers(const std::vector<MarkerFit>& blobs, JumpSide side = JumpSide::kRight);

// The same with the assignment's misfit: the sum of squared relative deviations of the four
// body segments from Winter's proportions plus the toe's distance from the ski's line (0 =
// textbook proportions; assignments above 1.5 are refused).
struct MarkerAssignment {
  std::vector<Eigen::Vector2d> points;  // kLandmarkNames order
  double cost = 0;
  JumpSide side = JumpSide::kRight;     // the direction assumed (kRight or kLeft)
};
std::optional<MarkerAssignment> AssignMarkersWithCost(const std::vector<MarkerFit>& blobs, JumpSide side = JumpSide::kRight);

}  // namespace skjump
