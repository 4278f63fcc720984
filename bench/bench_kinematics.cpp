// ComputeKinematics on 10,000 frames of the seven landmarks (the target: < 50 ms), with
// the study's default filter, and without filtering; the baseline is one pass that copies and
// reads every coordinate of the same series (what any processing of the data costs at least).
#include <cmath>
#include <numbers>
#include <random>

#include <benchmark/benchmark.h>

#include "core/athlete.h"
#include "kinematics/kinematics.h"

namespace {

using namespace skjump;

constexpr int kFrames = 10000;

LandmarkSeries MakeSeries() {
  std::vector<std::string> names(kLandmarkNames.begin(), kLandmarkNames.end());
  std::vector<int> frames(kFrames);
  for (int i = 0; i < kFrames; ++i) frames[i] = i;
  LandmarkSeries s = LandmarkSeries::Empty(names, frames, LandmarkUnit::kMetres);
  std::mt19937 rng(1);
  std::normal_distribution<double> noise(0, 0.003);
  const Eigen::Vector2d offsets[7] = {{0.1, 1.2}, {-0.1, 0.8}, {0.2, 0.45}, {0, 0.05}, {0.2, 0}, {1.6, -0.1}, {-0.9, -0.1}};
  for (int r = 0; r < kFrames; ++r) {
    const double t = (r - kFrames / 2) / 240.0;
    const Eigen::Vector2d base(-3 + 0.002 * r, 0.3 * std::sin(0.5 * t));
    for (int i = 0; i < 7; ++i) {
      const double wobble = 0.05 * std::sin(2 * std::numbers::pi * (1 + 0.3 * i) * t);
      s.points[i][r] = base + offsets[i] + Eigen::Vector2d(wobble + noise(rng), -wobble + noise(rng));
    }
  }
  return s;
}

const LandmarkSeries& Series() {
  static const LandmarkSeries series = MakeSeries();
  return series;
}

VideoSegmentModel Model() {
  Athlete athlete;
  athlete.name = "bench";
  athlete.height = 1.75;
  athlete.body_mass = 61.6;
  athlete.equipment.push_back({"skis", "skis", 6.1, 1.46, 1.08, "ski_tail"});
  athlete.equipment.push_back({"boots", "foot", 2.2, std::nullopt, std::nullopt, ""});
  athlete.total_mass = 69.9;
  return BuildVideoSegmentModel(AnthropometricTable::Winter1990(), athlete);
}

// Baseline: copy the series and read every coordinate once.
void BM_CopyAndReadLandmarks(benchmark::State& state) {
  for (auto _ : state) {
    LandmarkSeries copy = Series();
    double sum = 0;
    for (const auto& track : copy.points)
      for (const auto& p : track) sum += p.x() + p.y();
    benchmark::DoNotOptimize(sum);
  }
  state.SetItemsProcessed(state.iterations() * kFrames);
}
BENCHMARK(BM_CopyAndReadLandmarks)->Unit(benchmark::kMillisecond);

void RunKinematics(benchmark::State& state, const KinematicsOptions& options) {
  const VideoSegmentModel model = Model();
  for (auto _ : state) {
    KinematicsResult result = ComputeKinematics(Series(), 240, model, options);
    benchmark::DoNotOptimize(result.frames.values.size());
  }
  state.SetItemsProcessed(state.iterations() * kFrames);
}

// The study's filter: 6 Hz, order 2, forward-backward, quadratic end extension.
void BM_ComputeKinematics_6Hz(benchmark::State& state) { RunKinematics(state, KinematicsOptions{}); }
BENCHMARK(BM_ComputeKinematics_6Hz)->Unit(benchmark::kMillisecond);

void BM_ComputeKinematics_ScipyEdges(benchmark::State& state) {
  KinematicsOptions o;
  o.edge = EdgeHandling::kScipy;
  RunKinematics(state, o);
}
BENCHMARK(BM_ComputeKinematics_ScipyEdges)->Unit(benchmark::kMillisecond);

void BM_ComputeKinematics_Unfiltered(benchmark::State& state) {
  KinematicsOptions o;
  o.cutoff_mode = CutoffMode::kNone;
  RunKinematics(state, o);
}
BENCHMARK(BM_ComputeKinematics_Unfiltered)->Unit(benchmark::kMillisecond);

}  // namespace

BENCHMARK_MAIN();
