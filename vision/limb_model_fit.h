#pragma once
// Fitting the articulated limb model (vision/limb_model.h) to a frame, and tracking a clip
// with it: how the markers-off case is tracked.
//
// Per frame: the pose that makes the model laid over the empty scene look most like the frame
// (robust colour differences, Gauss-Newton with analytic derivatives, first on a level blurred
// by 2 px for a wide basin, then on one blurred by 1 px), starting from and weakly held to the
// previous pose moved on by the athlete's travel. Parts the frame does not show (behind the
// in-run's barrier, beyond the border) cost about the same wherever they are (the robust
// weights), so the hold keeps them near where the travel carries them.
// Each landmark's quality says how much of the model around it the frame really shows: a
// joint whose neighbourhood shows the empty scene, shows more of the athlete than the model
// explains there, or is cut by the image border, is flagged.
#include <array>
#include <functional>
#include <vector>

#include <Eigen/Core>
#include <opencv2/core.hpp>

#include "core/landmarks.h"
#include "vision/landmark_tracker.h"
#include "vision/limb_model.h"
#include "vision/limb_seeds.h"

namespace skjump {

struct LimbFit {
  LimbPose pose;
  LimbLandmarks landmarks;
  std::array<double, 7> quality{};  // per landmark, in [0, 1]
  // Of the model's telling pixels inside the frame, the share where the frame shows the empty
  // scene: near 1 when the model sits on the background instead of the athlete.
  double scene_share = 1;
};

// The model and the empty scene at the fit's levels of blur (built once per clip).
class LimbFitter {
 public:
  // `background`: BGR CV_8UC3, the frame size.
  LimbFitter(LimbModel model, const cv::Mat& background);

  // The pose in `frame` (BGR CV_8UC3) from `start`, held to `hold` (where the motion predicts).
  LimbFit Fit(const cv::Mat& frame, const LimbPose& start, const LimbPose& hold) const;

  // The best translation of `pose` within `radius` px (a coarse search on the blurred level,
  // for the first step of a sweep when the motion is not yet known).
  LimbPose SearchTranslation(const cv::Mat& frame, const LimbPose& pose, double radius) const;

  const LimbModel& model() const { return model_; }

 private:
  struct Level {
    double sigma = 0;
    LimbModel model;
    cv::Mat background;  // CV_32FC3, blurred like the model
  };
  // The robust cost of `pose` against `image` (the frame's `region`, blurred like the level)
  // plus the hold; with `normal`, also the Gauss-Newton normal equations (H, g).
  double Cost(const Level& level, const cv::Mat& image, const cv::Rect& region, const LimbPose& pose,
              const LimbPose& hold,
              Eigen::Matrix<double, LimbPose::kParameters, LimbPose::kParameters>* normal = nullptr,
              Eigen::Matrix<double, LimbPose::kParameters, 1>* gradient = nullptr) const;
  std::array<double, LimbPose::kParameters> HoldPrecision() const;
  LimbModel model_;            // unblurred
  cv::Mat background_;         // CV_32FC3, unblurred
  std::vector<Level> levels_;  // coarse to fine
  double robust_ = 30;         // colour distance at which a pixel's pull fades (Geman-McClure scale)
};

// Tracks the seven landmarks (kLandmarkNames order; landmark k is column landmark_index[k] of
// `series`) through frames [first, last] from `seeds` on `seed_frame`, forward and/or
// backward: the empty scene from frames spread over the clip, the seeds refined on the seed
// frame (vision/limb_seeds.h), the model from the seed frame, then a fit per frame from the
// previous one. Rows of `series` are frames first..last; the seed frame's row gets the refined
// seeds and the model's quality there; a landmark outside the image is missing.
// `step_done` is called after every frame; `refined_seeds`, when given, receives the refinement. Returns false, writing nothing, when the clip is
// too short for an empty scene (under 9 frames) or the seeds do not make a model there.
bool TrackWithLimbModel(const FrameSource& frames, int first, int last, int seed_frame, TrackDirection direction,
                        const std::array<int, 7>& landmark_index, const LimbLandmarks& seeds, LandmarkSeries& series,
                        const std::function<void()>& step_done = {}, RefinedSeeds* refined_seeds = nullptr);

}  // namespace skjump
