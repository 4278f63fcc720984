// Benchmarks of flight/: posture-model evaluation (S_L, S_D, Q_M; 1800 terms each) against the
// straightforward pow()-per-term sum as the in-run baseline, and a full simulation to the landing.
// Targets (issue 8): 10^6 evaluations of (S_L, S_D, Q_M) < 2 s on one core; a simulation < 5 ms.
#include <benchmark/benchmark.h>

#include <random>
#include <vector>

#include "flight/aero_model_io.h"
#include "flight/flight_model.h"
#include "flight/flight_simulator.h"
#include "flight/hill_profile_io.h"
#include "flight/time_function_aero_io.h"

namespace {

using namespace skjump::flight;

const PostureAeroModel& PrintedModel() {
  static const PostureAeroModel model = LoadAeroModel(ResolveAeroModelFolder("thesis-printed")).model;
  return model;
}

std::vector<Posture> Postures(int n) {
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> u(0, 1);
  const PostureDomain d = StudyDomain();
  std::vector<Posture> out;
  for (int i = 0; i < n; ++i) {
    std::array<double, 5> x{};
    for (int v = 0; v < 5; ++v) x[v] = d.min[v] + (d.max[v] - d.min[v]) * u(rng);
    out.push_back(PostureFromArray(x));
  }
  return out;
}

// A plausible model in the study's full 1800-term form (low-order terms non-zero, the rest zero:
// the dense evaluation costs the same), so that a simulation lands normally.
PostureAeroModel PlausibleFullModel() {
  const PolynomialDegrees degrees;
  PostureAeroModel m;
  m.S_L = PosturePolynomial::FromTerms(degrees, {{{0, 0, 0, 0, 0}, 0.25}, {{1, 0, 0, 0, 0}, 0.016}, {{0, 0, 1, 0, 0}, -0.002}});
  m.S_D = PosturePolynomial::FromTerms(degrees, {{{0, 0, 0, 0, 0}, 0.35}, {{1, 0, 0, 0, 0}, 0.009}, {{0, 1, 0, 0, 0}, 0.001}});
  m.Q_M = PosturePolynomial::FromTerms(degrees, {{{0, 0, 0, 0, 0}, 0.02}});
  return m;
}

// One iteration = 10^6 evaluations of (S_L, S_D, Q_M): the reported time is the target's figure.
void BM_MillionAeroEvaluations(benchmark::State& state) {
  const PostureAeroModel& m = PrintedModel();
  const auto postures = Postures(1000);
  for (auto _ : state) {
    double sum = 0;
    for (int rep = 0; rep < 1000; ++rep)
      for (const auto& p : postures) {
        const AeroCoefficients c = m.Evaluate(p);
        sum += c.S_L + c.S_D + c.Q_M;
      }
    benchmark::DoNotOptimize(sum);
  }
  state.SetItemsProcessed(state.iterations() * 1000000);
}
BENCHMARK(BM_MillionAeroEvaluations)->Unit(benchmark::kMillisecond)->Iterations(3);

// Per evaluation, fast path vs the pow()-per-term baseline.
void BM_AeroEvaluation(benchmark::State& state) {
  const PostureAeroModel& m = PrintedModel();
  const auto postures = Postures(1024);
  size_t i = 0;
  for (auto _ : state) {
    const AeroCoefficients c = m.Evaluate(postures[i++ & 1023]);
    benchmark::DoNotOptimize(c);
  }
  state.SetItemsProcessed(state.iterations());
}
BENCHMARK(BM_AeroEvaluation);

void BM_AeroEvaluationNaivePow(benchmark::State& state) {
  const PostureAeroModel& m = PrintedModel();
  const auto postures = Postures(1024);
  size_t i = 0;
  for (auto _ : state) {
    const auto x = m.Variables(postures[i++ & 1023]);
    double s = m.S_L.EvaluateNaive(x) + m.S_D.EvaluateNaive(x) + m.Q_M->EvaluateNaive(x);
    benchmark::DoNotOptimize(s);
  }
  state.SetItemsProcessed(state.iterations());
}
BENCHMARK(BM_AeroEvaluationNaivePow);

void BM_AeroPartials(benchmark::State& state) {
  const PostureAeroModel& m = PrintedModel();
  const auto postures = Postures(1024);
  size_t i = 0;
  for (auto _ : state) {
    const AeroPartials g = m.Partials(postures[i++ & 1023]);
    benchmark::DoNotOptimize(g);
  }
}
BENCHMARK(BM_AeroPartials);

void BM_SimulateToLandingTimeFunction(benchmark::State& state) {
  const HillProfile hill = LoadHillProfile("okurayama_k120");
  const FlightModelSpec spec = LoadFlightModel("hip_large");
  const AeroAtTime aero = TimeFunctionAeroAt(TimeFunctionAero::FromPhases(
      ReadImpliedAreaPhases(ThesisImpliedAreasPath(), spec.implied_areas_model), PhaseReading::kPhaseMeans));
  for (auto _ : state) {
    const Trajectory tr = SimulateFlight(spec.initial, aero, hill);
    benchmark::DoNotOptimize(tr.landing.distance);
  }
}
BENCHMARK(BM_SimulateToLandingTimeFunction)->Unit(benchmark::kMicrosecond);

void BM_SimulateToLandingPostureModel1800Terms(benchmark::State& state) {
  const HillProfile hill = LoadHillProfile("okurayama_k120");
  const FlightModelSpec spec = LoadFlightModel("hip_large");
  const AeroAtTime aero = PostureAeroAt(PlausibleFullModel(), spec.posture);
  for (auto _ : state) {
    const Trajectory tr = SimulateFlight(spec.initial, aero, hill);
    benchmark::DoNotOptimize(tr.landing.distance);
  }
}
BENCHMARK(BM_SimulateToLandingPostureModel1800Terms)->Unit(benchmark::kMicrosecond);

}  // namespace

BENCHMARK_MAIN();
