#pragma once
// The files of SPEC section 11 for a KinematicsResult, as text (apps/ writes them atomically):
// kinematics.csv (per frame), by_distance.csv (rows at 0..5 m), takeoff_posture.csv (one row per
// trial; many trials can be appended to one file) and kinematics.json (everything else: filter,
// gaps, events, problems).
#include <ostream>
#include <string>

#include "core/json_file.h"
#include "kinematics/kinematics.h"

namespace skjump {

// frame,t,<landmark>_x,<landmark>_y...,CGx,...,tau_dot (the quantities present).
std::string KinematicsCsvText(const KinematicsResult& result);
// The same, streamed (kinematics of 10^6 frames without the whole text in memory).
void WriteKinematicsCsv(std::ostream& out, const KinematicsResult& result);

// distance,frame,t,CGx,...,tau_dot,dVx,dVy,DCGy; one row per distance, empty cells where the
// distance is not reached.
std::string ByDistanceCsvText(const KinematicsResult& result);

// The header line of takeoff_posture.csv: trial, then TakeoffPostureColumns().
std::string TakeoffPostureHeader();
// One row (with its newline) for the trial named `label` (commas and quotes are replaced).
// Throws InputError with the reason when the trial has no take-off.
std::string TakeoffPostureCsvRow(const KinematicsResult& result, const std::string& label);

// kinematics.json: the summary (SPEC names as keys; NaN as null).
Json KinematicsJson(const KinematicsResult& result);

}  // namespace skjump
