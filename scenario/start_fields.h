#pragma once

/// @file
/// The fields of the scenario format's `start`: the start belief (one Gaussian or a mixture, its
/// mode probabilities given or derived) and the true start (a point or drawn per run).

#include "hpomdp/scenario/scenario_fields.h"

namespace hpomdp {

/// `start.belief`; needs the goal (its most likely mode may not be the goal mode), the domain and
/// the estimator's limits read before it.
ScenarioTable::Field StartBeliefField();

/// `start.true_state`; needs the start belief and the plant's walls read before it.
ScenarioTable::Field TrueStartField();

}  // namespace hpomdp
