#include "vision/patch_match.h"

#include <gtest/gtest.h>
#include <opencv2/imgproc.hpp>

namespace skjump {
namespace {

// SearchNcc computes the correlation itself: its scores are OpenCV's TM_CCOEFF_NORMED.
TEST(SearchNcc, ScoresAsOpenCvMatchTemplate) {
  cv::RNG rng(3);
  cv::Mat image(120, 160, CV_8UC1);
  rng.fill(image, cv::RNG::UNIFORM, 0, 256);
  cv::GaussianBlur(image, image, cv::Size(5, 5), 1.2);
  for (const int half : {5, 6, 12})
    for (const int radius : {2, 7, 17}) {
      const cv::Mat templ = SamplePatch(image, Eigen::Vector2d(70.3, 60.6), half);
      const Eigen::Vector2d predicted(72, 58);
      const NccMatch match = SearchNcc(image, templ, predicted, radius);
      const cv::Rect rect(72 - radius - half, 58 - radius - half, 2 * (radius + half) + 1, 2 * (radius + half) + 1);
      cv::Mat scores;
      cv::matchTemplate(GreyRegion(image, rect), templ, scores, cv::TM_CCOEFF_NORMED);
      double best = 0;
      cv::Point at;
      cv::minMaxLoc(scores, nullptr, &best, nullptr, &at);
      ASSERT_TRUE(match.found);
      EXPECT_NEAR(match.score, best, 1e-5) << half << " " << radius;
      EXPECT_LE(std::abs(match.position.x() - (rect.x + at.x + half)), 0.5) << half << " " << radius;
      EXPECT_LE(std::abs(match.position.y() - (rect.y + at.y + half)), 0.5) << half << " " << radius;
    }
}

TEST(SearchNcc, FlatImageIsNoMatchBetterThanZero) {
  const cv::Mat flat(40, 40, CV_8UC1, cv::Scalar(90));
  cv::Mat templ = SamplePatch(flat, Eigen::Vector2d(20, 20), 5);
  templ.at<float>(5, 5) = 200;  // a template with texture
  const NccMatch match = SearchNcc(flat, templ, Eigen::Vector2d(20, 20), 4);
  EXPECT_LE(match.score, 0);
}

}  // namespace
}  // namespace skjump
