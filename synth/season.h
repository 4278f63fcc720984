#pragma once
// A synthetic season (`skjump synth --season N`): N individual athletes x K jumps whose take-off
// and early-flight postures are drawn from the study's group statistics (thesis chapter 4:
// Hip_Large and Hip_Small, epsilon at 0 m 126.0 +- 4.8 and 113.7 +- 6.0 deg, heights and masses,
// data/thesis_reference.json under experiment3_chapter4), not three presets. Each athlete's
// change of the leg and trunk angles over the first 5 m (delta_tau, delta_kappa) follows a linear
// relationship with the take-off hip angle epsilon_0m, given as a slope and a correlation
// (default the study's Fig. 20: about +5 deg delta_tau and -6 deg delta_kappa per 10 deg of
// epsilon_0m, r = 0.85 and -0.91); switched off, delta_tau and delta_kappa keep the same spread
// but are independent of epsilon_0m. The truth (the drawn values, each trial's exact truth and
// the season's own r and slope over the athletes' means) is written to season.json.
#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

#include "core/json_file.h"
#include "synth/posture_presets.h"
#include "synth/synthetic_trial.h"

namespace skjump {

// y = mean_y + slope (epsilon_0m - mean_epsilon) + residual, with the residual's SD chosen so that
// the population correlation is r (given the spread of epsilon_0m over the season's athletes).
struct SeasonRelation {
  bool on = true;
  double tau_slope = 0.5, tau_r = 0.85;       // deg per deg of epsilon_0m (Fig. 20a; 4.4.3.b)
  double kappa_slope = -0.6, kappa_r = -0.91;  // (Fig. 20b; 4.4.3.b)
};

struct SeasonOptions {
  int athletes = 12, jumps = 2;
  uint64_t seed = 1;
  SeasonRelation relation;
  SynthOptions trial;  // video, camera, force options shared by every trial (seed and posture are set per trial)
};

// One athlete as drawn: group, body, take-off posture and the changes over 0-5 m.
struct SeasonAthlete {
  std::string name, group;  // group: Hip_Large or Hip_Small, the half of the season it was drawn from
  double height = 0, body_mass = 0;
  double epsilon_0m = 0, tau_0m = 0, delta_tau = 0, delta_kappa = 0;
  double edge_speed = 0, vmax = 0, f2_f1 = 0, knee_0 = 0;
};

struct SeasonJump {
  std::string id;  // folder and trial id, e.g. "a03_j2"
  int athlete = 0, jump = 0;
  uint64_t seed = 0;
  PosturePreset posture;  // the individual posture of this jump
  double epsilon_0m = 0, delta_tau = 0, delta_kappa = 0;
  double edge_speed = 0;
};

struct SeasonPlan {
  std::vector<SeasonAthlete> athletes;
  std::vector<SeasonJump> jumps;
  Json population;  // the group statistics used and the relation's parameters
};

// Throws UsageError for a bad count or relation. Pure: the same options give the same plan.
SeasonPlan PlanSeason(const SeasonOptions& options, const Json& thesis_reference);

// The individual posture of an athlete's jump: the two groups' 0-5 m knots interpolated at its
// epsilon_0m, moved so that tau at 0 m and the changes over 0-5 m are the requested ones.
PosturePreset IndividualPosture(double epsilon_0m, double tau_offset, double delta_tau, double delta_kappa);

// Writes out/<id>/ for every jump (a `skjump synth` trial folder each, with the athlete's name,
// id and round = jump in trial.json) and out/season.json; refuses an existing folder unless force.
void WriteSeason(const SeasonOptions& options, const std::filesystem::path& out, bool force,
                 const SynthProgress& progress = {});

}  // namespace skjump
