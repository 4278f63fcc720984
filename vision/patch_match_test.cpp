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


// A marker (bright disc in a dark ring) on a plain scene, as its template; found again beside
// hard stripes of the scene that fill its template's corners. Masked to the marker's disc, the
// search and the refinement land on its centre; the scores are the NCC over that disc (the
// same as the vectorised products with the window sums over the disc).
cv::Mat MarkerImage(const Eigen::Vector2d& centre, bool stripes) {
  const int f = 8;
  cv::Mat hi(80 * f, 80 * f, CV_8UC1, cv::Scalar(120));
  if (stripes)
    for (int x = 0; x < 80; x += 4) cv::rectangle(hi, cv::Rect(x * f, 0, 2 * f, 80 * f), cv::Scalar(235), cv::FILLED);
  auto at = [&](const Eigen::Vector2d& p) { return cv::Point(int(std::lround(((p.x() + 0.5) * f - 0.5) * 16)), int(std::lround(((p.y() + 0.5) * f - 0.5) * 16))); };
  cv::circle(hi, at(centre), int(4.6 * f * 16), cv::Scalar(15), cv::FILLED, cv::LINE_AA, 4);
  cv::circle(hi, at(centre), int(2.7 * f * 16), cv::Scalar(250), cv::FILLED, cv::LINE_AA, 4);
  cv::Mat image;
  cv::resize(hi, image, cv::Size(80, 80), 0, 0, cv::INTER_AREA);
  return image;
}

TEST(SearchNcc, MaskedToTheMarkerIgnoresTheSceneAroundIt) {
  const cv::Mat templ = SamplePatch(MarkerImage({40, 40}, false), {40, 40}, 7);
  const Eigen::Vector2d truth(41.3, 38.6);
  const cv::Mat image = MarkerImage(truth, true);
  const double mask = 4.5;  // within the ring
  const NccMatch match = SearchNcc(image, templ, {40, 40}, 5, mask);
  ASSERT_TRUE(match.found);
  EXPECT_LT((match.position - truth).norm(), 0.5);
  const LkResult lk = RefineLucasKanade(image, templ, match.position, 12, 3.0, mask);
  EXPECT_TRUE(lk.converged);
  EXPECT_LT((lk.position - truth).norm(), 0.05);
  EXPECT_GT(lk.ncc, 0.95);
  // The scores are the NCC over the disc (NccInside) at the whole-pixel peak.
  const Eigen::Vector2d whole(std::round(match.position.x()), std::round(match.position.y()));
  const double direct = NccInside(SamplePatch(image, whole, 7), templ, whole, image.size(), mask);
  EXPECT_NEAR(match.score, direct, 1e-4);
}

}  // namespace
}  // namespace skjump
