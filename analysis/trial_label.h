#pragma once
// The label that names a trial in every row of the export tables (takeoff_posture.csv,
// by_distance.csv, force_metrics.csv, trial.xlsx), so that two jumps of one athlete can be told
// apart when their rows are pasted together.
#include <string>

#include "core/trial.h"

namespace skjump {

// `given` when not empty (--label); else the trial file's name (its folder's name when the file
// is called trial.json) and the recording time: trial.json's "recorded" (text as given), else
// its session date, else the video file's modification time (UTC, "YYYY-MM-DD HH:MM:SS").
std::string TrialLabel(const Trial& trial, const std::string& given = "");

}  // namespace skjump
