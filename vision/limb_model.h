#pragma once
// The athlete as an articulated 2D model, for tracking without joint markers: uniform limbs
// have no texture for a patch tracker, but their outlines against the empty scene do, and the
// chain fixes where the joints are inside them.
//
// The model is five rigid segments in a chain rooted at the hip: trunk (hip -> shoulder), thigh
// (hip -> knee), shank (knee -> ankle), foot (ankle -> toe) and the ski (tail -> tip, fixed to
// the boot at the toe, as a binding holds it). Segment lengths and the toe's place on the ski
// come from the seven seed points; each segment's look (colour and coverage per pixel, i.e. the
// limb's width, the head on the trunk, the boot on the foot) is cut out of the seed frame: the
// pixels that differ from the empty scene (background model), each given to the segment whose
// axis is nearest. A pose (hip position and the five segment directions) is drawn by rotating
// each segment's look about its proximal joint and laying it over the empty scene.
#include <array>
#include <optional>
#include <vector>

#include <Eigen/Core>
#include <opencv2/core.hpp>

namespace skjump {

// Landmark order (kLandmarkNames): shoulder, hip, knee, ankle, toe, ski tip, ski tail.
using LimbLandmarks = std::array<Eigen::Vector2d, 7>;

enum LimbSegment { kLimbTrunk, kLimbThigh, kLimbShank, kLimbFoot, kLimbSki, kLimbSegments };

// Hip position (px) and the direction (rad, image coordinates: atan2(dv, du)) of each segment
// from its proximal joint: hip -> shoulder, hip -> knee, knee -> ankle, ankle -> toe, tail -> tip.
struct LimbPose {
  Eigen::Vector2d hip = Eigen::Vector2d::Zero();
  std::array<double, kLimbSegments> angle{};
  static constexpr int kParameters = 2 + kLimbSegments;
  Eigen::Matrix<double, kParameters, 1> Vector() const;
  static LimbPose FromVector(const Eigen::Matrix<double, kParameters, 1>& v);
};

// One segment's look, in seed-frame pixel coordinates: premultiplied colour and coverage
// (CV_32FC4: alpha * B, alpha * G, alpha * R, alpha) over `box`.
struct LimbSprite {
  cv::Rect box;
  cv::Mat look;
};

struct LimbModel {
  double trunk = 0, thigh = 0, shank = 0, foot = 0, ski = 0;  // px
  Eigen::Vector2d toe_on_ski = Eigen::Vector2d::Zero();       // toe in the ski's frame (along from the tail, across)
  LimbPose seed_pose;
  std::array<LimbSprite, kLimbSegments> sprites;
  double noise = 2;        // grey levels, the seed frame's difference to the empty scene on the scene
  double foreground = 10;  // colour distance from the empty scene above which a pixel is on the athlete

  LimbLandmarks Landmarks(const LimbPose& pose) const;
  // Proximal joint of segment s (hip, hip, knee, ankle, toe) in `pose`.
  Eigen::Vector2d Joint(const LimbPose& pose, int segment) const;
  // Where seed-frame pixel `seed_point` of segment s lies in `pose`.
  Eigen::Vector2d Map(const LimbPose& pose, int segment, const Eigen::Vector2d& seed_point) const;
  // Where segment s's look (its whole box) lies in `pose`: the bounding box, px.
  cv::Rect2d Footprint(const LimbPose& pose, int segment) const;
  // The region (clipped to `size`) the model covers in `pose`, grown by `margin` px.
  cv::Rect Extent(const LimbPose& pose, double margin, const cv::Size& size) const;
};

// How far each pixel's colour is from the empty scene (CV_32F, the frame's size), and what that
// says of the sensor noise (grey levels) and of the distance above which a pixel shows the athlete.
struct SceneDifference {
  cv::Mat distance;
  double noise = 2;
  double foreground = 12;
};
SceneDifference DifferenceFromScene(const cv::Mat& frame, const cv::Mat& background);

// The model from the seed frame (BGR), the empty scene (BGR, same size) and the seven seed
// points. Empty when the seeds do not describe a body there (a segment without any pixel
// differing from the scene, or degenerate lengths).
std::optional<LimbModel> BuildLimbModel(const cv::Mat& seed_frame, const cv::Mat& background,
                                        const LimbLandmarks& seeds);

// The same model with every look blurred by a Gaussian of `sigma` px (a coarse level of the fit:
// a wider basin of convergence).
LimbModel BlurredLimbModel(const LimbModel& model, double sigma);

// Derivative of a rendered pixel's B, G, R with respect to the pose vector.
using LimbPixelJacobian = Eigen::Matrix<float, 3, LimbPose::kParameters>;

// The model in `pose` laid over `background` (BGR, CV_8UC3 or CV_32FC3, whole frame) within
// `region`: CV_32FC3 of the region's size. Layers back to front: ski, trunk, thigh, shank, foot.
// With `jacobian`, also each pixel's derivative (row-major over the region).
cv::Mat RenderLimbs(const LimbModel& model, const LimbPose& pose, const cv::Mat& background, const cv::Rect& region,
                    std::vector<LimbPixelJacobian>* jacobian = nullptr);

}  // namespace skjump
