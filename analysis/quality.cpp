#include "analysis/quality.h"

#include "analysis/calibration_error.h"

#include <algorithm>
#include <cmath>

#include "analysis/analyze_trial.h"
#include "core/landmarks.h"
#include "core/string_printf.h"

namespace skjump {
namespace {

struct Collector {
  std::vector<QualityItem> items;
  void Add(std::string code, std::string stage, std::string severity, std::string message, std::string landmark = "",
           int frames = -1) {
    items.push_back({std::move(code), std::move(stage), std::move(severity), std::move(message), std::move(landmark), frames});
  }
};

bool Contains(const std::string& text, const char* part) { return text.find(part) != std::string::npos; }

// The landmark a kinematics message is about: the first of the seven landmarks named in its reason (after
// "where" or "undefined:", so that neither the ankle's X of the crossing nor the knee and hip
// angles count), else in the whole message.
std::string LandmarkNamedIn(const std::string& text) {
  size_t from = 0;
  for (const char* cue : {", where ", "undefined: "})
    if (const size_t at = text.rfind(cue); at != std::string::npos) from = std::max(from, at);
  size_t best = std::string::npos;
  std::string name;
  for (std::string_view candidate : kLandmarkNames) {
    const size_t at = text.find(candidate, from);
    if (at < best) best = at, name = std::string(candidate);
  }
  return name;
}

// The frames where a landmark has no coordinates, as runs: "0-45, 178-188" (the first three).
std::string MissingRuns(const LandmarkSeries& series, size_t landmark) {
  std::string text;
  int runs = 0;
  for (size_t i = 0; i < series.rows();) {
    if (series.points[landmark][i].allFinite()) {
      ++i;
      continue;
    }
    size_t j = i;
    while (j + 1 < series.rows() && !series.points[landmark][j + 1].allFinite()) ++j;
    if (++runs <= 3)
      text += (text.empty() ? "" : ", ") +
              (i == j ? std::to_string(series.frames[i]) : StringPrintf("%d-%d", series.frames[i], series.frames[j]));
    i = j + 1;
  }
  if (runs > 3) text += StringPrintf(" and %d more runs", runs - 3);
  return text;
}

// True when a landmark's missing rows are only at the clip's start and end (the athlete entering
// or leaving the picture, or the track ending there), none between two tracked rows.
bool MissingOnlyAtEnds(const LandmarkSeries& series, size_t landmark) {
  size_t first = 0, last = series.rows();
  while (first < last && !series.points[landmark][first].allFinite()) ++first;
  while (last > first && !series.points[landmark][last - 1].allFinite()) --last;
  for (size_t i = first; i < last; ++i)
    if (!series.points[landmark][i].allFinite()) return false;
  return true;
}

// The predicted error at the athlete (-5, 0, +5 m): a note, a warning above kAthleteErrorWarnMm.
void CalibrationErrorItems(const TrialAnalysis& analysis, Collector& out) {
  const auto error = CalibrationErrorOf(analysis);
  if (!error) return;
  bool high = false;
  for (const auto& e : error->at) high = high || e.sigma_mm > kAthleteErrorWarnMm;
  out.Add("calibration_error_field", "calibration", high ? "warning" : "note",
          AthleteErrorText(error->at) + (high ? StringPrintf(" (above %.0f mm: add calibration poses or lines there)", kAthleteErrorWarnMm) : ""));
}

void CalibrationItems(const CalibrationReport& report, Collector& out) {
  for (const std::string& warning : report.warnings) {
    // The field calibration's own athlete-error warning is given by CalibrationErrorItems.
    if (Contains(warning, "predicted 1-sigma position error at the athlete")) continue;
    out.Add(CalibrationWarningCode(warning), "calibration", "warning", warning);
  }
  if (!report.clip_skipped.empty())
    out.Add("calibration_frames_skipped", "calibration", "note",
            StringPrintf("%zu of %d frames of the calibration clip left out (%s)", report.clip_skipped.size(),
                         report.clip_frames_read, report.clip_skipped.front().c_str()));
}

// Share of a landmark's tracked frames up to which its flagged frames are a note, not a warning.
constexpr double kFlaggedNoteShare = 0.02;

void TrackingItems(const TrackResult& tracking, Collector& out) {
  for (const PointTrackReport& p : tracking.points) {
    if (!p.seed_problem.empty()) out.Add("tracking_seed", "tracking", "warning", p.name + ": " + p.seed_problem, p.name);
    const int index = tracking.series.IndexOf(p.name);
    // Losses between tracked frames are warnings; at the clip's ends they are a note (the point
    // out of the picture, or its track ending there: a missing row or posture then warns itself).
    const bool at_ends = index >= 0 && MissingOnlyAtEnds(tracking.series, index);
    if (p.frames_lost > 0)
      out.Add("tracking_lost", "tracking", at_ends ? "note" : "warning",
              StringPrintf("%s lost in %d of %zu frames", p.name.c_str(), p.frames_lost, tracking.series.rows()) +
                  (index >= 0 ? " (frames " + MissingRuns(tracking.series, index) + ")" : "") +
                  (at_ends ? ", at the clip's start or end only" : ""),
              p.name, p.frames_lost);
    // A frame or two in a hundred flagged (a glimpse behind the barrier) is a note: a warning on
    // every landmark of a clean trial would hide the ones that matter.
    const bool few = p.frames_flagged <= std::max(1.0, kFlaggedNoteShare * p.frames_tracked);
    if (p.frames_flagged > 0)
      out.Add("tracking_flagged", "tracking", few ? "note" : "warning",
              StringPrintf("%s flagged in %d of %d tracked frames (match quality below %.1f)", p.name.c_str(), p.frames_flagged,
                           p.frames_tracked, kFlaggedQuality),
              p.name, p.frames_flagged);
  }
  for (const std::string& warning : tracking.warnings) out.Add("tracking_warning", "tracking", "warning", warning);
}

// Landmarks whose track follows a seed error: a user sees which seeds to place with care.
void SeedSensitivityItems(const SeedSensitivity& sensitivity, Collector& out) {
  for (const LandmarkSensitivity& p : sensitivity.points)
    if (p.samples > 0 && p.rms_px > kSeedSensitivityWarnPx)
      out.Add("tracking_seed_sensitivity", "tracking", "warning",
              StringPrintf("%s moves by %.1f px RMS (up to %.1f px) when the seeds move by %.0f px (frames %d-%d re-tracked): "
                           "its track depends on where its seed was put; place it with care, or use joint markers",
                           p.name.c_str(), p.rms_px, p.max_px, sensitivity.shift_px, sensitivity.first_frame,
                           sensitivity.last_frame),
              p.name);
}

// Frames without coordinates in landmarks that were not tracked here (a landmark file).
void LandmarkFileItems(const LandmarkSeries& pixels, const std::string& source, Collector& out) {
  for (size_t i = 0; i < pixels.names.size(); ++i) {
    int missing = 0;
    for (const Eigen::Vector2d& point : pixels.points[i]) missing += !point.allFinite();
    if (missing > 0)
      out.Add("landmark_missing", "landmarks", "warning",
              StringPrintf("%s missing in %d of %zu frames of the %s (frames %s)", pixels.names[i].c_str(), missing,
                           pixels.rows(), source.c_str(), MissingRuns(pixels, i).c_str()),
              pixels.names[i], missing);
  }
}

void GeometryItems(const KinematicsResult& k, Collector& out) {
  for (const CompletedLandmark& c : k.completed) {
    if (!c.problem.empty())
      out.Add("landmark_completion_failed", "kinematics", "warning", c.landmark + " not completed: " + c.problem, c.landmark);
    else if (!c.frames.empty())
      out.Add("landmark_completed", "kinematics", "note",
              StringPrintf("%s completed in %zu frames (%d-%d) from the %s", c.landmark.c_str(), c.frames.size(), c.frames.front(),
                           c.frames.back(), c.method.c_str()),
              c.landmark, static_cast<int>(c.frames.size()));
  }
  for (const LandmarkGap& g : k.gaps)
    out.Add("landmark_gap", "kinematics", g.filled ? "note" : "warning",
            StringPrintf("%s: gap of %d frames (%d-%d)%s", g.landmark.c_str(), g.frames, g.first_frame, g.last_frame,
                         g.filled ? ", filled by cubic interpolation" : ", not filled"),
            g.landmark, g.frames);
  for (const DroppedRun& d : k.dropped)
    out.Add("landmark_run_dropped", "kinematics", "warning",
            StringPrintf("%s: frames %d-%d not used: %s", d.landmark.c_str(), d.first_frame, d.last_frame, d.reason.c_str()),
            d.landmark, d.last_frame - d.first_frame + 1);
  for (const std::string& omitted : k.omitted) out.Add("quantity_omitted", "kinematics", "note", "left out: " + omitted);
}

void EventItems(const KinematicsResult& k, bool force, Collector& out) {
  if (!k.takeoff) {
    out.Add("takeoff_missing", "kinematics", "warning", k.takeoff_problem.empty() ? "no take-off instant" : k.takeoff_problem,
            LandmarkNamedIn(k.takeoff_problem));
  } else if (k.takeoff->extrapolated_frames > 0) {
    out.Add("event_extrapolated", "kinematics", "warning",
            StringPrintf("the take-off instant is extrapolated %.2f frames before the ankle's first sample",
                         k.takeoff->extrapolated_frames),
            "ankle", static_cast<int>(std::ceil(k.takeoff->extrapolated_frames)));
  }
  for (const DistanceSample& row : k.by_distance) {
    if (!row.sample) {
      out.Add("by_distance_missing", "kinematics", "warning", StringPrintf("no values at %g m: ", row.distance) + row.problem,
              LandmarkNamedIn(row.problem));
    } else if (row.sample->extrapolated_frames > 0) {
      out.Add("event_extrapolated", "kinematics", "warning",
              StringPrintf("the %g m instant is extrapolated %.2f frames before the ankle's first sample", row.distance,
                           row.sample->extrapolated_frames),
              "ankle", static_cast<int>(std::ceil(row.sample->extrapolated_frames)));
    }
  }
  if (force && !k.photocell_0m && !k.photocell_problem.empty())
    out.Add("photocell_posture_missing", "kinematics", "warning", k.photocell_problem, LandmarkNamedIn(k.photocell_problem));
}

void ForceAndSyncItems(const TrialAnalysis& a, Collector& out) {
  if (!a.force) {
    out.Add("force_missing", "force", "note", "no force recording in the trial (video only): no force metrics, no sync check");
    return;
  }
  if (a.recording)
    for (const std::string& warning : a.recording->warnings) out.Add("force_warning", "force", "warning", warning);
  for (const std::string& warning : a.force->warnings) out.Add("force_warning", "force", "warning", warning);
  if (a.sync && a.sync->flagged)
    out.Add("sync_flagged", "sync", "warning",
            StringPrintf("video and force clocks disagree by %+.2f ms (%+.2f frames, tolerance %.1f): check the trigger latency "
                         "(estimate %.4f s)",
                         a.sync->disagreement_ms, a.sync->disagreement_frames, a.sync->tolerance_frames, a.sync->latency_estimate));
  if (!a.sync) out.Add("sync_missing", "sync", "warning", "sync not checked: " + a.sync_problem);
}

}  // namespace

std::string CalibrationWarningCode(const std::string& warning) {
  if (Contains(warning, "field of view extends")) return "calibration_extrapolation";
  if (Contains(warning, "residuals reach")) return "calibration_residuals";
  if (Contains(warning, "distortion")) return "lens_distortion";
  if (Contains(warning, "of the frame's four")) return "calibration_tags_missing";
  if (Contains(warning, "did not converge")) return "calibration_not_converged";
  return "calibration_warning";
}

std::vector<QualityItem> QualityOf(const TrialAnalysis& analysis) {
  Collector out;
  if (analysis.camera_header) {
    out.Add("video_header", "video", "note", CameraHeaderLine(*analysis.camera_header));
    for (const std::string& warning : analysis.camera_header->warnings) out.Add("video_header_warning", "video", "warning", warning);
  }
  CalibrationItems(analysis.calibration.report, out);
  CalibrationErrorItems(analysis, out);
  if (analysis.tracking) {
    TrackingItems(*analysis.tracking, out);
    if (analysis.seed_sensitivity) SeedSensitivityItems(*analysis.seed_sensitivity, out);
  } else
    LandmarkFileItems(analysis.pixels, analysis.landmark_source.empty() ? "landmark file" : analysis.landmark_source, out);
  GeometryItems(analysis.kinematics, out);
  EventItems(analysis.kinematics, analysis.force.has_value(), out);
  ForceAndSyncItems(analysis, out);
  const Athlete& athlete = analysis.trial.athlete;
  if (athlete.EquipmentMass() <= 0)
    out.Add("no_equipment", "athlete", "warning",
            StringPrintf("%s carries no equipment (equipment mass 0 kg%s): the centre of gravity and the force per kg are the "
                         "body's alone, without skis and boots",
                         athlete.name.empty() ? "the athlete" : athlete.name.c_str(),
                         athlete.equipment_declared_empty ? ", \"equipment\": [] in the athlete file" : ""));
  return out.items;
}

int WarningCount(const std::vector<QualityItem>& items) {
  int count = 0;
  for (const QualityItem& item : items) count += item.severity == "warning";
  return count;
}

Json QualityJson(const std::vector<QualityItem>& items) {
  Json list = Json::array();
  for (const QualityItem& item : items) {
    Json entry = {{"code", item.code}, {"stage", item.stage}, {"severity", item.severity}, {"message", item.message}};
    if (!item.landmark.empty()) entry["landmark"] = item.landmark;
    if (item.frames >= 0) entry["frames"] = item.frames;
    list.push_back(entry);
  }
  return list;
}

std::string QualityHeadline(const Json& quality) {
  int warnings = 0, notes = 0;
  if (quality.is_array())
    for (const Json& item : quality) (item.value("severity", "") == "warning" ? warnings : notes) += 1;
  return StringPrintf("Quality: %d warning%s, %d note%s", warnings, warnings == 1 ? "" : "s", notes, notes == 1 ? "" : "s");
}

}  // namespace skjump
