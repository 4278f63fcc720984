// Speed of the synthetic trial generator's motion model. Baseline: building one pose from its
// angles (BuildPose), which every evaluation does at least once; an in-run pose adds the Newton
// solve for the knee and the skis' place, a flight pose a spline evaluation.
#include <benchmark/benchmark.h>

#include "core/data_path.h"
#include "core/json_file.h"
#include "kinematics/segment_model.h"
#include "synth/motion_model.h"
#include "synth/truth_files.h"

namespace {

using namespace skjump;

struct Setup {
  InrunProfile hill = InrunProfile::Load(DataDirectory() / "hills" / "hakuba_k90_takeoff.json");
  BodyGeometry body;
  SynthMotionSettings settings;
  ImpliedAreas aero;
  Setup() {
    Json json = {{"name", "bench"}, {"height", 1.75}, {"body_mass", 61.6}};
    json["equipment"] = ReadJsonFile(DataDirectory() / "equipment" / "thesis_table6.json");
    body = BodyGeometry::ForAthlete(AnthropometricTable::Winter1990(), ParseAthlete(json, ".", "bench"));
    settings.preset = PosturePresetByName("hip_large");
    aero = ImpliedAreas::Load(DataDirectory() / "aero" / "thesis_implied_areas.json", settings.preset.aero_model);
  }
};

const Setup& TheSetup() {
  static const Setup setup;
  return setup;
}

const SynthMotion& TheMotion() {
  static const SynthMotion motion(TheSetup().hill, TheSetup().body, TheSetup().aero, TheSetup().settings);
  return motion;
}

void BM_Baseline_BuildPose(benchmark::State& state) {
  const BodyAngles angles{-10.5, 0, 96, 80, 0};
  for (auto _ : state) benchmark::DoNotOptimize(BuildPose(TheSetup().body, angles, Eigen::Vector2d(-3, 0.5)));
}
BENCHMARK(BM_Baseline_BuildPose);

void BM_InrunPose(benchmark::State& state) {
  const SynthMotion& m = TheMotion();
  double t = -0.4;
  for (auto _ : state) {
    benchmark::DoNotOptimize(m.Pose(t));
    t = t < -0.01 ? t + 0.00137 : -0.4;
  }
}
BENCHMARK(BM_InrunPose);

void BM_FlightPose(benchmark::State& state) {
  const SynthMotion& m = TheMotion();
  double t = 0.001;
  for (auto _ : state) {
    benchmark::DoNotOptimize(m.Pose(t));
    t = t < 0.25 ? t + 0.00137 : 0.001;
  }
}
BENCHMARK(BM_FlightPose);

void BM_BuildMotion(benchmark::State& state) {
  const Setup& s = TheSetup();
  for (auto _ : state) benchmark::DoNotOptimize(SynthMotion(s.hill, s.body, s.aero, s.settings));
}
BENCHMARK(BM_BuildMotion)->Unit(benchmark::kMillisecond)->Iterations(3);

}  // namespace

BENCHMARK_MAIN();
