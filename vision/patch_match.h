#pragma once
// Sub-pixel patch matching, the tracker's building blocks: sampling a patch centred on a
// sub-pixel point, a normalised cross-correlation (NCC) search with a parabola fit of the peak,
// and a Lucas-Kanade refinement (translation, with gain and offset normalised away).
//
// Pixel centres are at integer coordinates (docs/frames_and_time.md §5): a patch of half-size h sampled at (u, v)
// has its centre element exactly at (u, v). Images may be grey (CV_8UC1) or BGR (CV_8UC3);
// only the small regions needed are converted, so a call costs microseconds, not a frame.
#include <vector>

#include <opencv2/core.hpp>

#include <Eigen/Core>

namespace skjump {

// A (2 half + 1)^2 CV_32F grey patch centred on `centre`, bilinear; outside the image the
// border is replicated.
cv::Mat SamplePatch(const cv::Mat& image, const Eigen::Vector2d& centre, int half);

// The integer region [x0, x0 + width) x [y0, y0 + height) as CV_32F grey, border replicated.
cv::Mat GreyRegion(const cv::Mat& image, const cv::Rect& region);

// Zero-mean normalised cross-correlation of two equal-sized CV_32F patches, in [-1, 1];
// 0 when either is flat.
double Ncc(const cv::Mat& a, const cv::Mat& b);

// NCC of two patches sampled at `centre` (same half-size), over the samples that lie inside an
// image of `image_size` and within `radius` px of the centre (all of them for radius <= 0).
// Used where a patch straddles the image border or only its middle (a marker) matters.
double NccInside(const cv::Mat& a, const cv::Mat& b, const Eigen::Vector2d& centre, const cv::Size& image_size,
                 double radius = 0);

struct NccMatch {
  Eigen::Vector2d position = Eigen::Vector2d::Zero();  // where the template's centre matches best
  double score = -1;         // NCC at the best integer position
  double second_score = -1;  // best NCC at least 3 px from it (ambiguity), -1 if none
  bool found = false;
};

// Searches `image` for `templ` (a SamplePatch) with its centre within `radius` px (square
// window) of `predicted`; the peak is refined by fitting a parabola through it and its
// neighbours in u and in v. With mask_radius > 0 (px, below the template's half-size) only the
// template's disc of that radius is compared: the scene around a marker does not pull the match.
NccMatch SearchNcc(const cv::Mat& image, const cv::Mat& templ, const Eigen::Vector2d& predicted, int radius,
                   double mask_radius = 0);

// Every local maximum (3x3) of the NCC of `templ` over the square window of `radius` px around
// `centre` that scores at least `min_score`, best first, at most `max_count`, each refined by the
// same parabola fit. Used to list the candidates when a lost point is looked for again.
std::vector<NccMatch> NccPeaks(const cv::Mat& image, const cv::Mat& templ, const Eigen::Vector2d& centre, int radius,
                               double min_score, int max_count = 8, double mask_radius = 0);

struct LkResult {
  Eigen::Vector2d position = Eigen::Vector2d::Zero();
  double ncc = -1;           // NCC of the template with the image patch at `position`
  bool converged = false;    // the last update was below 0.01 px within the iteration limit
  double min_eigen = 0;      // smaller eigenvalue of the template's weighted structure tensor (texture)
};

// Refines the position of `templ` in `image` from `start` by inverse-compositional
// Lucas-Kanade on translation (Gaussian weights of sigma 0.6 half; gain/offset normalised).
// Stops when a step is below 0.01 px, after `max_iterations`, or when the position wanders
// more than `max_travel` px from `start` (then converged = false). With mask_radius > 0 the
// weights cover only the template's disc of that radius (flat, soft-edged), as SearchNcc's mask;
// `ncc` is then over that disc too.
LkResult RefineLucasKanade(const cv::Mat& image, const cv::Mat& templ, const Eigen::Vector2d& start,
                           int max_iterations = 12, double max_travel = 3.0, double mask_radius = 0);

}  // namespace skjump
