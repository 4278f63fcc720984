#include "kinematics/residual_analysis.h"

#include <cmath>
#include <stdexcept>

#include "kinematics/butterworth.h"

namespace skjump {

ResidualAnalysis WinterResidualAnalysis(const std::vector<std::vector<double>>& runs, double fs,
                                        const ResidualAnalysisOptions& options) {
  const double max_hz = options.max_fraction * fs;
  const double noise_hz = options.noise_from_fraction * fs;
  if (!(fs > 0) || !(options.step_hz > 0) || !(options.min_hz > 0) || !(max_hz < fs / 2) ||
      !(noise_hz > options.min_hz && noise_hz < max_hz))
    throw std::invalid_argument("residual analysis: options out of range for sample rate " + std::to_string(fs));
  const size_t shortest = static_cast<size_t>(MinimumFilterRun(options.order));
  size_t samples = 0;
  for (const auto& run : runs)
    if (run.size() >= shortest) samples += run.size();
  if (samples == 0)
    throw std::invalid_argument("residual analysis needs a run of at least " + std::to_string(shortest) + " samples");

  ResidualAnalysis result;
  for (double fc = options.min_hz; fc <= max_hz + 1e-9; fc += options.step_hz) {
    const double pass = options.dual_pass_correction ? DualPassCorrectedCutoff(fc, fs, options.order) : fc;
    double sum = 0;
    for (const auto& run : runs) {
      if (run.size() < shortest) continue;
      const std::vector<double> y = ZeroLagLowPass(run, options.order, pass, fs, options.edge);
      for (size_t i = 0; i < run.size(); ++i) sum += (run[i] - y[i]) * (run[i] - y[i]);
    }
    result.frequencies.push_back(fc);
    result.residuals.push_back(std::sqrt(sum / static_cast<double>(samples)));
  }
  // Least-squares line through the noise region.
  double n = 0, sx = 0, sy = 0, sxx = 0, sxy = 0;
  for (size_t i = 0; i < result.frequencies.size(); ++i) {
    const double f = result.frequencies[i];
    if (f < noise_hz) continue;
    n += 1;
    sx += f;
    sy += result.residuals[i];
    sxx += f * f;
    sxy += f * result.residuals[i];
  }
  result.slope = (n * sxy - sx * sy) / (n * sxx - sx * sx);
  result.noise_rms = (sy - result.slope * sx) / n;
  // First grid point where the residual has come down to the noise level.
  result.reached = false;
  result.cutoff_hz = result.frequencies.back();
  for (size_t i = 0; i < result.frequencies.size(); ++i) {
    if (result.residuals[i] > result.noise_rms) continue;
    result.reached = true;
    if (i == 0) {
      result.cutoff_hz = result.frequencies[0];
    } else {
      const double r0 = result.residuals[i - 1], r1 = result.residuals[i];
      const double w = (r0 - result.noise_rms) / (r0 - r1);
      result.cutoff_hz = result.frequencies[i - 1] + w * (result.frequencies[i] - result.frequencies[i - 1]);
    }
    break;
  }
  return result;
}

std::pair<double, double> PlausibleCutoffRange(const ResidualAnalysis& analysis, double tolerance) {
  const std::vector<double>& f = analysis.frequencies;
  const std::vector<double>& r = analysis.residuals;
  if (f.empty()) return {analysis.cutoff_hz, analysis.cutoff_hz};
  const double upper = (1 + tolerance) * analysis.noise_rms, lower = (1 - tolerance) * analysis.noise_rms;
  double low = f.front(), high = f.back();
  // The curve falls with the cutoff: the last point still above (1 + tol) a, the first below (1 - tol) a.
  for (size_t i = 0; i < f.size(); ++i)
    if (r[i] > upper && f[i] < analysis.cutoff_hz) low = f[i];
  for (size_t i = 0; i < f.size(); ++i)
    if (r[i] < lower && f[i] > analysis.cutoff_hz) {
      high = f[i];
      break;
    }
  return {std::min(low, analysis.cutoff_hz), std::max(high, analysis.cutoff_hz)};
}

}  // namespace skjump
