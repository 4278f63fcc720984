// sync/: the whole force analysis of a 2000 Hz, 3 s recording (issue 6: under 5 ms), with its
// baselines in the same run: touching every sample of every channel once (the least any
// analysis must do), one zero-lag filter pass over Fa, and reading the columns from CSV text.
#include <benchmark/benchmark.h>

#include <malloc.h>

#include <cmath>
#include <random>

#include "core/athlete.h"
#include "core/csv.h"
#include "core/data_path.h"
#include "core/inrun_profile.h"
#include "kinematics/butterworth.h"
#include "sync/analog_recording.h"
#include "sync/force_analysis.h"

namespace skjump {
namespace {

constexpr double kRate = 2000, kDuration = 3.0, kSpeed = 23.5, kMass = 72.1, kT0 = 2.2;

// A plausible jump: the load arrives 15 ms after the ankle passes 10 m, the athlete holds on the
// curve and pushes on the table, the contact ends at the edge; load-cell noise; photocells cut
// while the ankle is within 0.25 m past them.
AnalogRecording MakeRecording() {
  AnalogRecording r;
  r.source = "bench";
  r.sample_rate = kRate;
  const size_t n = static_cast<size_t>(kDuration * kRate);
  std::mt19937 rng(1);
  std::normal_distribution<double> noise(0, 4.0);
  const std::vector<double> cells = {12, 10, 6, 0};
  r.photocells.assign(cells.size(), std::vector<double>(n));
  for (double s : cells) r.photocell_names.push_back(PhotocellName(s)), r.photocell_s.push_back(s);
  for (size_t k = 0; k < n; ++k) {
    const double t_rec = static_cast<double>(k) / kRate, t = t_rec - kT0, s = -kSpeed * t;
    const double load = std::clamp((t - (-10 / kSpeed + 0.015)) / 0.01, 0.0, 1.0);
    const double push = 11.0 * std::clamp((6.5 - s) / 3.0, 0.0, 1.0);
    const double support = 9.65 + (s > 6.2 ? kSpeed * kSpeed / 85 : 0.0);
    r.t.push_back(t_rec);
    r.Fa.push_back((t < 0 ? kMass * load * (support + push) : 0.0) + noise(rng));
    for (size_t c = 0; c < cells.size(); ++c) r.photocells[c][k] = s <= cells[c] && s > cells[c] - 0.25 ? 0.05 : 5.0;
  }
  r.rate = CheckRate(r.t);
  return r;
}

const AnalogRecording& Recording() {
  static const AnalogRecording r = MakeRecording();
  return r;
}

const InrunProfile& Hill() {
  static const InrunProfile p = InrunProfile::Load(ResolveDataFile("hakuba_k90_takeoff", "hills"));
  return p;
}

Athlete Jumper() {
  Athlete a;
  a.height = 1.75, a.body_mass = 61.6, a.total_mass = kMass;
  return a;
}

std::string CsvText(const AnalogRecording& r) {
  CsvWriter writer({"t", "Fa", "pc12", "pc10", "pc6", "pc0"});
  for (size_t k = 0; k < r.size(); ++k)
    writer.AddRow({r.t[k], r.Fa[k], r.photocells[0][k], r.photocells[1][k], r.photocells[2][k], r.photocells[3][k]});
  return writer.ToString();
}

void BM_AnalyzeForce(benchmark::State& state) {
  const AnalogRecording& r = Recording();
  const Athlete athlete = Jumper();
  const ForceOptions options;  // both protocols: two filters, every metric, the per-sample curve
  for (auto _ : state) {
    ForceAnalysis a = AnalyzeForce(r, athlete, Hill(), options);
    benchmark::DoNotOptimize(a.exp2->Vmax);
  }
  state.counters["samples"] = static_cast<double>(r.size());
}
BENCHMARK(BM_AnalyzeForce)->Unit(benchmark::kMillisecond);

// The same with glibc told to keep freed memory: what remains is the analysis itself, without
// the kernel's page faults and TLB flushes of giving ~1 MB back and taking it again per call
// (expensive on this virtual machine, and paid once per process by the command line).
void BM_AnalyzeForce_HeapKept(benchmark::State& state) {
  mallopt(M_TRIM_THRESHOLD, 256 << 20);
  mallopt(M_MMAP_THRESHOLD, 256 << 20);
  BM_AnalyzeForce(state);
  mallopt(M_TRIM_THRESHOLD, 128 << 10);  // glibc's defaults
  mallopt(M_MMAP_THRESHOLD, 128 << 10);
}
BENCHMARK(BM_AnalyzeForce_HeapKept)->Unit(benchmark::kMillisecond);

// Baseline: one pass over every sample of the six columns.
void BM_Baseline_TouchColumns(benchmark::State& state) {
  const AnalogRecording& r = Recording();
  for (auto _ : state) {
    double sum = 0;
    for (size_t k = 0; k < r.size(); ++k) sum += r.t[k] + r.Fa[k];
    for (const auto& channel : r.photocells)
      for (double v : channel) sum += v;
    benchmark::DoNotOptimize(sum);
  }
}
BENCHMARK(BM_Baseline_TouchColumns)->Unit(benchmark::kMillisecond);

// Baseline: one 20 Hz zero-lag Butterworth over Fa (the analysis runs two, 20 and 50 Hz).
void BM_Baseline_FiltFilt(benchmark::State& state) {
  const AnalogRecording& r = Recording();
  const ButterworthCoefficients c = ButterworthLowPass(2, 20, kRate);
  for (auto _ : state) {
    std::vector<double> f = FiltFilt(c, r.Fa);
    benchmark::DoNotOptimize(f.data());
  }
}
BENCHMARK(BM_Baseline_FiltFilt)->Unit(benchmark::kMillisecond);

// For context: reading the columns from force.csv text (not part of the 5 ms budget).
void BM_ReadColumnsFromCsvText(benchmark::State& state) {
  const std::string text = CsvText(Recording());
  for (auto _ : state) {
    AnalogRecording r = ParseAnalogRecording(CsvTable::Parse(text, "bench.csv"), {});
    benchmark::DoNotOptimize(r.Fa.data());
  }
}
BENCHMARK(BM_ReadColumnsFromCsvText)->Unit(benchmark::kMillisecond);

}  // namespace
}  // namespace skjump

BENCHMARK_MAIN();
