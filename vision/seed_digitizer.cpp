#include "vision/seed_digitizer.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <iostream>

#include <opencv2/imgproc.hpp>

#include "core/error.h"
#include "core/landmarks.h"
#include "vision/background_model.h"
#include "vision/click_points.h"
#include "vision/image_window.h"
#include "vision/video_reader.h"

namespace skjump {
namespace {

constexpr int kMaxExamined = 400;     // frames examined for the choice
constexpr int kEdgeMargin = 4;        // px the athlete must keep from the picture's edge
constexpr double kGoodFraction = 0.9;  // of the largest wholly-inside athlete

cv::Mat Grey(const cv::Mat& image) {
  if (image.channels() == 1) return image;
  cv::Mat grey;
  cv::cvtColor(image, grey, cv::COLOR_BGR2GRAY);
  return grey;
}

// Median grey level of a CV_8UC1 image (of the absolute difference to the empty scene: the
// noise, since most of the picture is the scene), from its histogram.
int MedianLevel(const cv::Mat& image) {
  std::array<size_t, 256> histogram{};
  for (int y = 0; y < image.rows; ++y) {
    const uchar* row = image.ptr<uchar>(y);
    for (int x = 0; x < image.cols; ++x) ++histogram[row[x]];
  }
  size_t below = 0;
  for (int level = 0; level < 256; ++level) {
    below += histogram[level];
    if (2 * below > image.total()) return level;
  }
  return 255;
}

struct Blob {
  double area = 0;
  bool inside = false;
};

// The largest region of `grey` differing from the empty scene, and whether it keeps clear of
// the edges.
Blob LargestForeground(const cv::Mat& grey, const cv::Mat& background) {
  cv::Mat difference;
  cv::absdiff(grey, background, difference);
  const double noise = 1.4826 * MedianLevel(difference);
  cv::Mat mask = difference > std::max(15.0, 4 * noise);
  cv::morphologyEx(mask, mask, cv::MORPH_OPEN, cv::getStructuringElement(cv::MORPH_RECT, {3, 3}));
  cv::Mat labels, stats, centroids;
  const int count = cv::connectedComponentsWithStats(mask, labels, stats, centroids, 8, CV_32S);
  Blob best;
  for (int i = 1; i < count; ++i) {
    const double area = stats.at<int>(i, cv::CC_STAT_AREA);
    if (area <= best.area) continue;
    const int x = stats.at<int>(i, cv::CC_STAT_LEFT), y = stats.at<int>(i, cv::CC_STAT_TOP);
    const int w = stats.at<int>(i, cv::CC_STAT_WIDTH), h = stats.at<int>(i, cv::CC_STAT_HEIGHT);
    best.area = area;
    best.inside = x >= kEdgeMargin && y >= kEdgeMargin && x + w <= grey.cols - kEdgeMargin && y + h <= grey.rows - kEdgeMargin;
  }
  return best;
}

}  // namespace

SeedFrameChoice ChooseSeedFrame(const FrameSource& frames, int frame_count) {
  SeedFrameChoice choice;
  choice.frame = frame_count / 2;
  choice.reason = "middle frame (athlete never wholly in view)";
  if (frame_count < 3) return choice;
  std::vector<cv::Mat> samples;
  for (int n : BackgroundSampleFrames(0, frame_count - 1)) samples.push_back(Grey(frames(n)));
  const cv::Mat background = MedianBackground(samples);
  const int examined = std::min(frame_count, kMaxExamined);
  std::vector<int> number(examined);
  std::vector<Blob> blobs(examined);
  double largest = 0;
  for (int i = 0; i < examined; ++i) {
    number[i] = examined == frame_count ? i : static_cast<int>(std::lround(i * (frame_count - 1.0) / (examined - 1)));
    blobs[i] = LargestForeground(Grey(frames(number[i])), background);
    if (blobs[i].inside) largest = std::max(largest, blobs[i].area);
  }
  // Too small to be an athlete: noise or a flicker.
  if (largest < 1e-4 * samples[0].total()) return choice;
  // The most of the athlete in view: a frame where part of the body is hidden (behind the
  // in-run's barrier) or cut by the picture's edge shows a smaller region.
  int best = -1;
  for (int i = 0; i < examined; ++i)
    if (blobs[i].inside && (best < 0 || blobs[i].area > blobs[best].area)) best = i;
  int first = best, last = best;
  while (first > 0 && blobs[first - 1].inside && blobs[first - 1].area >= kGoodFraction * largest) --first;
  while (last + 1 < examined && blobs[last + 1].inside && blobs[last + 1].area >= kGoodFraction * largest) ++last;
  choice.found = true;
  choice.frame = number[best];
  choice.first = number[first];
  choice.last = number[last];
  choice.area_px = blobs[best].area;
  choice.reason = "the athlete's largest region wholly in view (frames " + std::to_string(choice.first) + "-" +
                  std::to_string(choice.last) + " within 10 % of it)";
  return choice;
}

SeedPoints DigitizeSeeds(const SeedDigitizerOptions& options) {
  RequireDisplay(kNoDisplayForDigitize);
  VideoReader reader(options.video, options.fps, VideoReader::Pixels::kColor, size_t(2) << 30);
  std::cerr << "digitize: reading " << options.video.string() << " ...\n";
  const int frames = reader.CountFrames();
  const FrameSource source = [&reader](int n) -> const cv::Mat& { return reader.Frame(n); };
  SeedFrameChoice choice;
  if (options.frame >= 0) {
    if (options.frame >= frames)
      throw InputError(options.video.string(), "frame " + std::to_string(options.frame),
                       "beyond the video's " + std::to_string(frames) + " frames", "choose a frame 0.." + std::to_string(frames - 1));
    choice.frame = options.frame;
    choice.reason = "the frame asked for";
  } else {
    choice = ChooseSeedFrame(source, frames);
  }
  std::cerr << "digitize: seed frame " << choice.frame << " (" << choice.reason << ")" << std::endl;

  ClickPointsRequest request;
  request.window_name = options.window_name;
  request.title = "seed points: " + options.video.filename().string();
  request.names.assign(kLandmarkNames.begin(), kLandmarkNames.end());
  request.frame = source;
  request.frame_count = frames;
  request.start_frame = choice.frame;
  request.scale = options.scale;
  request.notes = {"opened on frame " + std::to_string(choice.frame) + ":", choice.reason};
  const ClickedPoints clicked = ClickPoints(request);
  SeedPoints seeds;
  seeds.frame = clicked.frame;
  seeds.names = request.names;
  seeds.points = clicked.points;
  std::cerr << "digitize: seeds on frame " << clicked.frame << ":";
  for (size_t i = 0; i < seeds.names.size(); ++i) {
    char text[96];
    std::snprintf(text, sizeof text, " %s (%.3f, %.3f)", seeds.names[i].c_str(), seeds.points[i].x(), seeds.points[i].y());
    std::cerr << text;
  }
  std::cerr << std::endl;
  return seeds;
}

std::string SeedPointsCsv(const SeedPoints& seeds) {
  LandmarkSeries series = LandmarkSeries::Empty(seeds.names, {seeds.frame}, LandmarkUnit::kPixels);
  for (size_t i = 0; i < seeds.names.size(); ++i) {
    series.points[i][0] = seeds.points[i];
    series.quality[i][0] = seeds.points[i].allFinite() ? 1.0 : std::nan("");
  }
  return LandmarkCsvText(series);
}

}  // namespace skjump
