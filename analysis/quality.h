#pragma once
// The quality section of an analysis: every warning of every stage gathered in one list, printed
// at the end of analyze's summary, shown in a box at the top of report.html and stored in
// results.json under "quality" (README, "Quality section"). QualityOf only reads what the stages
// already report; it adds no judgement of its own except the equipment check.
//
// Codes (stable: tests, scripts and the study database may rely on them):
//   stage "video"
//     video_header               what a camera file's header gave (fps, trigger frame, bit depth,
//                                contrast window; note)
//     video_header_warning       trial.json overriding the header, a bridged image-sequence gap
//   stage "calibration"
//     calibration_extrapolation  the field of view reaches far beyond the control points
//     lens_distortion            the control points show lens distortion that is not fitted (or
//                                another distortion warning of the calibration)
//     calibration_residuals      control-point residuals above 1 px
//     calibration_tags_missing   not all four frame tags were found
//     calibration_not_converged  the refinement did not converge
//     calibration_warning        any other warning of the calibration report
//     calibration_frames_skipped frames of a calibration clip left out (note)
//     calibration_error_field    the predicted 1-sigma position error at the athlete at -5, 0 and +5 m
//                                (note; a warning when one exceeds 10 mm)
//   stage "tracking"
//     tracking_seed              a seed point looks wrong (landmark)
//     tracking_lost              frames without coordinates (landmark, frames)
//     tracking_flagged           frames tracked with quality < 0.5 (landmark, frames)
//     tracking_warning           any other warning of the tracker
//     tracking_seed_sensitivity  the landmark's track moves by more than 1 px RMS when the seeds
//                                move by 2 px (vision/seed_sensitivity.h; landmark)
//   stage "landmarks"
//     landmark_missing           frames without coordinates in a landmark file (landmark, frames)
//   stage "kinematics"
//     landmark_completed         a hidden landmark placed from rigid geometry (note; landmark, frames)
//     landmark_completion_failed the completion of a landmark was not possible (landmark)
//     landmark_gap               a gap in a landmark's track; filled gaps are notes (landmark, frames)
//     landmark_run_dropped       a run of samples too short to filter (landmark, frames)
//     quantity_omitted           quantities left out (note)
//     takeoff_missing            no take-off instant, so no take-off posture
//     event_extrapolated         the take-off or a by-distance instant extrapolated before the
//                                ankle's first sample (frames)
//     by_distance_missing        a by-distance row without values, with its reason
//     photocell_posture_missing  no knee/hip at the 0 m photocell instant
//   stage "force"
//     force_missing              no force recording (video only; note)
//     force_warning              a warning of the force analysis or of the recording's import
//   stage "sync"
//     sync_flagged               video and force clocks disagree by more than the tolerance
//     sync_missing               a force recording but no sync check, with the reason
//   stage "athlete"
//     no_equipment               the athlete carries no equipment (equipment mass 0 kg)
#include <string>
#include <vector>

#include "core/json_file.h"

namespace skjump {

struct TrialAnalysis;

struct QualityItem {
  std::string code;      // one of the codes above
  std::string stage;     // calibration, tracking, landmarks, kinematics, force, sync, athlete
  std::string severity;  // "warning" or "note"
  std::string message;   // one sentence for the user
  std::string landmark;  // the landmark concerned, or empty
  int frames = -1;       // frames concerned, -1 when not a count of frames
};

// Every warning and note of the analysis, stages in pipeline order.
std::vector<QualityItem> QualityOf(const TrialAnalysis& analysis);

// The code of a calibration report warning (the calibration_* codes or lens_distortion above).
std::string CalibrationWarningCode(const std::string& warning);

int WarningCount(const std::vector<QualityItem>& items);

// results.json's "quality": [{"code", "stage", "severity", "message"[, "landmark"][, "frames"]}].
Json QualityJson(const std::vector<QualityItem>& items);

// "Quality: 3 warnings, 1 note" from results.json's "quality" (shared by the summary and the report).
std::string QualityHeadline(const Json& quality);

}  // namespace skjump
