// Calibration speed: tag detection + sub-pixel refinement + fitting of one 640x480 image of the
// frame (the study's camera), against decoding the same PNG as the in-run baseline.
// Target (issue 3): detection and fitting < 100 ms.
#include <benchmark/benchmark.h>
#include <opencv2/imgcodecs.hpp>

#include <unistd.h>

#include <filesystem>

#include <opencv2/videoio.hpp>

#include "calib/calibrate.h"
#include "calib/field_calibration.h"
#include "core/data_path.h"
#include "core/inrun_profile.h"
#include "synth/render_calibration_clip.h"
#include "synth/render_camera.h"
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

// A 10 s calibration clip at 640x480 and 30 fps (synth/render_calibration_clip.h: five still
// poses held 1.2 s, carried 1 s between them), decoded as the baseline, then calibrated: the
// still poses found, their tags averaged and the joint field fit. Target (issue 16): at most 3x
// its decoding.
const std::filesystem::path& TenSecondClip() {
  static const std::filesystem::path path = [] {
    const std::filesystem::path dir = std::filesystem::temp_directory_path() / ("bench_calib_" + std::to_string(::getpid()));
    std::filesystem::create_directories(dir);
    const skjump::CameraModel camera = skjump::DefaultSyntheticCamera(640, 480, -0.05);
    const auto hill = skjump::InrunProfile::Load(skjump::ResolveDataFile("hakuba_k90_takeoff", "hills"));
    skjump::RenderOptions render;
    const skjump::CalibrationTargetOptions target;
    const auto layout = skjump::CalibrationTargetPlacement(camera, hill, target, render);
    skjump::CalibClipOptions clip;
    clip.hold_s = 1.2, clip.move_s = 1.0;
    skjump::RenderCalibrationClip(camera, hill, target, render, skjump::DefaultCalibClipPoses(camera, hill, target, render, layout),
                                  clip, dir / "clip.mp4");
    return dir / "clip.mp4";
  }();
  return path;
}

void BM_DecodeClipBaseline(benchmark::State& state) {
  TenSecondClip();  // rendered before timing
  for (auto _ : state) {
    cv::VideoCapture capture(TenSecondClip().string(), cv::CAP_FFMPEG);
    cv::Mat frame;
    int n = 0;
    while (capture.read(frame)) ++n;
    state.counters["frames"] = n;
  }
}
BENCHMARK(BM_DecodeClipBaseline)->Unit(benchmark::kMillisecond);

void BM_CalibrateClip(benchmark::State& state) {
  skjump::FieldCalibrateInputs inputs;
  inputs.input = TenSecondClip();  // rendered before timing
  skjump::FieldCalibrateOptions options;
  options.pose = 3;
  options.base.frame_position = Eigen::Vector2d(-3.0, 1.3);
  for (auto _ : state) {
    const auto result = skjump::CalibrateField(inputs, options);
    state.counters["poses"] = static_cast<double>(result.poses.size());
    if (!result.fit) state.SkipWithError("no joint fit");
  }
}
BENCHMARK(BM_CalibrateClip)->Unit(benchmark::kMillisecond);

}  // namespace

BENCHMARK_MAIN();
