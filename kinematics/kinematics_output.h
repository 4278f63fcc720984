#pragma once
// The files of docs/file_formats.md §7 for a KinematicsResult, as text (apps/ writes them atomically):
// kinematics.csv (per frame), by_distance.csv (rows at 0..5 m), takeoff_posture.csv (one row per
// trial; many trials can be appended to one file), both with a trial label and a units row, and
// kinematics.json (everything else: filter, gaps, events, problems).
#include <ostream>
#include <string>

#include "core/export_table.h"
#include "core/json_file.h"
#include "kinematics/kinematics.h"

namespace skjump {

// frame,t,<landmark>_x,<landmark>_y...,CGx,...,tau_dot (the quantities present), full precision
// (the per-frame table other programs read), in `style`.
std::string KinematicsCsvText(const KinematicsResult& result, CsvStyle style = CsvStyle::kPlain);
// The plain text streamed (kinematics of 10^6 frames without the whole text in memory).
void WriteKinematicsCsv(std::ostream& out, const KinematicsResult& result);

// by_distance.csv: trial,distance,frame,t,CGx,...,tau_dot,dVx,dVy,DCGy with a units row; one row
// per distance, empty cells where the distance is not reached; rounded (core/quantity_columns.h).
// `label` names the trial in every row (two jumps of one athlete told apart).
ExportTable ByDistanceTable(const KinematicsResult& result, const std::string& label);
std::string ByDistanceCsvText(const KinematicsResult& result, const std::string& label, CsvStyle style = CsvStyle::kPlain);

// takeoff_posture.csv: trial, then TakeoffPostureColumns(); one row (none without a take-off).
ExportTable TakeoffPostureTable(const KinematicsResult& result, const std::string& label);
// Its header line and its units line (no line ends), for a new file or a check before appending.
std::string TakeoffPostureHeader(CsvStyle style = CsvStyle::kPlain);
std::string TakeoffPostureUnits(CsvStyle style = CsvStyle::kPlain);
// One row (with its line end) for the trial named `label`. Throws InputError with the reason
// when the trial has no take-off.
std::string TakeoffPostureCsvRow(const KinematicsResult& result, const std::string& label, CsvStyle style = CsvStyle::kPlain);

// kinematics.json: the summary (the quantities' names as keys; NaN as null).
Json KinematicsJson(const KinematicsResult& result);

}  // namespace skjump
