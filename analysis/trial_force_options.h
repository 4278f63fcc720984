#pragma once
// The force analysis settings a trial asks for (trial.json's "force" object): the protocol
// ("experiment_1", "experiment_2" or "both"; skjump synth writes "experiment_2") and, when given,
// "cutoff_exp1", "cutoff_exp2" (Hz), "filter_order" and "dual_pass_correction". Everything the
// trial does not name keeps the value of `base`. Analysis and force.json use the same options.
#include "core/trial.h"
#include "sync/force_analysis.h"

namespace skjump {

// Throws InputError naming trial.json and the field for a bad value.
ForceOptions ForceOptionsOfTrial(const Trial& trial, ForceOptions base = {});

}  // namespace skjump
