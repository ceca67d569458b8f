#pragma once

/// @file
/// The scenario format's `region_mass` (in `estimator` and in `planner`): a region-mass estimator
/// (estimators/gaussian_region_mass.h), its method and the options that method uses.

#include "hpomdp/scenario/scenario_fields.h"

namespace hpomdp {

/// The `region_mass` section read into the scenario's `member`; `planning`: Monte Carlo is refused
/// (the planners' belief dynamics must be deterministic and differentiable). An option of another
/// method than the section's is an error, so that `samples` under `exact` is not silently ignored.
ScenarioTable::Field RegionMassField(RegionMassOptions Scenario::*member, bool planning);

}  // namespace hpomdp
