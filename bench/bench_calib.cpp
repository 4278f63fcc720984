// Calibration speed: tag detection + sub-pixel refinement + fitting of one 640x480 image of the
// frame (the study's camera), against decoding the same PNG as the in-run baseline.
// Target (issue 3): detection and fitting < 100 ms.
#include <benchmark/benchmark.h>
#include <opencv2/imgcodecs.hpp>

#include "calib/calibrate.h"
#include "calib/test_scene.h"

namespace {

const std::vector<uchar>& EncodedScene() {
  static const std::vector<uchar> png = [] {
    skjump::testing::FrameScene scene = skjump::testing::SceneWith(skjump::testing::StudyCamera(-0.1));
    scene.origin = {-3.0, 0.2};
    scene.noise_sigma = 1.0;
    std::vector<uchar> buffer;
    cv::imencode(".png", skjump::testing::RenderFrameScene(scene), buffer);
    return buffer;
  }();
  return png;
}

void BM_DecodePngBaseline(benchmark::State& state) {
  for (auto _ : state) benchmark::DoNotOptimize(cv::imdecode(EncodedScene(), cv::IMREAD_GRAYSCALE));
}
BENCHMARK(BM_DecodePngBaseline)->Unit(benchmark::kMillisecond);

void Calibrate(benchmark::State& state, skjump::DistortionModel distortion) {
  skjump::CalibrateOptions options;
  options.origin_px = Eigen::Vector2d(372.8, 282.2);
  options.distortion = distortion;
  skjump::TagDetector detector;
  for (auto _ : state) {
    const cv::Mat image = cv::imdecode(EncodedScene(), cv::IMREAD_GRAYSCALE);
    const auto tags = detector.Detect(image);
    const auto result = skjump::CalibrateFromTags(tags, {}, image.cols, image.rows, options, "bench");
    benchmark::DoNotOptimize(result.report.rms_px);
    if (tags.size() != 4) state.SkipWithError("tags not found");
  }
}

void BM_DecodeDetectFit(benchmark::State& state) { Calibrate(state, skjump::DistortionModel::kNone); }
BENCHMARK(BM_DecodeDetectFit)->Unit(benchmark::kMillisecond);

void BM_DecodeDetectFitK1(benchmark::State& state) { Calibrate(state, skjump::DistortionModel::kK1); }
BENCHMARK(BM_DecodeDetectFitK1)->Unit(benchmark::kMillisecond);

void BM_DetectOnly(benchmark::State& state) {
  const cv::Mat image = cv::imdecode(EncodedScene(), cv::IMREAD_GRAYSCALE);
  skjump::TagDetector detector;
  for (auto _ : state) benchmark::DoNotOptimize(detector.Detect(image));
}
BENCHMARK(BM_DetectOnly)->Unit(benchmark::kMillisecond);

}  // namespace

BENCHMARK_MAIN();
