#include "vision/background_model.h"

#include <algorithm>
#include <stdexcept>
#include <vector>

#include <gtest/gtest.h>
#include <opencv2/imgproc.hpp>

namespace skjump {
namespace {

std::vector<cv::Mat> RandomFrames(int count, int type, int seed) {
  cv::RNG rng(seed);
  std::vector<cv::Mat> frames;
  for (int i = 0; i < count; ++i) {
    cv::Mat frame(37, 53, type);
    rng.fill(frame, cv::RNG::UNIFORM, 0, 256);
    frames.push_back(frame);
  }
  return frames;
}

// The (n/2)-th smallest grey of each pixel, by sorting.
uint8_t SortedMiddle(const std::vector<cv::Mat>& grey, int y, int x) {
  std::vector<uint8_t> values;
  for (const cv::Mat& g : grey) values.push_back(g.at<uint8_t>(y, x));
  std::sort(values.begin(), values.end());
  return values[values.size() / 2];
}

TEST(MedianBackground, IsTheMiddleValueOfEveryPixel) {
  for (const int count : {3, 4, 9, 25, 26}) {
    const std::vector<cv::Mat> frames = RandomFrames(count, CV_8UC1, count);
    const cv::Mat median = MedianBackground(frames);
    for (int y = 0; y < median.rows; ++y)
      for (int x = 0; x < median.cols; ++x) ASSERT_EQ(median.at<uint8_t>(y, x), SortedMiddle(frames, y, x)) << count;
  }
}

TEST(MedianBackground, ColourFramesAreTakenInGrey) {
  const std::vector<cv::Mat> colour = RandomFrames(7, CV_8UC3, 1);
  std::vector<cv::Mat> grey(colour.size());
  for (size_t i = 0; i < colour.size(); ++i) cv::cvtColor(colour[i], grey[i], cv::COLOR_BGR2GRAY);
  EXPECT_EQ(cv::norm(MedianBackground(colour), MedianBackground(grey), cv::NORM_INF), 0);
}

TEST(MedianBackground, RejectsTooFewOrMixedFrames) {
  EXPECT_THROW(MedianBackground(RandomFrames(2, CV_8UC1, 1)), std::invalid_argument);
  std::vector<cv::Mat> frames = RandomFrames(3, CV_8UC1, 1);
  frames.push_back(cv::Mat(5, 5, CV_8UC1, cv::Scalar(0)));
  EXPECT_THROW(MedianBackground(frames), std::invalid_argument);
}


// Flicker multiplies the whole picture: the gain is found from the scene, whatever an athlete
// (a fifth of the picture, far from the scene's grey) covers; the difference from the scene
// around a point of it then is the noise, not the flicker.
TEST(SceneGain, LightOfTheFrameAgainstTheEmptyScene) {
  cv::Mat scene(120, 160, CV_8UC1);
  cv::RNG rng(5);
  rng.fill(scene, cv::RNG::UNIFORM, 40, 200);
  for (const double gain : {0.8, 1.0, 1.15}) {
    cv::Mat frame;
    scene.convertTo(frame, CV_8U, gain);
    cv::rectangle(frame, cv::Rect(20, 20, 60, 60), cv::Scalar(250), cv::FILLED);  // the athlete
    EXPECT_NEAR(SceneGain(frame, scene), gain, 0.01) << gain;
    const Eigen::Vector2d p(120, 60);
    EXPECT_LT(DifferenceFromBackground(frame, scene, p, 3, SceneGain(frame, scene)), 1.0) << gain;
    if (gain != 1.0) {
      EXPECT_GT(DifferenceFromBackground(frame, scene, p, 3), 5.0) << gain;
    }
  }
  EXPECT_THROW(SceneGain(scene, cv::Mat(10, 10, CV_8UC1)), std::invalid_argument);
}

}  // namespace
}  // namespace skjump
