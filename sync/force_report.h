#pragma once
// force.json and force_curve.csv (docs/file_formats.md §8): the metrics under their names (docs/force_metrics.md)
// at the top level (F_mean_6_0, Fz_peak, I_6_0, Fmax1, Fmax2, F2_F1, Vmax, DCG_min, T1, DCG_0m,
// Ts_s, Ts_t), with the photocell instants, in-run speeds, filters, rate check, warnings and,
// when checked, the video sync.
//
// force_curve.csv, one row per sample: t (trial base), t_recorder, s, speed, Fa, Fa_filtered,
// F (net), F_rel ((Fa_filtered - m g)/m), centrifugal (v^2/r), v, DCG, takeoff_pct.
#include <optional>
#include <string>

#include "core/export_table.h"
#include "core/inrun_profile.h"
#include "core/json_file.h"
#include "core/trial.h"
#include "sync/analog_recording.h"
#include "sync/force_analysis.h"
#include "sync/video_sync.h"

namespace skjump {

Json ForceAnalysisToJson(const ForceAnalysis& analysis, const AnalogRecording& recording, const ForceOptions& options);
Json SyncCheckToJson(const SyncCheck& check, bool latency_estimated);

std::string ForceCurveCsv(const ForceAnalysis& analysis);

// force_metrics.csv / the workbook's force sheet: one row, the trial's `label` and the study's
// metrics (empty where the protocol does not give them), units and rounding of
// core/quantity_columns.h.
ExportTable ForceMetricsTable(const ForceAnalysis& analysis, const std::string& label);

// The import settings of a trial's force object: columns, factors, units ("units" is read from
// the raw trial.json, {"Fa": "V", ...}), sample_rate.
AnalogImport ImportSettingsOf(const Trial& trial);

// The photocell that triggers the camera, as a channel name ("pc12"): trial.json's
// force.trigger_photocell (m before the edge) when given (skjump synth writes it), else the
// hill file's camera_trigger_photocell_s.
std::string TriggerPhotocellName(const Trial& trial, const InrunProfile& profile);

}  // namespace skjump
