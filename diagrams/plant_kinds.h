#pragma once

/// @file
/// The plant kinds a closed loop can be built with, by the name a scenario's plant.kind gives:
/// `hybrid` (the planning model as a HybridPlant, hybrid_plant_kind.h), `insertion` (the Bullet
/// scene of Domain II, insertion_plant_kind.h), and any a program registers (docs/design.md,
/// "Adding a plant").

#include <memory>
#include <string_view>
#include <vector>

#include "hpomdp/diagrams/plant_kind.h"

namespace hpomdp {

/// Every registered kind: the built-in ones, then a program's, in registration order.
std::vector<std::shared_ptr<const PlantKind>> PlantKinds();

/// The kind named `name`; throws std::invalid_argument listing the registered names.
const PlantKind& FindPlantKind(std::string_view name);

/// Registers a program's own plant kind, and its format (so that scenario files can name it:
/// RegisterPlantFormat). Thread-safe; a program registers its kinds before it reads the scenario
/// files that name them. Throws std::invalid_argument for a kind without a format or a name
/// already registered.
void RegisterPlantKind(std::shared_ptr<const PlantKind> kind);

}  // namespace hpomdp
