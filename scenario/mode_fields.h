#pragma once

/// @file
/// The fields of the scenario format that hold modes: `modes` (the planning model, whose regions
/// are checked against the domain) and the differences of the true plant's and the estimator's
/// modes from it (`plant.modes`, `estimator.modes`).

#include <string>

#include "hpomdp/scenario/scenario_fields.h"

namespace hpomdp {

/// `modes`: the planning model's modes (PlanningModeFields each); makes Scenario::model and, as
/// their defaults, plant_model and estimator_model. Needs the dimensions and the domain read
/// before it (CheckRegions).
ScenarioTable::Field ModesField();

/// `<section>.modes`: a map from mode names to a mode's differences (ModeDifferenceFields) from
/// the planning model, applied to the model `model` holds (plant_model or estimator_model).
/// Written with only the modes and keys that differ.
ScenarioTable::Field ModeDifferencesField(HybridModel Scenario::*model, std::string meaning);

}  // namespace hpomdp
