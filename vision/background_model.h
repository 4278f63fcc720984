#pragma once
// The empty scene behind the athlete, for a fixed camera: the per-pixel median of frames spread
// over the clip (the athlete covers any one pixel in only a few of them). A landmark whose
// neighbourhood looks like the empty scene is not on the athlete: it is hidden (e.g. behind the
// in-run's side barrier, which is part of the scene) or its seed is off the body.
#include <vector>

#include <Eigen/Core>
#include <opencv2/core.hpp>

namespace skjump {

// Per-pixel median (grey, CV_8UC1) of the given frames (grey or BGR, same size, 3 to 255): of an
// even count, the upper of the two middle values.
cv::Mat MedianBackground(const std::vector<cv::Mat>& frames);

// The same in colour: the per-channel median (CV_8UC3) of BGR frames (grey ones are expanded).
// What the model-based tracking of limbs without markers compares colours against.
cv::Mat MedianBackgroundColour(const std::vector<cv::Mat>& frames);

// The frames of [first, last] the empty scene is made of: 25 spread evenly (all when fewer).
std::vector<int> BackgroundSampleFrames(int first, int last);

// Mean absolute grey difference between `image` and `background` over the disc of `radius` px
// around `point` (sub-pixel sampled). A point on the athlete differs by tens of grey levels;
// one showing the empty scene differs by about the sensor noise.
// With `gain`, the image is compared with the background times it (the light of that frame,
// SceneGain).
double DifferenceFromBackground(const cv::Mat& image, const cv::Mat& background, const Eigen::Vector2d& point,
                                double radius, double gain = 1);

// The light of `image` relative to the empty scene (mains flicker, a passing cloud multiply the
// whole picture): the median ratio of image to background over a sparse grid of pixels neither
// dark nor saturated in the scene (the athlete covers few of them). 1 when none qualify.
double SceneGain(const cv::Mat& image, const cv::Mat& background);

}  // namespace skjump
