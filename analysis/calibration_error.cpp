#include "analysis/calibration_error.h"

#include <opencv2/imgcodecs.hpp>

#include "analysis/analyze_trial.h"

namespace skjump {

std::optional<CalibrationErrorAtAthlete> CalibrationErrorOf(const TrialAnalysis& analysis) {
  const CalibrationResult& c = analysis.calibration;
  const auto field = ErrorField::FromJson(c.report.extra.value("error_field", Json()));
  if (!field) return std::nullopt;
  CalibrationErrorAtAthlete out;
  out.field = *field;
  std::vector<Eigen::Vector2d> hip_world;
  for (const char* name : {"hip", "ankle"}) {
    const int i = analysis.pixels.IndexOf(name);
    if (i < 0) continue;
    ErrorMapPath path{name, {}};
    for (const auto& p : analysis.pixels.points[i]) {
      if (!p.allFinite()) continue;
      path.pixels.push_back(p);
      if (std::string(name) == "hip") hip_world.push_back(c.calibration.ToWorld(p));
    }
    if (!path.pixels.empty()) out.paths.push_back(path);
  }
  out.at = AthleteErrors(out.field, c.calibration, hip_world);
  return out;
}

std::string CalibrationErrorPng(const TrialAnalysis& analysis, const CalibrationErrorAtAthlete& error) {
  std::vector<uchar> png;
  cv::imencode(".png", DrawErrorMap(analysis.calibration.image, error.field, error.paths, error.at), png);
  return std::string(png.begin(), png.end());
}

}  // namespace skjump
