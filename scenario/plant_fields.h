#pragma once

/// @file
/// The scenario format's `plant`: its kind and the fields of that kind.

#include "hpomdp/scenario/scenario_fields.h"

namespace hpomdp {

/// `plant`: the true plant. Kind `hybrid` is the planning model itself (HybridPlantFields): its
/// walls and its modes' differences from the planning model.
ScenarioTable::Field PlantField();

/// The fields of a plant of kind `hybrid`: kind, walls, modes.
const ScenarioTable& HybridPlantFields();

}  // namespace hpomdp
